// stride.build_corridor: the seed path and Algorithm 1 (buildCorridorForScene, as `stride corridor`), without the
// GIL; each polytope as arrays (A, b, vertices, the MVIE, the seed), the waypoints, the overlap radii, the timing
// and the construction trace (sc-trace/1 events, the steps the GUI shows).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "planner/core/atomic_file.h"
#include "planner/exact/exact_checks.h"
#include "planner/scene/scene_io.h"
#include "planner/corridor/trace.h"
#include "python/arrays.h"
#include "python/bindings.h"
#include "python/corridor_build.h"
#include "python/work_hook.h"

namespace stride::py {

namespace pyb = pybind11;

const Corridor& CorridorBuild::corridor() const {
  if (!result.ok) throw std::runtime_error("no corridor: " + result.reason);
  return result.corridor.corridor;
}

void checkScene(const Scene& scene) { validateScene(scene, scene.name.empty() ? "<scene>" : scene.name); }

namespace {

/// Records the trace when asked to and reports at every IRIS step (done: the polytopes generated so far).
class HookedRecorder : public TraceRecorder {
 public:
  HookedRecorder(WorkHook& hook, bool record) : hook_(hook), record_(record) {}
  void seedPath(const std::vector<Vec2>& p) override {
    if (record_) TraceRecorder::seedPath(p);
  }
  void seedChosen(const Vec2& s, const std::string& why) override {
    if (record_) TraceRecorder::seedChosen(s, why);
  }
  void irisIteration(int i, const Ellipse& e, const HPolytope& h, const std::optional<Ellipse>& next,
                     bool inside) override {
    if (record_) TraceRecorder::irisIteration(i, e, h, next, inside);
    hook_.report("corridor: polytopes", polytopes_, 0);
  }
  void polytopeGenerated(int id, const Vec2& s, const HPolytope& h, const Ellipse& e) override {
    if (record_) TraceRecorder::polytopeGenerated(id, s, h, e);
    hook_.report("corridor: polytopes", ++polytopes_, 0);
  }
  void chebyshevCenter(int a, int b, const std::optional<ChebyshevBall>& ball) override {
    if (record_) TraceRecorder::chebyshevCenter(a, b, ball);
  }
  void lineIntersect(int id, const Vec2& from, const Vec2& to, const Vec2& p) override {
    if (record_) TraceRecorder::lineIntersect(id, from, to, p);
  }
  void chainAppended(int index, int id, const std::optional<Vec2>& w) override {
    if (record_) TraceRecorder::chainAppended(index, id, w);
  }
  void finished(bool ok, const std::string& message) override {
    if (record_) TraceRecorder::finished(ok, message);
  }

 private:
  WorkHook& hook_;
  bool record_;
  int polytopes_ = 0;
};

CorridorBuild buildCorridor(const Scene& scene, const CorridorPipelineOptions& options, bool trace,
                            pyb::object progress) {
  checkScene(scene);
  WorkHook hook(std::move(progress));
  CorridorBuild b;
  b.options = options, b.scene = scene.name, b.traced = trace;
  withoutGil([&] {
    HookedRecorder recorder(hook, trace);
    b.result = buildCorridorForScene(scene, options, &recorder, &hook);
    if (trace) b.trace = recorder.events();
    return 0;
  });
  return b;
}

nlohmann::ordered_json traceDocument(const CorridorBuild& b) {
  if (!b.traced) throw std::invalid_argument("trace: not recorded (build_corridor(..., trace=True))");
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const auto& e : b.trace) events.push_back(e);
  return {{"format", "sc-trace/1"}, {"scene", b.scene}, {"events", events}};
}

void bindPolytope(pyb::module_& m) {
  pyb::class_<CorridorPolytope>(m, "CorridorPolytope",
                                "H_i = {y | A y <= b} of the corridor (rows of A unit "
                                "normals), the MVIE IRIS ended with (C, d: {C u + d, |u| <= 1}) and its seed.")
      .def_property_readonly("A", [](const CorridorPolytope& p) { return Eigen::MatrixX2d(p.polytope.P); })
      .def_property_readonly("b", [](const CorridorPolytope& p) { return Eigen::VectorXd(p.polytope.b); })
      .def_property_readonly(
          "vertices", [](const CorridorPolytope& p) { return pointsArray(vertices(p.polytope)); },
          "(n, 2) counter-clockwise")
      .def_property_readonly("area", [](const CorridorPolytope& p) { return polygonArea(vertices(p.polytope)); })
      .def_property_readonly("ellipse_C", [](const CorridorPolytope& p) { return p.ellipse.C; })
      .def_property_readonly("ellipse_d", [](const CorridorPolytope& p) { return p.ellipse.d; })
      .def_property_readonly("seed", [](const CorridorPolytope& p) { return p.seed; })
      .def(
          "contains", [](const CorridorPolytope& p, const Vec2& y, double tol) { return p.polytope.contains(y, tol); },
          pyb::arg("y"), pyb::arg("tol") = 0.0);
}

void bindResult(pyb::module_& m) {
  pyb::class_<CorridorBuild>(m, "CorridorResult", "Seed path and safe corridor of a scene (stride.build_corridor).")
      .def_property_readonly("ok", [](const CorridorBuild& b) { return b.result.ok; })
      .def_property_readonly(
          "reason", [](const CorridorBuild& b) { return b.result.reason; }, "why it failed")
      .def_property_readonly("scene", [](const CorridorBuild& b) { return b.scene; })
      .def_property_readonly("options", [](const CorridorBuild& b) { return b.options; })
      .def_property_readonly(
          "seed_path", [](const CorridorBuild& b) { return pointsArray(b.result.seed_path.path); },
          "(K, 2): start, p_1..p_K, goal after shortcutting")
      .def_property_readonly("raw_seed_path",
                             [](const CorridorBuild& b) { return pointsArray(b.result.seed_path.raw_path); })
      .def_property_readonly("seed_path_iterations",
                             [](const CorridorBuild& b) { return b.result.seed_path.iterations; })
      .def_property_readonly("seed_path_length", [](const CorridorBuild& b) { return b.result.seed_path.length(); })
      .def_property_readonly(
          "polytopes", [](const CorridorBuild& b) { return b.result.corridor.corridor.polytopes; },
          "list of CorridorPolytope H_0..H_{M-1}")
      .def_property_readonly(
          "waypoints", [](const CorridorBuild& b) { return pointsArray(b.result.corridor.corridor.waypoints); },
          "(M, 2): w_1..w_M, w_i the Chebyshev centre of H_{i-1} ∩ H_i, w_M the goal")
      .def_property_readonly(
          "overlap_radius",
          [](const CorridorBuild& b) { return seriesArray(b.result.corridor.corridor.overlap_radius); },
          "(M-1,): Chebyshev radius of H_i ∩ H_{i+1}")
      .def(
          "union_area",
          [](const CorridorBuild& b) {
            std::vector<HPolytope> hs;
            for (const CorridorPolytope& p : b.corridor().polytopes) hs.push_back(p.polytope);
            return withoutGil([&] { return exactUnionArea(hs); });
          },
          "m^2, the exact area of the polytopes' union (CGAL), as `stride bench corridor` reports it")
      .def(
          "check_exact",
          [](const CorridorBuild& b) {
            const Corridor& c = b.corridor();
            const CorridorCheck k =
                withoutGil([&] { return checkCorridorExact(c, b.result.obstacles.polygons, c.seed_path.front()); });
            pyb::dict d;
            d["ok"] = k.ok(), d["obstacle_free"] = k.obstacle_free, d["connected"] = k.connected;
            d["waypoints_inside"] = k.waypoints_inside, d["start_inside"] = k.start_inside;
            d["seeds_inside"] = k.seeds_inside, d["worst_obstacle_overlap"] = k.worst_obstacle_overlap;
            d["first_problem"] = k.first_problem;
            return d;
          },
          "The exact checks (CGAL) of `stride bench corridor`'s 'exactly valid': polytopes free of the inflated "
          "obstacles, consecutive ones overlapping, waypoints, start and seeds strictly inside; a dict")
      .def_property_readonly("iris_calls", [](const CorridorBuild& b) { return b.result.corridor.iris_calls; })
      .def_property_readonly("thin_overlaps", [](const CorridorBuild& b) { return b.result.corridor.thin_overlaps; })
      .def_property_readonly("seed_path_ms", [](const CorridorBuild& b) { return b.result.timing.seed_path_ms; })
      .def_property_readonly("corridor_ms", [](const CorridorBuild& b) { return b.result.timing.corridor_ms; })
      .def_property_readonly(
          "trace",
          [](const CorridorBuild& b) -> pyb::object {
            if (!b.traced) return pyb::none();
            pyb::list l;
            for (const auto& e : b.trace) l.append(pythonJson(e));
            return std::move(l);
          },
          "the construction's events (sc-trace/1, docs/corridor-format.md) with trace=True, else None")
      .def(
          "to_json",
          [](const CorridorBuild& b) { return pythonJson(corridorToJson(b.corridor(), b.scene, b.result.timing)); },
          "The sc-corridor/1 document (`stride corridor -o`) as a dict.")
      .def(
          "save",
          [](const CorridorBuild& b, const std::string& path) {
            writeFileAtomic(path, corridorToJson(b.corridor(), b.scene, b.result.timing).dump(1) + "\n");
          },
          pyb::arg("path"), "Writes the corridor file as `stride corridor -o` does.")
      .def(
          "save_trace",
          [](const CorridorBuild& b, const std::string& path) {
            writeFileAtomic(path, traceDocument(b).dump(1) + "\n");
          },
          pyb::arg("path"), "Writes the trace file as `stride corridor --trace` does.")
      .def("__len__", [](const CorridorBuild& b) { return b.result.corridor.corridor.size(); })
      .def("__repr__", [](const CorridorBuild& b) {
        return b.result.ok ? "CorridorResult('" + b.scene + "', " + std::to_string(b.result.corridor.corridor.size()) +
                                 " polytopes)"
                           : "CorridorResult('" + b.scene + "', failed: " + b.result.reason + ")";
      });
}

}  // namespace

void bindCorridor(pyb::module_& m) {
  bindPolytope(m);
  bindResult(m);
  m.def("build_corridor", &buildCorridor, pyb::arg("scene"), pyb::arg("options") = CorridorPipelineOptions{},
        pyb::arg("trace") = false, pyb::arg("progress") = pyb::none(),
        "Seed path + safe corridor (Algorithm 1) of `scene`, as `stride corridor` builds it (same options, same "
        "corridor). Runs without the GIL; progress(label, done, total) is called at most every 0.1 s; Ctrl-C "
        "raises KeyboardInterrupt. A failure is a result with ok False and its reason.");
}

}  // namespace stride::py
