#pragma once
// The Python module `stride` (python/module.cpp): one binder per concept, each in its own file. Every binder adds
// its classes and functions to the module `m`; the option structs come first (the others take them).
#include <pybind11/pybind11.h>

namespace stride::py {

void bindErrors(pybind11::module_& m);    ///< errors.cpp: stride.Error, stride.InputError
void bindOptions(pybind11::module_& m);   ///< options.cpp: the option structs of the CLI with their defaults
void bindScene(pybind11::module_& m);     ///< scene.cpp: Scene, MovingObstacle, load/save/validate, generated maps
void bindCorridor(pybind11::module_& m);  ///< corridor.cpp: seed path + Algorithm 1 (build_corridor)
void bindPlan(pybind11::module_& m);      ///< plan.cpp: the sequential LIP MPC (plan)
void bindRun(pybind11::module_& m);       ///< run.cpp: Digit on the corridor (run_digit), push schedules
void bindRender(pybind11::module_& m);    ///< render.cpp: RenderOptions, PNG pictures and MP4 videos
void bindBenchItems(pybind11::module_& m);  ///< bench_items.cpp: the benches' per-item results (read_bench_items)
void bindBenchCorridor(pybind11::module_& m);  ///< bench_corridor.cpp: one map of `bench corridor` (bench_corridor_map)

}  // namespace stride::py
