// stride.plan: the sequential MPC on the 3-D LIP (runSequentialMpc, as `stride plan`), without the GIL; per step
// the state, input, foothold, heading, DCM, solve time and status, and the path clearances; the plan file.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "planner/core/atomic_file.h"
#include "planner/core/input_error.h"
#include "planner/mpc/lip_pushes.h"
#include "planner/mpc/plan_io.h"
#include "python/arrays.h"
#include "python/bindings.h"
#include "python/plan_run.h"
#include "python/work_hook.h"

namespace stride::py {

namespace pyb = pybind11;

namespace {

/// `stride plan`'s checks of the options: InputError with the problem of validate().
void checkOptions(const SequentialMpcOptions& o) {
  try {
    validate(o.lip);
    validate(o.mpc);
  } catch (const std::invalid_argument& e) {
    throw InputError("", "options", e.what());
  }
}

PlanRun plan(const Scene& scene, const CorridorBuild& corridor, const SequentialMpcOptions& options, double push,
             unsigned push_seed, pyb::object progress) {
  checkScene(scene);
  PlanRun r{{}, options, corridor, scene};
  r.options.pipeline = corridor.options;
  checkOptions(r.options);
  if (!(push >= 0 && push <= 5)) throw InputError("", "push", "must be in [0, 5] m/s");
  if (push > 0) {
    LipPushOptions po;
    po.max_speed_change = push, po.seed = push_seed;
    r.options.disturb = randomLipPushes(po);
  }
  const Corridor& c = corridor.corridor();
  WorkHook hook(std::move(progress));
  SequentialMpcOptions run = r.options;
  run.disturb = [&hook, inner = r.options.disturb](int k, LipState& x) {
    if (inner) inner(k, x);
    hook.report("plan: steps", k, 0);
  };
  r.plan = withoutGil([&] { return runSequentialMpc(scene, c, run); });
  return r;
}

nlohmann::ordered_json planDocument(const PlanRun& r) {
  return planToJson(r.plan, r.options, r.scene.name,
                    corridorToJson(r.corridor.corridor(), r.scene.name, r.corridor.result.timing));
}

/// Per step: a 1-D array of value(step).
template <class T, class F>
pyb::array_t<T> stepSeries(const PlanRun& r, F&& value) {
  std::vector<T> v;
  for (const PlanStep& s : r.plan.steps) v.push_back(value(s));
  return seriesArray(v);
}

/// Per step: an (n, k) array, row(step, out).
template <class F>
DoubleArray stepTable(const PlanRun& r, size_t k, F&& row) {
  return tableArray(r.plan.steps.size(), k, [&](size_t i, double* out) { row(r.plan.steps[i], out); });
}

/// Per step: a list of names.
template <class F>
pyb::list stepNames(const PlanRun& r, F&& name) {
  pyb::list l;
  for (const PlanStep& s : r.plan.steps) l.append(std::string(name(s)));
  return l;
}

/// The smallest clearances of each step's continuous LIP path: (n, 2) [static, moving] (inf without obstacles).
DoubleArray stepClearances(const PlanRun& r) {
  return stepTable(r, 2, [&](const PlanStep& s, double* row) {
    PathClearance c;
    addStepClearance(r.scene, r.options.lip, s.x, s.u, s.t, r.options.lip.T, &c);
    row[0] = c.statics.value, row[1] = c.moving.value;
  });
}

void bindStepArrays(pyb::class_<PlanRun>& c) {
  c.def_property_readonly("k", [](const PlanRun& r) { return stepSeries<int>(r, [](auto& s) { return s.k; }); })
      .def_property_readonly(
          "t", [](const PlanRun& r) { return stepSeries<double>(r, [](auto& s) { return s.t; }); }, "s, k T")
      .def_property_readonly(
          "x",
          [](const PlanRun& r) {
            return stepTable(r, 5, [](const PlanStep& s, double* o) { Eigen::Map<LipState>{o} = s.x; });
          },
          "(n, 5) state at each step's start")
      .def_property_readonly(
          "u",
          [](const PlanRun& r) {
            return stepTable(r, 3, [](const PlanStep& s, double* o) { Eigen::Map<LipInput>{o} = s.u; });
          },
          "(n, 3) input [u^x, u^y, u^theta]")
      .def_property_readonly(
          "footholds",
          [](const PlanRun& r) {
            return stepTable(r, 2, [](const PlanStep& s, double* o) { o[0] = s.foot(0), o[1] = s.foot(1); });
          },
          "(n, 2) placed foot")
      .def_property_readonly(
          "headings", [](const PlanRun& r) { return stepSeries<double>(r, [](auto& s) { return s.foot(2); }); },
          "rad, the placed foot's heading theta + u^theta")
      .def_property_readonly(
          "dcm",
          [](const PlanRun& r) {
            const double omega = r.options.lip.omega();
            return stepTable(r, 2, [omega](const PlanStep& s, double* o) { Eigen::Map<Vec2>{o} = dcmOf(s.x, omega); });
          },
          "(n, 2) DCM C x + C xdot / omega at each step's start")
      .def_property_readonly(
          "sides", [](const PlanRun& r) { return stepNames(r, [](auto& s) { return toString(s.side); }); },
          "the placed foot, left | right")
      .def_property_readonly(
          "mpc_index", [](const PlanRun& r) { return stepSeries<int>(r, [](auto& s) { return s.mpc_index; }); },
          "i of MPC(i)")
      .def_property_readonly("solve_ms",
                             [](const PlanRun& r) { return stepSeries<double>(r, [](auto& s) { return s.solve_ms; }); })
      .def_property_readonly("iterations",
                             [](const PlanRun& r) { return stepSeries<int>(r, [](auto& s) { return s.iterations; }); })
      .def_property_readonly(
          "solver_status",
          [](const PlanRun& r) { return stepNames(r, [](auto& s) { return toString(s.solver_status); }); })
      .def_property_readonly(
          "recovery", [](const PlanRun& r) { return stepNames(r, [](auto& s) { return toString(s.recovery); }); },
          "Remark 3 recovery of each step (none when solved)")
      .def_property_readonly(
          "predicted",
          [](const PlanRun& r) {
            pyb::list l;
            for (const PlanStep& s : r.plan.steps) l.append(pointsArray(s.predicted));
            return l;
          },
          "per step, the (N, 2) predicted outputs")
      .def("step_clearances", &stepClearances,
           "(n, 2) smallest clearance (m) of each step's continuous LIP path from the static and the moving "
           "obstacles (inf without any)");
}

void bindResult(pyb::module_& m) {
  pyb::class_<PlanRun> c(m, "PlanResult",
                         "The LIP plan of a scene (stride.plan). Per-step arrays have one row per "
                         "step k; the state x is [x, xd, y, yd, theta] (paper (1)-(2)).");
  c.def_property_readonly(
       "status", [](const PlanRun& r) { return std::string(toString(r.plan.status)); },
       "reached | collided | stuck | infeasible")
      .def_property_readonly("reached", [](const PlanRun& r) { return r.plan.status == PlanStatus::Reached; })
      .def_property_readonly("reason", [](const PlanRun& r) { return r.plan.reason; })
      .def_property_readonly(
          "distance", [](const PlanRun& r) { return r.plan.distance; }, "m, COM path length")
      .def_property_readonly("options", [](const PlanRun& r) { return r.options; })
      .def_property_readonly("corridor", [](const PlanRun& r) { return r.corridor; })
      .def_property_readonly(
          "clearance",
          [](const PlanRun& r) {
            nlohmann::ordered_json j;
            clearanceToJson(r.plan.clearance, j);
            return pythonJson(j);
          },
          "min_static_clearance, min_moving_clearance and when / which (the plan file's fields)")
      .def_property_readonly("replans", [](const PlanRun& r) { return pythonJson(replansToJson(r.plan.replans)); })
      .def(
          "to_json", [](const PlanRun& r) { return pythonJson(planDocument(r)); },
          "The sc-plan/1 document (`stride plan -o`) as a dict.")
      .def(
          "save",
          [](const PlanRun& r, const std::string& path) { writeFileAtomic(path, planDocument(r).dump(1) + "\n"); },
          pyb::arg("path"), "Writes the plan file as `stride plan -o` does.")
      .def("__len__", [](const PlanRun& r) { return r.plan.steps.size(); })
      .def("__repr__", [](const PlanRun& r) {
        return "PlanResult(" + std::string(toString(r.plan.status)) + ", " + std::to_string(r.plan.steps.size()) +
               " steps)";
      });
  bindStepArrays(c);
}

}  // namespace

void bindPlan(pyb::module_& m) {
  bindResult(m);
  m.def("plan", &plan, pyb::arg("scene"), pyb::arg("corridor"), pyb::arg("options") = SequentialMpcOptions{},
        pyb::arg("push") = 0.0, pyb::arg("push_seed") = 1u, pyb::arg("progress") = pyb::none(),
        "The sequential MPC on the LIP from the scene's start to its goal in `corridor` (a CorridorResult), as "
        "`stride plan` runs it: options.pipeline is the corridor's options; push (m/s, 0..5) and push_seed are "
        "--push and --push-seed. Without the GIL; progress(label, done, total) at most every 0.1 s; Ctrl-C raises "
        "KeyboardInterrupt.");
}

}  // namespace stride::py
