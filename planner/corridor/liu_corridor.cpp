#include "planner/corridor/liu_corridor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "planner/geometry/chebyshev.h"
#include "planner/geometry/small_lp.h"

namespace stride {

std::vector<Vec2> liuPointCloud(const ObstacleSet& obstacles, const LiuOptions& options) {
  const double res = options.cloud_resolution;
  std::vector<Vec2> cloud;
  for (size_t k = 0; k < obstacles.polygons.size(); ++k) {
    const auto& v = obstacles.polygons[k].vertices;
    for (size_t i = 0; i < v.size(); ++i) {
      const Vec2& a = v[i];
      const Vec2& b = v[(i + 1) % v.size()];
      const double len = (b - a).norm();
      const int n = std::max(1, static_cast<int>(std::ceil(len / res - 1e-9)));
      for (int s = 0; s < n; ++s) cloud.push_back(a + (double(s) / n) * (b - a));  // b is the next edge's start
    }
    if (options.cloud_interior) {
      const Box2& box = obstacles.boxes[k];
      for (double x = std::ceil(box.min.x() / res) * res; x <= box.max.x(); x += res)
        for (double y = std::ceil(box.min.y() / res) * res; y <= box.max.y(); y += res)
          if (contains(obstacles.polygons[k], Vec2(x, y))) cloud.emplace_back(x, y);
    }
  }
  return cloud;
}

namespace {

struct SegmentResult {
  bool ok = false;
  std::string reason;
  HPolytope polytope;
  Ellipse ellipse;
};

// One LineSegment::dilate of DecompUtil in 2-D.
SegmentResult decomposeSegment(const std::vector<Vec2>& cloud, const Box2& workspace, const Vec2& p1, const Vec2& p2,
                               const LiuOptions& opt) {
  SegmentResult out;
  const double len = (p2 - p1).norm();
  if (!(len > 1e-12)) {
    out.reason = "degenerate seed path segment (repeated point)";
    return out;
  }
  const Vec2 dir = (p2 - p1) / len;
  const Vec2 perp(-dir.y(), dir.x());
  const Vec2 centre = 0.5 * (p1 + p2);
  // Local box in the segment frame (origin p1): x in [-bx, len + bx], |y| <= by.
  const double bx = opt.local_bbox.x(), by = opt.local_bbox.y();
  std::vector<Vec2> local;  // points in the local box, in the ellipse frame (origin = centre, x along the segment)
  for (const Vec2& q : cloud) {
    const Vec2 r = q - p1;
    const double x = r.dot(dir), y = r.dot(perp);
    if (x >= -bx && x <= len + bx && std::abs(y) <= by) {
      const Vec2 u = q - centre;
      local.emplace_back(u.dot(dir), u.dot(perp));
    }
  }
  double a = 0.5 * len, b = 0.5 * len;  // semi-axes: the circle with the segment as diameter
  auto dist2 = [&](const Vec2& u) { return (u.x() / a) * (u.x() / a) + (u.y() / b) * (u.y() / b); };
  constexpr double kEps = 1e-10;  // DecompUtil's epsilon_: "inside" means 1 - dist > eps
  std::vector<Vec2> inside;
  for (const Vec2& u : local)
    if (1.0 - std::sqrt(dist2(u)) > kEps) inside.push_back(u);
  // Step 1: shrink the minor axis to the closest point in the ellipse metric, until none is strictly inside.
  while (!inside.empty()) {
    const Vec2 u = *std::min_element(inside.begin(), inside.end(),
                                     [&](const Vec2& l, const Vec2& r) { return dist2(l) < dist2(r); });
    if (std::abs(u.x()) < a) b = std::abs(u.y()) / std::sqrt(1.0 - (u.x() / a) * (u.x() / a));
    if (!(b > 1e-9)) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "an obstacle point lies on the seed segment [%.3f, %.3f]-[%.3f, %.3f]", p1.x(),
                    p1.y(), p2.x(), p2.y());
      out.reason = buf;
      return out;
    }
    std::vector<Vec2> still;
    for (const Vec2& w : inside)
      if (1.0 - std::sqrt(dist2(w)) > kEps) still.push_back(w);
    inside.swap(still);
  }
  Eigen::Matrix2d R;
  R.col(0) = dir;
  R.col(1) = perp;
  out.ellipse.C = R * Eigen::Vector2d(a, b).asDiagonal() * R.transpose();
  out.ellipse.d = centre;
  // Step 2: tangent half-planes at the closest remaining point, dropping the points each one cuts off.
  HPolytope h;
  std::vector<Vec2> remaining = local;
  while (!remaining.empty()) {
    const Vec2 u = *std::min_element(remaining.begin(), remaining.end(),
                                     [&](const Vec2& l, const Vec2& r) { return dist2(l) < dist2(r); });
    const Vec2 nl = Vec2(u.x() / (a * a), u.y() / (b * b)).normalized();  // ellipse-metric gradient, local frame
    const Vec2 q = centre + R * u;  // the point in the world frame
    const Vec2 n = (R * nl).normalized();
    const double c = n.dot(q) - opt.plane_shift;
    h.addFace(n, c);
    std::vector<Vec2> still;
    // Keep a point unless it is surely (beyond rounding) on or outside the new half-plane.
    for (const Vec2& w : remaining)
      if (nl.dot(w - u) + opt.plane_shift < 1e-12) still.push_back(w);
    remaining.swap(still);
  }
  // Step 3: local box (DecompUtil add_local_bbox) and workspace.
  h.addFace(dir, dir.dot(p2) + bx);
  h.addFace(-dir, -dir.dot(p1) + bx);
  h.addFace(perp, perp.dot(p1) + by);
  h.addFace(-perp, -perp.dot(p1) + by);
  if (opt.clip_to_workspace) {
    h.addFace(Vec2(1, 0), workspace.max.x());
    h.addFace(Vec2(-1, 0), -workspace.min.x());
    h.addFace(Vec2(0, 1), workspace.max.y());
    h.addFace(Vec2(0, -1), -workspace.min.y());
  }
  out.polytope = withoutRedundantFaces(h);
  if (out.polytope.faces() == 0) {
    out.reason = "empty polytope for a seed path segment";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace

CorridorResult liuCorridor(const std::vector<Vec2>& cloud, const Box2& workspace, const std::vector<Vec2>& path,
                           const LiuOptions& opt, CorridorObserver* observer) {
  CorridorResult res;
  auto finish = [&](bool ok) {
    res.ok = ok;
    if (observer)
      observer->finished(ok, ok ? "Liu et al. corridor of " + std::to_string(res.corridor.size()) + " polytopes"
                                : res.reason);
    return res;
  };
  if (path.size() < 2) {
    res.reason = "seed path needs at least the start and the goal";
    return finish(false);
  }
  res.corridor.seed_path = path;
  if (observer) observer->seedPath(path);
  Corridor& c = res.corridor;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 mid = 0.5 * (path[i] + path[i + 1]);
    if (observer) observer->seedChosen(mid, "seed path segment p_" + std::to_string(i) + " p_" + std::to_string(i + 1) +
                                                " (Liu et al. 2017)");
    auto seg = decomposeSegment(cloud, workspace, path[i], path[i + 1], opt);
    ++res.iris_calls;
    if (!seg.ok) {
      res.reason = "Liu decomposition of segment " + std::to_string(i) + " failed: " + seg.reason;
      return finish(false);
    }
    if (observer) {
      observer->irisIteration(0, seg.ellipse, seg.polytope, std::nullopt, seg.polytope.margin(mid) > 0);
      observer->polytopeGenerated(static_cast<int>(i), mid, seg.polytope, seg.ellipse);
    }
    std::optional<ChebyshevBall> entry;
    if (i > 0) {
      entry = chebyshevBall(c.polytopes.back().polytope, seg.polytope);
      if (observer) observer->chebyshevCenter(static_cast<int>(i) - 1, static_cast<int>(i), entry);
      if (!entry || !(entry->radius > opt.min_overlap_radius)) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "Liu polytopes H_%zu and H_%zu do not overlap (Chebyshev radius %s); not bridged", i - 1, i,
                      entry ? std::to_string(entry->radius).c_str() : "n/a");
        res.reason = buf;
        return finish(false);
      }
      c.waypoints.push_back(entry->center);
      c.overlap_radius.push_back(entry->radius);
    }
    c.polytopes.push_back(CorridorPolytope{seg.polytope, seg.ellipse, mid});
    if (observer)
      observer->chainAppended(c.size() - 1, static_cast<int>(i),
                              entry ? std::optional<Vec2>(entry->center) : std::nullopt);
  }
  c.waypoints.push_back(path.back());
  return finish(true);
}

CorridorResult liuCorridor(const ObstacleSet& obstacles, const std::vector<Vec2>& seed_path, const LiuOptions& options,
                           CorridorObserver* observer) {
  return liuCorridor(liuPointCloud(obstacles, options), obstacles.bounds, seed_path, options, observer);
}

double penetrationDepth(const HPolytope& h, const ConvexPolygon& poly) {
  const auto& v = poly.vertices;
  Eigen::Matrix<double, Eigen::Dynamic, 3> A(h.faces() + static_cast<int>(v.size()), 3);
  Eigen::VectorXd b(A.rows());
  int m = 0;
  for (int j = 0; j < h.faces(); ++j, ++m) {
    A.row(m) << h.P(j, 0), h.P(j, 1), 0.0;
    b(m) = h.b(j);
  }
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2 e = v[(i + 1) % v.size()] - v[i];
    if (e.norm() < 1e-12) continue;
    const Vec2 n = Vec2(e.y(), -e.x()).normalized();  // outward for counter-clockwise vertices
    A.row(m) << n.x(), n.y(), 1.0;                    // n.y + t <= n.v_i: y at depth >= t
    b(m) = n.dot(v[i]);
    ++m;
  }
  A.conservativeResize(m, 3);
  b.conservativeResize(m);
  auto lp = solveLp3(Eigen::Vector3d(0, 0, 1), A, b, 2000);
  if (lp.status != LpStatus::Optimal) return 0.0;
  return std::max(0.0, lp.value);
}

}  // namespace stride
