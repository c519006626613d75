#include "planner/mpc/path_timing.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace stride {

double PathSchedule::at(double t) const {
  if (s.empty()) return 0;
  const double n = (t - t0) / dt;
  if (n <= 0) return s.front();
  const size_t k = static_cast<size_t>(n);
  if (k + 1 >= s.size()) return s.back();
  const double f = n - static_cast<double>(k);
  return s[k] + f * (s[k + 1] - s[k]);
}

SchedulePath::SchedulePath(std::vector<Vec2> points, std::vector<const HPolytope*> passages)
    : points_(std::move(points)), passages_(std::move(passages)) {
  if (points_.empty()) points_.push_back(Vec2::Zero());
  if (points_.size() == 1) points_.push_back(points_.front());
  if (static_cast<int>(passages_.size()) != segments()) passages_.clear();
  cum_.push_back(0);
  for (size_t k = 1; k < points_.size(); ++k) cum_.push_back(cum_.back() + (points_[k] - points_[k - 1]).norm());
}

int SchedulePath::segmentAt(double s) const {
  const int k = static_cast<int>(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin()) - 1;
  return std::clamp(k, 0, segments() - 1);
}

Vec2 SchedulePath::pointAt(double s) const {
  s = std::clamp(s, 0.0, length());
  const int k = segmentAt(s);
  const double len = cum_[k + 1] - cum_[k];
  return len > 0 ? points_[k] + (s - cum_[k]) / len * (points_[k + 1] - points_[k]) : points_[k];
}

std::pair<Vec2, Vec2> SchedulePath::chordAt(double s, double half_width) const {
  const Vec2 p = pointAt(s);
  if (passages_.empty()) return {p, p};
  const int k = segmentAt(std::clamp(s, 0.0, length()));
  const Vec2 e = points_[k + 1] - points_[k];
  if (e.norm() <= 0) return {p, p};
  const Vec2 n(-e.y() / e.norm(), e.x() / e.norm());
  // p + lambda n in {P y <= b}: lambda in [lo, hi], within the half width.
  const HPolytope& h = *passages_[k];
  double lo = -half_width, hi = half_width;
  for (int j = 0; j < h.faces(); ++j) {
    const double a = h.P.row(j).dot(n), room = h.b(j) - h.P.row(j).dot(p);
    if (std::abs(a) < 1e-12) continue;
    if (a > 0) hi = std::min(hi, room / a);
    else lo = std::max(lo, room / a);
  }
  if (lo > 0 || hi < 0) return {p, p};  // p outside its passage (a corner cut): the point alone
  return {p + lo * n, p + hi * n};
}

double SchedulePath::project(const Vec2& y, double near, double reach) const {
  double best = 1e300, s = std::clamp(near, 0.0, length());
  for (int k = 0; k < segments(); ++k) {
    if (cum_[k + 1] < near - reach || cum_[k] > near + reach) continue;
    const Vec2 a = points_[k], e = points_[k + 1] - a;
    const double lo = std::clamp((near - reach - cum_[k]) / std::max(e.norm(), 1e-12), 0.0, 1.0);
    const double hi = std::clamp((near + reach - cum_[k]) / std::max(e.norm(), 1e-12), 0.0, 1.0);
    const double u = e.squaredNorm() > 0 ? std::clamp((y - a).dot(e) / e.squaredNorm(), lo, hi) : 0.0;
    if (const double d = (a + u * e - y).norm(); d < best) best = d, s = cum_[k] + u * e.norm();
  }
  return s;
}

namespace {

/// m/s: the fastest the obstacle's boundary moves (its centre, plus its turn at its largest semi-axis).
double boundarySpeed(const MovingObstacle& o) {
  double v = 0;
  const double r = o.semi_axes.maxCoeff();
  for (size_t k = 1; k < o.path.size(); ++k) {
    const double dt = o.path[k].t - o.path[k - 1].t;
    const double turn = std::abs(std::remainder(o.path[k].yaw - o.path[k - 1].yaw, 2 * M_PI));
    v = std::max(v, ((o.path[k].p - o.path[k - 1].p).norm() + turn * r) / dt);
  }
  return v;
}

/// m: the robot's disc grown by the clearance and by half a layer's motion of the robot (ds) and of the obstacle:
/// the obstacle grown by this covering a chord at a layer's instant keeps the disc clear over the layer.
double blockingRadius(const MovingObstacle& o, double radius, double ds, const PathTimingOptions& opt) {
  return radius + opt.clearance + 0.5 * (ds + boundarySpeed(o) * opt.dt);
}

/// The box every pose of o lies in, grown by `grow`.
Box2 reachBox(const MovingObstacle& o, double grow) {
  Box2 b{o.path.front().p, o.path.front().p};
  for (const PathPoint& q : o.path) b.min = b.min.cwiseMin(q.p), b.max = b.max.cwiseMax(q.p);
  const Vec2 g = Vec2::Constant(grow + o.semi_axes.maxCoeff());
  return {b.min - g, b.max + g};
}

/// Whether the bounding box of the segment a-b meets `box`.
bool segmentBoxMeets(const Vec2& a, const Vec2& b, const Box2& box) {
  const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  return (lo.array() <= box.max.array()).all() && (hi.array() >= box.min.array()).all();
}

/// The part of [0, 1] where the convex function f is negative (an interval): by bisection from an end where f < 0,
/// else around f's minimum (golden section). Taken up to its outer bisection bounds: a point in doubt is inside.
template <class F>
std::optional<std::pair<double, double>> negativeSpan(F f) {
  const auto edge = [&](double in, double out) {  // f(in) < 0 <= f(out): the crossing, on out's side
    for (int it = 0; it < 24; ++it) {
      const double mid = 0.5 * (in + out);
      (f(mid) < 0 ? in : out) = mid;
    }
    return out;
  };
  if (f(0.0) < 0) return std::pair(0.0, f(1.0) < 0 ? 1.0 : edge(0, 1));
  if (f(1.0) < 0) return std::pair(edge(1, 0), 1.0);
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double lo = 0, hi = 1;
  for (int it = 0; it < 30; ++it) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (f(x1) < f(x2)) hi = x2;
    else lo = x1;
  }
  const double m = 0.5 * (lo + hi);
  if (!(f(m) < 0)) return std::nullopt;
  return std::pair(edge(m, 0), edge(m, 1));
}

/// The grid of one search: cell a at arc length s_lo + a ds (the last at s_hi), layer n at t0 + n dt.
class ScheduleGrid {
 public:
  ScheduleGrid(const Scene& scene, const SchedulePath& path, double radius, double speed, double s0, double t0,
               const PathTimingOptions& o)
      : scene_(scene), t0_(t0), dt_(o.dt), ds_(std::max(speed * o.dt, 1e-3)), robot_radius_(radius) {
    s_lo_ = std::max(0.0, s0 - o.retreat);
    s_hi_ = std::min(path.length(), s0 + o.window);
    cells_ = static_cast<int>(std::ceil((s_hi_ - s_lo_) / ds_ - 1e-9)) + 1;
    layers_ = static_cast<int>(std::ceil(o.horizon / o.dt));
    slack_ = static_cast<int>(std::lround(o.slack / o.dt));
    walk_slack_ = o.walk_slack < 0 ? -1 : static_cast<int>(std::lround(o.walk_slack / o.dt));
    start_ = std::clamp(static_cast<int>(std::lround((s0 - s_lo_) / ds_)), 0, cells_ - 1);
    chords_.resize(cells_);
    points_.resize(cells_);
    near_.resize(cells_);
    near_point_.resize(cells_);
    for (int a = 0; a < cells_; ++a) chords_[a] = path.chordAt(s(a), o.half_width), points_[a] = path.pointAt(s(a));
    for (int j = 0; j < static_cast<int>(scene.moving_obstacles.size()); ++j) {
      const MovingObstacle& ob = scene.moving_obstacles[j];
      const double r = blockingRadius(ob, radius, ds_, o);
      radius_.push_back(r);
      const Box2 box = reachBox(ob, r);
      for (int a = 0; a < cells_; ++a) {
        if (segmentBoxMeets(chords_[a].first, chords_[a].second, box)) near_[a].push_back(j);
        if (box.contains(points_[a])) near_point_[a].push_back(j);
      }
    }
    clear_.assign(static_cast<size_t>(cells_) * (layers_ + 1), -1);
    free_point_ = clear_;
    free_moving_ = clear_;
  }
  int cells() const { return cells_; }
  int layers() const { return layers_; }
  int start() const { return start_; }
  double s(int a) const { return std::min(s_lo_ + a * ds_, s_hi_); }
  /// Open at every layer within `slack_` of n: a robot up to that late or early on the schedule finds it open too.
  bool clear(int a, int n) {
    return overWindow(n, slack_, [&](int m) { return open(a, m); });
  }
  /// Clear, and the path's own point there clear of every grown obstacle at every layer within `slack_` of n: where
  /// the robot may stand (wait, or step back). A disc that passes beside the path without covering the passage
  /// takes a walking robot past it through the barriers, but comes at a robot that waits in its way.
  bool standable(int a, int n) {
    return clear(a, n) && overWindow(n, slack_, [&](int m) { return pointFree(a, m); });
  }
  /// Clear, and (with the walk rule on) the path's own point there clear of every grown obstacle that moves at
  /// every layer within `walk_slack_` of n: where the robot may walk on. A disc that comes at the path's point as
  /// the robot gets there leaves the MPC's barriers a dodge sideways, which Digit's slow lateral steps lose against
  /// a disc as fast as it; one that stands beside the path, or has come to rest for good (the corridor's), it
  /// walks past.
  bool walkable(int a, int n) {
    return clear(a, n) &&
           (walk_slack_ < 0 || overWindow(n, walk_slack_, [&](int m) { return pointFreeOfMoving(a, m); }));
  }

 private:
  /// Whether test(m) holds at every layer m within k of n.
  template <class LayerTest>
  bool overWindow(int n, int k, LayerTest test) const {
    for (int m = std::max(0, n - k); m <= std::min(layers_, n + k); ++m)
      if (!test(m)) return false;
    return true;
  }
  /// memo[n][a], computed once: -1 unknown, 0 false, 1 true.
  template <class CellTest>
  bool cached(std::vector<int8_t>& memo, int a, int n, CellTest test) const {
    int8_t& c = memo[static_cast<size_t>(n) * cells_ + a];
    if (c < 0) c = test(t0_ + n * dt_) ? 1 : 0;
    return c == 1;
  }
  /// Clearance at p from obstacle j at pose q, grown. An obstacle at rest for good is the corridor's to avoid
  /// (re-plans take it as a static obstacle, and the path runs in the corridor): grown by the robot's disc alone.
  double clearance(int j, const ObstaclePose& q, double t, const Vec2& p) const {
    const MovingObstacle& ob = scene_.moving_obstacles[j];
    return movingClearance(ob, q, parkedFrom(ob, t) ? robot_radius_ : radius_[j], p);
  }
  bool covers(int j, const ObstaclePose& q, double t, const Vec2& p) const { return clearance(j, q, t, p) < 0; }
  /// Open: some point of the chord is outside every grown obstacle. One obstacle covers the chord when it covers
  /// both ends (it is convex); several together when their intervals on it join from end to end.
  bool open(int a, int n) {
    return cached(clear_, a, n, [&](double t) {
      const auto& [c0, c1] = chords_[a];
      bool end0 = false, end1 = false;
      for (int j : near_[a]) {
        const ObstaclePose q = scene_.moving_obstacles[j].poseAt(t);
        const bool in0 = covers(j, q, t, c0), in1 = covers(j, q, t, c1);
        if (in0 && in1) return false;
        end0 = end0 || in0, end1 = end1 || in1;
      }
      return !end0 || !end1 || !coveredTogether(a, t);
    });
  }
  /// Whether the obstacles' intervals on cell a's chord (none of them covering both ends) join from end to end.
  bool coveredTogether(int a, double t) const {
    const auto& [c0, c1] = chords_[a];
    std::vector<std::pair<double, double>> spans;
    for (int j : near_[a]) {
      const ObstaclePose q = scene_.moving_obstacles[j].poseAt(t);
      if (const auto span = negativeSpan([&](double u) { return clearance(j, q, t, c0 + u * (c1 - c0)); }))
        spans.push_back(*span);
    }
    std::sort(spans.begin(), spans.end());
    double reach = 0;
    for (const auto& [lo, hi] : spans) {
      if (lo > reach) return false;
      reach = std::max(reach, hi);
    }
    return reach >= 1;
  }
  bool pointFree(int a, int n) {
    return cached(free_point_, a, n, [&](double t) {
      for (int j : near_point_[a])
        if (covers(j, scene_.moving_obstacles[j].poseAt(t), t, points_[a])) return false;
      return true;
    });
  }
  bool pointFreeOfMoving(int a, int n) {
    return cached(free_moving_, a, n, [&](double t) {
      for (int j : near_point_[a]) {
        const MovingObstacle& ob = scene_.moving_obstacles[j];
        if (parkedFrom(ob, t) || !covers(j, ob.poseAt(t), t, points_[a])) continue;
        // Standing over the layer (e.g. before its first key pose): walked past like one at rest.
        const ObstaclePose before = ob.poseAt(t - 0.5 * dt_), after = ob.poseAt(t + 0.5 * dt_);
        if (before.center != after.center || before.yaw != after.yaw) return false;
      }
      return true;
    });
  }

  const Scene& scene_;
  double t0_, dt_, ds_, robot_radius_, s_lo_ = 0, s_hi_ = 0;
  int cells_ = 0, layers_ = 0, start_ = 0, slack_ = 0, walk_slack_ = 0;
  std::vector<std::pair<Vec2, Vec2>> chords_;  // per cell: the passage's cross-section
  std::vector<Vec2> points_;                   // per cell: the path's point
  std::vector<std::vector<int>> near_;         // per cell: the obstacles whose reach box meets its chord
  std::vector<std::vector<int>> near_point_;   // per cell: the obstacles whose reach box holds its point
  std::vector<double> radius_;                 // per obstacle
  std::vector<int8_t> clear_, free_point_, free_moving_;  // per layer and cell: -1 unknown, 0 blocked, 1 clear
};

}  // namespace

PathSchedule searchSchedule(const Scene& scene, const SchedulePath& path, double radius, double speed, double s0,
                            double t0, const PathTimingOptions& o) {
  ScheduleGrid g(scene, path, radius, speed, s0, t0, o);
  const int C = g.cells(), end = C - 1;
  // reach[n][a]: cell a at layer n is reachable through clear cells (the start itself whatever it is).
  std::vector<std::vector<char>> reach(1, std::vector<char>(C, 0));
  reach[0][g.start()] = 1;
  int lo = g.start(), hi = g.start(), last = 0;
  bool arrives = g.start() == end;
  for (int n = 1; n <= g.layers() && !arrives; ++n) {
    std::vector<char> next(C, 0);
    int nlo = C, nhi = -1;
    const std::vector<char>& prev = reach.back();
    for (int a = std::max(0, lo - 1); a <= std::min(end, hi + 1); ++a) {
      // Forward into an open cell; waiting or stepping back only onto one the robot may stand on.
      const bool forward = a > 0 && prev[a - 1], stand = prev[a] || (a < end && prev[a + 1]);
      if ((forward && g.walkable(a, n)) || (stand && g.standable(a, n)))
        next[a] = 1, nlo = std::min(nlo, a), nhi = std::max(nhi, a);
    }
    if (nhi < 0) break;
    reach.push_back(std::move(next));
    lo = nlo, hi = nhi, last = n;
    arrives = reach.back()[end] != 0;
  }
  PathSchedule out;
  out.t0 = t0, out.dt = o.dt, out.arrives = arrives;
  if (last == 0 && !arrives) return out;  // nothing to choose: every cell is reached within one layer
  int a = arrives ? end : hi;             // the end, else the farthest cell of the last clear layer
  out.s.assign(last + 1, 0.0);
  for (int n = last; n >= 0; --n) {
    out.s[n] = g.s(a);
    if (n == 0) break;
    // Backwards, prefer having waited, then having moved forward into a, then having come back: the schedule
    // walks as far as it can first and waits last, in front of the blocked passage, from where it goes through
    // as soon as the passage opens.
    const std::vector<char>& prev = reach[n - 1];
    if (prev[a] && g.standable(a, n)) continue;
    a += a > 0 && prev[a - 1] && g.walkable(a, n) ? -1 : 1;
  }
  out.s.front() = s0;
  return out;
}

PathTiming::PathTiming(const Scene& scene, SchedulePath path, double radius, double speed,
                       const PathTimingOptions& o)
    : scene_(scene), path_(std::move(path)), radius_(radius), speed_(speed), opt_(o) {
  if (!o.enabled) return;
  for (const MovingObstacle& ob : scene.moving_obstacles) {
    const Box2 box = reachBox(ob, blockingRadius(ob, radius, speed * o.dt, o));
    for (int k = 0; k < path_.segments() && !active_; ++k)
      active_ = segmentBoxMeets(path_.points()[k], path_.points()[k + 1], box);
  }
}

PathTiming::Target PathTiming::waypoint(const Vec2& y, double t, const Vec2& waypoint) {
  holding_ = false;
  if (!active_) return {waypoint, std::nullopt};
  // Within the window: the robot may have left out a bend of the path (a corner cut toward the next waypoint).
  s_ = path_.project(y, s_, opt_.window);
  const bool due = schedule_.s.empty() || t - planned_at_ >= opt_.replan_period ||
                   std::abs(s_ - schedule_.at(t)) > opt_.replan_tolerance;
  if (due) schedule_ = searchSchedule(scene_, path_, radius_, speed_, s_, t, opt_), planned_at_ = t;
  if (schedule_.s.empty()) return {waypoint, std::nullopt};
  // The schedule holds the robot back only where it waits (or walks back) within the lead time; where it walks
  // on at its speed the robot walks at its own, which may be faster: it is then searched again from further on.
  const double now = schedule_.at(t), ahead = schedule_.at(t + opt_.lead_time), allowed = ahead - s_;
  const bool waits = ahead < now + 0.9 * speed_ * opt_.lead_time;
  holding_ = schedule_.arrives && waits;
  if ((!waits && allowed >= 0) || allowed >= (waypoint - y).norm()) return {waypoint, std::nullopt};
  // Held: the robot's own position moved along the path by the schedule's lead over it (back when it has walked
  // past), facing the way. Anchored along the path, so that the sway does not creep the robot into the passage it
  // waits before; free across it, so that the cost does not pull the robot back against a barrier that pushes it
  // aside.
  return {y + path_.pointAt(ahead) - path_.pointAt(s_), waypoint};
}

}  // namespace stride
