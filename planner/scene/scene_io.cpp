#include "planner/scene/scene_io.h"

#include <cmath>

#include "planner/core/atomic_file.h"
#include "planner/geometry/inflate.h"
#include "planner/scene/json_reader.h"

namespace stride {
namespace {

std::string fmt(const Vec2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g]", p.x(), p.y());
  return buf;
}

LoopMode parseLoop(const JsonField& f) {
  std::string s = f.string();
  if (s == "once") return LoopMode::Once;
  if (s == "repeat") return LoopMode::Repeat;
  if (s == "pingpong") return LoopMode::PingPong;
  f.fail("unknown loop mode \"" + s + "\" (expected once, repeat or pingpong)");
}

void checkPlacement(const Scene& s, const Vec2& p, const char* what, const std::string& file) {
  if (!s.workspace.contains(p))
    throw InputError(file, what, std::string(what) + " " + fmt(p) + " is outside the workspace");
  if (!s.freeBox().contains(p))
    throw InputError(file, what,
                     std::string(what) + " " + fmt(p) + " is closer than the robot radius to the workspace boundary");
  for (size_t i = 0; i < s.static_obstacles.size(); ++i) {
    ConvexPolygon inflated = inflate(s.static_obstacles[i], s.robot_radius);
    if (contains(inflated, p))
      throw InputError(file, what,
                       std::string(what) + " " + fmt(p) + " is inside static_obstacles[" + std::to_string(i) +
                           "] inflated by the robot radius");
  }
}

/// No moving obstacle may cover the start at t = 0 (the robot would begin inside it) nor rest on the goal for good
/// (a "once" path that ends over it): either would make every run fail, so it is bad input. A periodic obstacle
/// that passes over the goal is a run's business (the robot waits).
void checkMovingPlacement(const Scene& s, const std::string& file) {
  for (size_t i = 0; i < s.moving_obstacles.size(); ++i) {
    const MovingObstacle& m = s.moving_obstacles[i];
    const std::string path = "moving_obstacles[" + std::to_string(i) + "]";
    char buf[200];
    const double at_start = movingClearance(s, static_cast<int>(i), s.start, 0.0);
    if (at_start < 0) {
      std::snprintf(buf, sizeof buf, "covers the start %s at t = 0 (the robot's disc overlaps it by %.3f m)",
                    fmt(s.start).c_str(), -at_start);
      throw InputError(file, path, buf);
    }
    if (m.loop != LoopMode::Once) continue;
    const double t_end = m.path.back().t, at_goal = movingClearance(s, static_cast<int>(i), s.goal, t_end);
    if (at_goal < 0) {
      std::snprintf(buf, sizeof buf, "rests on the goal %s from t = %g s on (its path ends there; the robot's disc "
                    "would overlap it by %.3f m)", fmt(s.goal).c_str(), t_end, -at_goal);
      throw InputError(file, path, buf);
    }
  }
}

std::string vertexLimitProblem(const SceneLimits& limits) {
  return "more than " + std::to_string(limits.max_total_vertices) +
         " vertices in all static obstacles, the limit SceneLimits::max_total_vertices";
}

}  // namespace

void validateScene(const Scene& s, const std::string& file, const SceneLimits& limits) {
  auto finite = [](const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); };
  if (!finite(s.workspace.min) || !finite(s.workspace.max)) throw InputError(file, "workspace", "number is not finite");
  if (!(s.workspace.max.x() > s.workspace.min.x() && s.workspace.max.y() > s.workspace.min.y()))
    throw InputError(file, "workspace", "max must be greater than min in x and y");
  if (!std::isfinite(s.robot_radius) || s.robot_radius < 0)
    throw InputError(file, "robot.radius", "must be a finite number >= 0");
  if (2 * s.robot_radius >= std::min(s.workspace.size().x(), s.workspace.size().y()))
    throw InputError(file, "robot.radius", "the robot does not fit in the workspace");
  size_t total_vertices = 0;
  for (size_t i = 0; i < s.static_obstacles.size(); ++i) {
    const auto& v = s.static_obstacles[i].vertices;
    std::string path = "static_obstacles[" + std::to_string(i) + "].vertices";
    if ((total_vertices += v.size()) > limits.max_total_vertices)
      throw InputError(file, path, vertexLimitProblem(limits));
    for (size_t k = 0; k < v.size(); ++k)
      if (!finite(v[k])) throw InputError(file, path + "[" + std::to_string(k) + "]", "number is not finite");
    if (auto problem = polygonProblem(v)) throw InputError(file, path, *problem);
  }
  for (size_t i = 0; i < s.moving_obstacles.size(); ++i) {
    const auto& m = s.moving_obstacles[i];
    std::string path = "moving_obstacles[" + std::to_string(i) + "]";
    if (!finite(m.semi_axes) || m.semi_axes.x() <= 0 || m.semi_axes.y() <= 0)
      throw InputError(file, path + ".semi_axes", "semi-axes must be finite and > 0");
    if (m.path.empty()) throw InputError(file, path + ".path", "path needs at least one point");
    for (size_t k = 0; k < m.path.size(); ++k) {
      std::string pk = path + ".path[" + std::to_string(k) + "]";
      if (!std::isfinite(m.path[k].t) || !finite(m.path[k].p) || !std::isfinite(m.path[k].yaw))
        throw InputError(file, pk, "number is not finite");
      if (k > 0 && !(m.path[k].t > m.path[k - 1].t)) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "times must increase along the path: t = %g after t = %g", m.path[k].t,
                      m.path[k - 1].t);
        throw InputError(file, pk + ".t", buf);
      }
    }
  }
  checkPlacement(s, s.start, "start", file);
  checkPlacement(s, s.goal, "goal", file);
  checkMovingPlacement(s, file);
}

Scene parseScene(const std::string& text, const std::string& file, const SceneLimits& limits) {
  nlohmann::json j = JsonField::parse(text, file);
  JsonField root(j, file, "");
  if (!j.is_object()) root.fail("expected a JSON object at the top level");
  if (!root.has("format")) throw InputError(file, "format", "missing format tag (expected \"sc-scene/1\")");
  std::string format = root["format"].string();
  if (format != kSceneFormat)
    throw InputError(file, "format", "wrong format tag \"" + format + "\" (expected \"sc-scene/1\")");
  Scene s;
  s.name = root["name"].string();
  s.workspace.min = root["workspace"]["min"].point();
  s.workspace.max = root["workspace"]["max"].point();
  s.robot_radius = root["robot"]["radius"].number();
  s.start = root["start"].point();
  s.goal = root["goal"].point();
  JsonField obs = root["static_obstacles"];
  size_t total_vertices = 0;
  for (size_t i = 0, n = obs.arraySize(); i < n; ++i) {
    JsonField verts = obs[i]["vertices"];
    if ((total_vertices += verts.arraySize()) > limits.max_total_vertices)
      throw InputError(file, "static_obstacles[" + std::to_string(i) + "].vertices", vertexLimitProblem(limits));
    ConvexPolygon poly;
    for (size_t k = 0, nv = verts.arraySize(); k < nv; ++k) poly.vertices.push_back(verts[k].point());
    s.static_obstacles.push_back(std::move(poly));
  }
  JsonField mov = root["moving_obstacles"];
  for (size_t i = 0, n = mov.arraySize(); i < n; ++i) {
    MovingObstacle m;
    m.semi_axes = mov[i]["semi_axes"].point();
    JsonField path = mov[i]["path"];
    for (size_t k = 0, np = path.arraySize(); k < np; ++k) {
      PathPoint pp;
      pp.t = path[k]["t"].number();
      pp.p = path[k]["p"].point();
      pp.yaw = path[k].has("yaw") ? path[k]["yaw"].number() : 0.0;
      m.path.push_back(pp);
    }
    m.loop = mov[i].has("loop") ? parseLoop(mov[i]["loop"]) : LoopMode::Once;
    s.moving_obstacles.push_back(std::move(m));
  }
  validateScene(s, file, limits);
  return s;
}

Scene loadScene(const std::string& path, const SceneLimits& limits) {
  return parseScene(readFile(path, limits.max_file_bytes, "SceneLimits::max_file_bytes"), path, limits);
}

nlohmann::ordered_json sceneToJson(const Scene& s) {
  using nlohmann::ordered_json;
  auto pt = [](const Vec2& p) { return ordered_json::array({p.x(), p.y()}); };
  ordered_json j;
  j["format"] = kSceneFormat;
  j["name"] = s.name;
  j["workspace"] = {{"min", pt(s.workspace.min)}, {"max", pt(s.workspace.max)}};
  j["robot"] = {{"radius", s.robot_radius}};
  j["start"] = pt(s.start);
  j["goal"] = pt(s.goal);
  j["static_obstacles"] = ordered_json::array();
  for (const auto& o : s.static_obstacles) {
    ordered_json verts = ordered_json::array();
    for (const auto& v : o.vertices) verts.push_back(pt(v));
    j["static_obstacles"].push_back({{"vertices", verts}});
  }
  j["moving_obstacles"] = ordered_json::array();
  for (const auto& m : s.moving_obstacles) {
    ordered_json path = ordered_json::array();
    for (const auto& p : m.path) path.push_back({{"t", p.t}, {"p", pt(p.p)}, {"yaw", p.yaw}});
    j["moving_obstacles"].push_back({{"semi_axes", pt(m.semi_axes)}, {"path", path}, {"loop", toString(m.loop)}});
  }
  return j;
}

void saveScene(const Scene& s, const std::string& path) {
  validateScene(s, path);
  writeFileAtomic(path, sceneToJson(s).dump(2) + "\n");
}

bool operator==(const Scene& a, const Scene& b) { return sceneToJson(a) == sceneToJson(b); }

}  // namespace stride
