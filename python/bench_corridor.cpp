// stride.bench_corridor_map: one map of `stride bench corridor` (bench/corridor_row.h), without the GIL; the item
// the bench stores for it (`--items DIR`), as a dict.
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "bench/corridor_row.h"
#include "python/bindings.h"
#include "python/corridor_build.h"
#include "python/work_hook.h"

namespace stride::py {

namespace pyb = pybind11;

namespace {

pyb::object benchCorridorMap(const std::filesystem::path& path, const CorridorPipelineOptions& options, bool iris,
                             bool liu, int repeat, bool exact) {
  const nlohmann::json row = withoutGil([&] {
    return nlohmann::json(
        bench::measureCorridor(path.string(), options, repeat, exact, iris, liu ? &options.liu : nullptr));
  });
  return pythonJson(row);
}

}  // namespace

void bindBenchCorridor(pyb::module_& m) {
  m.def("bench_corridor_map", &benchCorridorMap, pyb::arg("path"), pyb::arg("options") = CorridorPipelineOptions{},
        pyb::arg("iris") = true, pyb::arg("liu") = false, pyb::arg("repeat") = 5, pyb::arg("exact") = true,
        "One map of `stride bench corridor`: the item (a dict) the bench stores for the map file `path` with "
        "--items. options: the bench's --seed, --seed-path, --keep-thin-overlaps are options.seed_path.seed, "
        "options.seed_path.method, not options.corridor.widen_thin_overlaps, and Liu et al. runs with options.liu "
        "(--liu-bbox, --liu-boundary-only: local_bbox, not cloud_interior); iris, liu: --methods; repeat: --repeat; "
        "exact: not --no-exact. The timings (seed_ms, corridor_ms, liu_ms, liu_cloud_ms) are this run's. Without "
        "the GIL; a bad map raises stride.InputError.");
}

}  // namespace stride::py
