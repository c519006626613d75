// stride.run_digit: Digit in MuJoCo walking the safe corridor (loop::runCorridor, as `stride run`), without the GIL;
// the run report (sc-run-report/1, the same fields as `stride run -o`), the 400 Hz trace as a (T, 8) array with
// named columns, and the video through the CLI's render thread. Push schedules of Fig. 7(c).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <chrono>

#include "loop/corridor_run.h"
#include "loop/push_schedule.h"
#include "loop/run_report.h"
#include "planner/core/atomic_file.h"
#include "python/arrays.h"
#include "python/bindings.h"
#include "python/corridor_build.h"
#include "python/render_args.h"
#include "python/work_hook.h"
#include "render/run_video.h"

namespace stride::py {

namespace pyb = pybind11;

namespace {

const char* const kTraceColumns[] = {"t", "com_x", "com_y", "com_z", "ref_x", "ref_y", "ref_z", "phase"};

struct DigitRun {
  loop::CorridorRunResult result;
  nlohmann::json report;
};

DigitRun runDigit(const Scene& scene, const CorridorBuild& corridor, const loop::CorridorRunOptions& options,
                  const std::string& model_path, const std::string& scene_path, const std::string& video,
                  const RenderArgs& render_args, pyb::object progress) {
  checkScene(scene);
  loop::CorridorRunOptions opt = options;
  opt.mpc.pipeline = corridor.options;
  const Corridor& c = corridor.corridor();
  render::ViewOptions view = render_args.view();
  view.chart = true;  // as `stride run`: the tracking-error strip chart
  if (!video.empty()) checkWritable(video);
  WorkHook hook(std::move(progress));
  return withoutGil([&] {
    const control::DigitModel model =
        control::loadDigitModel(model_path.empty() ? control::defaultDigitModelPath() : model_path);
    render::RunVideo frames(scene, c, model, video, render_args.width, render_args.height, render_args.fps, view, 1);
    const auto wall0 = std::chrono::steady_clock::now();
    DigitRun r;
    r.result = loop::runCorridor(
        model, scene, c, opt,
        [&](const control::DigitSimulation& sim, const ReplanningMpc& mpc) { frames.add(sim, mpc); }, {}, {}, &hook);
    frames.finish();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() - frames.seconds();
    r.report = loop::runReport(r.result, opt, scene_path.empty() ? scene.name : scene_path, wall);
    return r;
  });
}

DoubleArray traceArray(const control::DigitTrace& tr) {
  return tableArray(tr.t.size(), 8, [&](size_t i, double* row) {
    row[0] = tr.t[i];
    for (int j = 0; j < 3; ++j) row[1 + j] = tr.com[i](j), row[4 + j] = tr.com_reference[i](j);
    row[7] = tr.phase[i];
  });
}

void bindResult(pyb::module_& m) {
  pyb::tuple columns(8);
  for (int i = 0; i < 8; ++i) columns[i] = pyb::str(kTraceColumns[i]);
  pyb::class_<DigitRun>(m, "DigitRunResult", "A Digit run (stride.run_digit).")
      .def_property_readonly(
          "outcome", [](const DigitRun& r) { return std::string(loop::toString(r.result.outcome)); },
          "reached | collided | fell | infeasible | timeout")
      .def_property_readonly("reached", [](const DigitRun& r) { return r.result.outcome == loop::RunOutcome::Reached; })
      .def_property_readonly("reason", [](const DigitRun& r) { return r.result.reason; })
      .def_property_readonly(
          "time", [](const DigitRun& r) { return r.result.time; }, "s simulated")
      .def_property_readonly("steps", [](const DigitRun& r) { return r.result.steps; })
      .def_property_readonly(
          "report", [](const DigitRun& r) { return pythonJson(r.report); },
          "the run report (sc-run-report/1, `stride run -o`) as a dict")
      .def_property_readonly(
          "trace", [](const DigitRun& r) { return traceArray(r.result.trace); },
          "(T, 8) per control tick (400 Hz): columns trace_columns")
      .def_property_readonly_static("trace_columns", [columns](pyb::object) { return columns; })
      .def_property_readonly("pushes", [](const DigitRun& r) { return r.result.pushes; })
      .def_property_readonly(
          "mpc_times", [](const DigitRun& r) { return seriesArray(r.result.metrics.mpc_times); },
          "s, when each MPC solve ran")
      .def_property_readonly("mpc_ms", [](const DigitRun& r) { return seriesArray(r.result.metrics.mpc_ms); })
      .def_property_readonly("qp_us", [](const DigitRun& r) { return seriesArray(r.result.metrics.qp_us); })
      .def(
          "save_report",
          [](const DigitRun& r, const std::string& path) { writeFileAtomic(path, r.report.dump(2) + "\n"); },
          pyb::arg("path"), "Writes the report as `stride run -o` does.")
      .def("__repr__", [](const DigitRun& r) {
        return "DigitRunResult(" + std::string(loop::toString(r.result.outcome)) + " after " +
               std::to_string(r.result.time) + " s)";
      });
}

}  // namespace

void bindRun(pyb::module_& m) {
  bindResult(m);
  m.def("run_digit", &runDigit, pyb::arg("scene"), pyb::arg("corridor"),
        pyb::arg("options") = loop::digitCorridorRunOptions(), pyb::arg("model") = "", pyb::arg("scene_path") = "",
        pyb::arg("video") = "", pyb::arg("render") = RenderArgs{}, pyb::arg("progress") = pyb::none(),
        "Digit (MuJoCo, OSC-QP at 400 Hz, footsteps from the sequential MPC) from the scene's start on `corridor` "
        "(a CorridorResult), as `stride run` runs it: options.mpc.pipeline is the corridor's options; model: the "
        "MJCF (default assets/digit/digit.xml); scene_path: the report's 'scene' (default the scene's name); video: "
        "an MP4 rendered beside the simulation with `render` (RenderOptions). Without the GIL; progress(label, done, "
        "total) at most every 0.1 s; Ctrl-C raises KeyboardInterrupt.");
  m.def("push_schedules", &loop::pushSchedules, pyb::arg("seed"), pyb::arg("trials"),
        pyb::arg("options") = loop::PushScheduleOptions{},
        "`trials` lists of Push from one seed, as `stride bench push` draws them.");
}

}  // namespace stride::py
