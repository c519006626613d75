// The compiled part of the Python package `stride` (python/stride/__init__.py re-exports it): scenes, corridors,
// LIP plans, Digit runs, renders and the benches' items, calling the same library functions as the `stride` CLI
// (docs/python.md).
#include "python/bindings.h"

PYBIND11_MODULE(_stride, m) {
  m.doc() = "stride: safe-corridor planning and sequential MPC for bipedal robots (Narkhede et al., RA-L 2022)";
  stride::py::bindErrors(m);
  stride::py::bindOptions(m);
  stride::py::bindScene(m);
  stride::py::bindCorridor(m);
  stride::py::bindRender(m);  // before plan and run: they take RenderOptions
  stride::py::bindPlan(m);
  stride::py::bindRun(m);
  stride::py::bindBenchItems(m);
  stride::py::bindBenchCorridor(m);
}
