// stride.Scene (sc-scene/1, docs/scene-format.md): load, save, validate, build in code; obstacles as (n, 2)
// vertex arrays, moving obstacles with their paths as (n, 4) arrays [t, x, y, yaw]; the generated scene sets.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "planner/scene/crossing_scenes.h"
#include "planner/scene/map_generator.h"
#include "planner/scene/scene_io.h"
#include "planner/scene/traffic_scenes.h"
#include "python/arrays.h"
#include "python/bindings.h"

namespace stride::py {

namespace pyb = pybind11;

namespace {

LoopMode loopMode(const std::string& s) {
  if (s == "once") return LoopMode::Once;
  if (s == "repeat") return LoopMode::Repeat;
  if (s == "pingpong") return LoopMode::PingPong;
  throw std::invalid_argument("loop: unknown loop mode \"" + s + "\" (expected once, repeat or pingpong)");
}

DoubleArray pathArray(const std::vector<PathPoint>& path) {
  return tableArray(path.size(), 4, [&](size_t i, double* r) {
    r[0] = path[i].t, r[1] = path[i].p.x(), r[2] = path[i].p.y(), r[3] = path[i].yaw;
  });
}

std::vector<PathPoint> arrayPath(const DoubleArray& a) {
  if (a.ndim() != 2 || (a.shape(1) != 3 && a.shape(1) != 4))
    throw std::invalid_argument("path: expected an (n, 4) array of [t, x, y, yaw] (or (n, 3), yaw 0)");
  auto r = a.unchecked<2>();
  std::vector<PathPoint> path;
  for (pyb::ssize_t i = 0; i < r.shape(0); ++i)
    path.push_back({r(i, 0), Vec2(r(i, 1), r(i, 2)), a.shape(1) == 4 ? r(i, 3) : 0.0});
  return path;
}

MovingObstacle movingObstacle(const Vec2& semi_axes, const DoubleArray& path, const std::string& loop) {
  return MovingObstacle{semi_axes, arrayPath(path), loopMode(loop)};
}

void bindMovingObstacle(pyb::module_& m) {
  pyb::class_<MovingObstacle>(
      m, "MovingObstacle", "An elliptical obstacle on a known path (Sec. III-B-2), not inflated by the robot radius.")
      .def(pyb::init(&movingObstacle), pyb::arg("semi_axes"), pyb::arg("path"), pyb::arg("loop") = "once",
           "semi_axes (m, along its own x and y), path: (n, 4) [t, x, y, yaw] with increasing t, loop: once | "
           "repeat | pingpong.")
      .def_readwrite("semi_axes", &MovingObstacle::semi_axes)
      .def_property(
          "path", [](const MovingObstacle& o) { return pathArray(o.path); },
          [](MovingObstacle& o, const DoubleArray& a) { o.path = arrayPath(a); }, "(n, 4) array [t, x, y, yaw]")
      .def_property(
          "loop", [](const MovingObstacle& o) { return std::string(toString(o.loop)); },
          [](MovingObstacle& o, const std::string& s) { o.loop = loopMode(s); }, "once | repeat | pingpong")
      .def(
          "pose_at",
          [](const MovingObstacle& o, double t) {
            const ObstaclePose q = o.poseAt(t);
            return pyb::make_tuple(q.center.x(), q.center.y(), q.yaw);
          },
          pyb::arg("t"), "(x, y, yaw) at time t (s).")
      .def("__repr__", [](const MovingObstacle& o) {
        return "MovingObstacle(semi_axes=(" + std::to_string(o.semi_axes.x()) + ", " + std::to_string(o.semi_axes.y()) +
               "), " + std::to_string(o.path.size()) + " path points, loop='" + toString(o.loop) + "')";
      });
}

void bindSceneClass(pyb::module_& m) {
  pyb::class_<Scene>(m, "Scene",
                     "A planning problem (sc-scene/1): workspace, robot radius, start, goal, static "
                     "convex obstacles (counter-clockwise vertex arrays) and moving elliptical ones.")
      .def(pyb::init<>())
      .def_readwrite("name", &Scene::name)
      .def_property(
          "workspace",
          [](const Scene& s) {
            return pointsArray({s.workspace.min, s.workspace.max});
          },
          [](Scene& s, const DoubleArray& a) {
            const auto p = arrayPoints(a, "workspace");
            if (p.size() != 2) throw std::invalid_argument("workspace: expected [[xmin, ymin], [xmax, ymax]]");
            s.workspace = Box2{p[0], p[1]};
          },
          "(2, 2) array [[xmin, ymin], [xmax, ymax]], m")
      .def_readwrite("robot_radius", &Scene::robot_radius, "m")
      .def_readwrite("start", &Scene::start, "m")
      .def_readwrite("goal", &Scene::goal, "m")
      .def_property(
          "static_obstacles",
          [](const Scene& s) {
            pyb::list l;
            for (const ConvexPolygon& p : s.static_obstacles) l.append(pointsArray(p.vertices));
            return l;
          },
          [](Scene& s, const std::vector<DoubleArray>& polys) {
            s.static_obstacles.clear();
            for (size_t i = 0; i < polys.size(); ++i)
              s.static_obstacles.push_back({arrayPoints(polys[i], "static_obstacles[" + std::to_string(i) + "]")});
          },
          "list of (n, 2) vertex arrays, convex and counter-clockwise (a copy: assign the list to change it)")
      .def(
          "add_obstacle",
          [](Scene& s, const DoubleArray& v) { s.static_obstacles.push_back({arrayPoints(v, "vertices")}); },
          pyb::arg("vertices"), "Appends a static obstacle, an (n, 2) vertex array (checked by validate()).")
      .def_readwrite("moving_obstacles", &Scene::moving_obstacles,
                     "list of MovingObstacle (a copy: assign the list to change it)")
      .def(
          "add_moving_obstacle",
          [](Scene& s, const Vec2& semi_axes, const DoubleArray& path, const std::string& loop) {
            s.moving_obstacles.push_back(movingObstacle(semi_axes, path, loop));
          },
          pyb::arg("semi_axes"), pyb::arg("path"), pyb::arg("loop") = "once", "Appends a MovingObstacle.")
      .def(
          "validate", [](const Scene& s, const std::string& file) { validateScene(s, file); },
          pyb::arg("file") = "<scene>",
          "The checks of loading a scene file; raises InputError naming `file`, the field and the problem.")
      .def(
          "save",
          [](const Scene& s, const std::string& path) {
            validateScene(s, path);
            saveScene(s, path);
          },
          pyb::arg("path"), "Validates, then writes the scene file atomically.")
      .def(
          "to_json", [](const Scene& s) { return sceneToJson(s).dump(1); }, "The sc-scene/1 document as text.")
      .def("__eq__", [](const Scene& a, const Scene& b) { return a == b; })
      .def("copy", [](const Scene& s) { return Scene(s); })
      .def("__repr__", [](const Scene& s) {
        return "Scene('" + s.name + "', " + std::to_string(s.static_obstacles.size()) + " static, " +
               std::to_string(s.moving_obstacles.size()) + " moving obstacles)";
      });
}

}  // namespace

void bindScene(pyb::module_& m) {
  bindMovingObstacle(m);
  bindSceneClass(m);
  m.def("load_scene", [](const std::string& path) { return loadScene(path); }, pyb::arg("path"),
        "Reads and validates a scene file (sc-scene/1, within the CLI's size limits); raises InputError with the "
        "CLI's message.");
  m.def("parse_scene", [](const std::string& text, const std::string& file) { return parseScene(text, file); },
        pyb::arg("text"), pyb::arg("file") = "<string>",
        "Parses and validates a scene document; errors name `file`.");
  m.def(
      "generate_map",
      [](const std::string& type, int count, int index, unsigned seed, const MapGenOptions& o) {
        for (MapType t : {MapType::Rect, MapType::RotRect, MapType::Poly})
          if (type == toString(t)) return generateMap(t, count, index, seed, o);
        throw std::invalid_argument("type: unknown map type \"" + type + "\" (expected rect, rotrect, poly)");
      },
      pyb::arg("type"), pyb::arg("count"), pyb::arg("index"), pyb::arg("seed") = 1u,
      pyb::arg("options") = MapGenOptions{},
      "One of the paper's random maps (`stride gen-maps`): type rect | rotrect | poly, `count` obstacles, "
      "deterministic in (type, count, index, seed).");
  m.def("generate_crossing_scene", [](int index, unsigned seed) { return generateCrossingScene(index, seed); },
        pyb::arg("index"), pyb::arg("seed") = 1u,
        "Room `index` of `stride gen-maps --family crossing --types random` (crossing discs), deterministic in "
        "(index, seed).");
  m.def(
      "generate_traffic_scene",
      [](int index, unsigned seed, const std::string& motion) {
        TrafficSceneOptions o;
        o.motion = trafficMotionNamed(motion);
        return generateTrafficScene(index, seed, o);
      },
      pyb::arg("index"), pyb::arg("seed") = 1u, pyb::arg("motion") = "random",
      "Room `index` of `stride gen-maps --family traffic --types random --motion M` (moving ellipses on varied "
      "paths), deterministic in (index, seed, motion).");
}

}  // namespace stride::py
