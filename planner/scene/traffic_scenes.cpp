#include "planner/scene/traffic_scenes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/geometry/ellipse_distance.h"
#include "planner/geometry/polyline.h"

namespace stride {
namespace {

constexpr double kRouteClearance = 0.8;  // m, the route's clearance (generateMap's passage_clearance)
constexpr double kGap = 0.05;            // m, an obstacle's path clearance from static obstacles and walls
constexpr double kTurnRate = 1.0;        // rad/s, turning in place at a waypoint

/// A polyline with its arc length: points at an arc, directions, and the piece between two arcs.
struct Route {
  std::vector<Vec2> p;
  std::vector<double> s;  // arc length at each point

  explicit Route(std::vector<Vec2> points) : p(std::move(points)), s(p.size(), 0.0) {
    for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  }
  double length() const { return s.back(); }
  size_t segment(double arc) const {  // the i with s[i] <= arc <= s[i + 1]
    const size_t i = std::upper_bound(s.begin(), s.end(), arc) - s.begin();
    return std::clamp<size_t>(i, 1, p.size() - 1) - 1;
  }
  Vec2 at(double arc) const {
    const size_t i = segment(arc);
    const double len = s[i + 1] - s[i], u = len > 0 ? std::clamp((arc - s[i]) / len, 0.0, 1.0) : 0.0;
    return p[i] + u * (p[i + 1] - p[i]);
  }
  Vec2 dir(double arc) const {
    const size_t i = segment(arc);
    return (p[i + 1] - p[i]).normalized();
  }
  /// The route from arc a to arc b (either way round): the two end points and the vertices between them.
  std::vector<Vec2> between(double a, double b) const {
    std::vector<Vec2> out{at(a)};
    const double lo = std::min(a, b), hi = std::max(a, b);
    std::vector<Vec2> inner;
    for (size_t i = 0; i < p.size(); ++i)
      if (s[i] > lo && s[i] < hi) inner.push_back(p[i]);
    if (b < a) std::reverse(inner.begin(), inner.end());
    out.insert(out.end(), inner.begin(), inner.end());
    out.push_back(at(b));
    return out;
  }
};

/// Whether a disc of radius r moving along `pts` stays kGap clear of the static obstacles and walls.
bool clearPath(const Scene& s, const std::vector<Vec2>& pts, double r) {
  for (size_t i = 1; i < pts.size(); ++i) {
    const double len = (pts[i] - pts[i - 1]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
    for (int k = 0; k <= n; ++k) {
      const Vec2 q = pts[i - 1] + (static_cast<double>(k) / n) * (pts[i] - pts[i - 1]);
      if (!s.workspace.contains(q, r + kGap)) return false;
      for (const auto& o : s.static_obstacles)
        if (polygonSignedDistance(o, q) < r + kGap) return false;
    }
  }
  return true;
}

double polylineDistance(const std::vector<Vec2>& pts, const Vec2& y) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < pts.size(); ++i) d = std::min(d, segmentDistance(y, pts[i - 1], pts[i]));
  return d;
}

/// The grid route pulled taut: from each point on to the farthest later one the straight way to which keeps the
/// route's clearance (less a grid cell).
std::vector<Vec2> tautRoute(const Scene& s, const std::vector<Vec2>& grid) {
  std::vector<Vec2> out{grid.front()};
  for (size_t i = 0; i + 1 < grid.size();) {
    size_t j = grid.size() - 1;
    while (j > i + 1 && !clearPath(s, {grid[i], grid[j]}, kRouteClearance - 0.1 - kGap)) --j;
    out.push_back(grid[j]);
    i = j;
  }
  return out;
}

/// Key poses along pts at `speed` from t0, facing the way of motion and turning in place at each waypoint; a
/// closed polyline ends turned back to its first heading, so that repeating it has no jump.
std::vector<PathPoint> timedPath(std::vector<Vec2> pts, double speed, double t0) {
  pts.erase(std::unique(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return (a - b).norm() < 1e-6; }),
            pts.end());
  auto heading = [&](size_t i) { return std::atan2(pts[i].y() - pts[i - 1].y(), pts[i].x() - pts[i - 1].x()); };
  double t = t0, yaw = heading(1);
  std::vector<PathPoint> path{{t, pts[0], yaw}};
  auto turnTo = [&](double h, const Vec2& at) {
    const double turn = std::remainder(h - yaw, 2 * M_PI);
    if (std::abs(turn) < 1e-9) return;
    t += std::abs(turn) / kTurnRate;
    yaw += turn;
    path.push_back({t, at, std::remainder(yaw, 2 * M_PI)});
  };
  for (size_t i = 1; i < pts.size(); ++i) {
    turnTo(heading(i), pts[i - 1]);
    t += (pts[i] - pts[i - 1]).norm() / speed;
    path.push_back({t, pts[i], std::remainder(yaw, 2 * M_PI)});
  }
  if ((pts.back() - pts.front()).norm() < 1e-6) turnTo(heading(1), pts.back());
  return path;
}

struct Draw {
  const Scene& s;
  const Route& route;
  const TrafficSceneOptions& opt;
  std::mt19937_64& rng;
  double r;  // the obstacle's major semi-axis
  std::uniform_real_distribution<double> U{0, 1};

  double u() { return U(rng); }
  double speed() { return opt.min_speed + (opt.max_speed - opt.min_speed) * u(); }
  double jitter() { return (2 * u() - 1) * opt.timing_jitter; }
  double robotAt(double arc) const { return arc / opt.robot_speed; }  // s, when the robot is there
  Vec2 across(double arc) const { const Vec2 d = route.dir(arc); return Vec2(-d.y(), d.x()); }
  /// A resting place beside the route at `arc`: far enough aside that the robot passes it.
  Vec2 aside(double arc) {
    const double side = u() < 0.5 ? -1 : 1, off = r + s.robot_radius + 0.5 + 1.5 * u();
    return route.at(arc) + side * off * across(arc) + (u() - 0.5) * route.dir(arc);
  }

  /// From c along dir as far as the way stays clear, up to `most`: at least far enough for the robot to pass.
  Vec2 reach(const Vec2& c, const Vec2& dir, double most) const {
    double len = r + s.robot_radius + 0.2;
    while (len + 0.1 <= most && clearPath(s, {c, c + (len + 0.1) * dir}, r)) len += 0.1;
    return c + len * dir;
  }
  MovingObstacle bend() {
    const double L = route.length(), arc = (0.25 + 0.5 * u()) * L, angle = (u() - 0.5) * M_PI / 3;
    const Vec2 c = route.at(arc), d = route.dir(arc), dir = std::cos(angle) * across(arc) + std::sin(angle) * d;
    const double sign = u() < 0.5 ? 1 : -1, v = speed();
    const Vec2 a = reach(c, -sign * dir, 2 + 3 * u()), b = reach(c, sign * dir, 2 + 3 * u());
    const Vec2 m = c + 3 * (u() - 0.5) * d;
    MovingObstacle o;
    const double loop = u();
    o.loop = loop < 1.0 / 3 ? LoopMode::Once : loop < 2.0 / 3 ? LoopMode::PingPong : LoopMode::Repeat;
    std::vector<Vec2> pts{a, m, b};
    if (o.loop == LoopMode::Repeat) pts.insert(pts.end(), {2 * c - m, a});  // back through the mirrored bend
    o.path = timedPath(pts, v, std::max(0.0, robotAt(arc) + jitter() - (m - a).norm() / v));
    return o;
  }
  MovingObstacle headOn() {
    const double L = route.length(), from = (0.6 + 0.2 * u()) * L, to = (0.3 + 0.15 * u()) * L, v = speed();
    const double meet = to + (from - to) * u();
    std::vector<Vec2> pts = route.between(from, to);
    pts.push_back(aside(to));
    MovingObstacle o;
    o.path = timedPath(pts, v, std::max(0.0, robotAt(meet) + jitter() - (from - meet) / v));
    return o;
  }
  MovingObstacle follow() {
    const double L = route.length(), from = (0.2 + 0.15 * u()) * L, to = (0.6 + 0.2 * u()) * L, v = 0.1 + 0.1 * u();
    std::vector<Vec2> pts = route.between(from, to);
    pts.push_back(aside(to));
    MovingObstacle o;
    o.path = timedPath(pts, v, std::max(0.0, robotAt(from - 2 - 4 * u())));  // the robot 2-6 m behind it
    return o;
  }
  MovingObstacle patrol() {
    const double arc = (0.3 + 0.4 * u()) * route.length(), rho = 1.2 + 1.3 * u(), phi = 2 * M_PI * u();
    const Vec2 c = route.at(arc) + 2 * (u() - 0.5) * across(arc);
    const int k = u() < 0.5 ? 3 : 4;
    const double sign = u() < 0.5 ? 1 : -1;
    std::vector<Vec2> pts;
    for (int i = 0; i < k; ++i) {
      const double a = phi + sign * 2 * M_PI * i / k + 0.6 * (u() - 0.5);
      pts.push_back(c + rho * Vec2(std::cos(a), std::sin(a)));
    }
    pts.push_back(pts.front());
    MovingObstacle o;
    o.loop = LoopMode::Repeat;
    o.path = timedPath(pts, speed(), 0.0);
    return o;
  }
};

/// Whether o follows the family's rules in s (the header's): clear of obstacles, walls, start and goal, and at rest
/// (with the obstacles already placed at rest) leaving the room passable.
bool admissible(const Scene& s, const MovingObstacle& o) {
  std::vector<Vec2> pts;
  for (const auto& q : o.path) pts.push_back(q.p);
  const double r = std::max(o.semi_axes.x(), o.semi_axes.y()), keep = r + s.robot_radius + 1.0;
  if (pts.size() < 2 || !clearPath(s, pts, r)) return false;
  if (polylineDistance(pts, s.start) < keep || polylineDistance(pts, s.goal) < keep) return false;
  if (o.loop != LoopMode::Once) return true;
  Scene with = s;
  with.moving_obstacles.push_back(o);
  return passable(withParkedObstacles(with, std::numeric_limits<double>::infinity()), kRouteClearance);
}

}  // namespace

const char* toString(TrafficMotion m) {
  switch (m) {
    case TrafficMotion::Bend: return "bend";
    case TrafficMotion::HeadOn: return "headon";
    case TrafficMotion::Follow: return "follow";
    case TrafficMotion::Patrol: return "patrol";
  }
  return "bend";
}

std::optional<TrafficMotion> trafficMotionNamed(const std::string& name) {
  for (TrafficMotion m : kTrafficMotions)
    if (name == toString(m)) return m;
  if (name == "random") return std::nullopt;
  throw std::invalid_argument("unknown motion \"" + name + "\" (expected bend, headon, follow, patrol, random)");
}

Scene generateTrafficScene(int index, unsigned seed, const TrafficSceneOptions& opt) {
  RoomDraw d = drawRoom("traffic", 13u, index, seed, opt.room);
  Scene& s = d.scene;
  std::mt19937_64& rng = d.rng;
  std::uniform_real_distribution<double> U(0, 1);
  const Route route(tautRoute(s, passageRoute(s, kRouteClearance)));
  const int movers = opt.min_movers + static_cast<int>(U(rng) * (opt.max_movers - opt.min_movers + 1));
  for (int q = 0; q < movers; ++q) {
    const TrafficMotion motion = opt.motion.value_or(static_cast<TrafficMotion>(static_cast<int>(U(rng) * 4) % 4));
    for (int tries = 0; tries < 100; ++tries) {
      const double a = opt.min_semi_axis + (opt.max_semi_axis - opt.min_semi_axis) * U(rng), b = a * (0.5 + 0.5 * U(rng));
      Draw draw{s, route, opt, rng, a};
      MovingObstacle o = motion == TrafficMotion::Bend     ? draw.bend()
                         : motion == TrafficMotion::HeadOn ? draw.headOn()
                         : motion == TrafficMotion::Follow ? draw.follow()
                                                           : draw.patrol();
      o.semi_axes = Vec2(a, b);
      if (!admissible(s, o)) continue;
      s.moving_obstacles.push_back(std::move(o));
      break;
    }
  }
  return d.scene;
}

}  // namespace stride
