#include "planner/mpc/swept_barrier.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "planner/scene/trajectory_pieces.h"

namespace stride {

std::vector<SweptObstacle> sweptObstacles(const MovingObstacle& o, int index, double radius, double t, double T, int N,
                                          double stop, double lead) {
  std::vector<SweptObstacle> out;
  for (int k = 0; k <= N; ++k)
    for (const TrajectoryPiece& p : trajectoryPieces(o, t + k * T, t + (k < N ? (k + 1) * T : N * T + stop))) {
      const Vec2 v = (p.b.center - p.a.center) / (p.t1 - p.t0);
      out.push_back({k, index, p.a.center, p.b.center, p.a.yaw, p.b.yaw, o.semi_axes, radius, v, p.t0 - t, p.t1 - t,
                     lead * v});
    }
  return out;
}

namespace {

/// max over yaw in [lo, hi] of a^2 cos^2(phi - yaw) + b^2 sin^2(phi - yaw): the squared support of the ellipse.
double maxSquaredSupport(double a, double b, double phi, double lo, double hi) {
  auto f = [&](double yaw) {
    const double c = std::cos(phi - yaw), s = std::sin(phi - yaw);
    return a * a * c * c + b * b * s * s;
  };
  double best = std::max(f(lo), f(hi));
  // Interior maxima: cos^2 largest (yaw = phi + k pi) when a >= b, else sin^2 (yaw = phi + pi/2 + k pi).
  const double peak = a >= b ? phi : phi + M_PI / 2;
  for (double y = peak + M_PI * std::ceil((lo - peak) / M_PI); y <= hi; y += M_PI) best = std::max(best, f(y));
  return best;
}

}  // namespace

double sweptSupport(const SweptObstacle& s, const Vec2& n) {
  const double phi = std::atan2(n.y(), n.x());
  const double lo = std::min(s.yaw0, s.yaw1), hi = std::max(s.yaw0, s.yaw1);
  return std::max({n.dot(s.c0), n.dot(s.c1), n.dot(s.c1 + s.ahead)}) +
         std::sqrt(maxSquaredSupport(s.semi_axes.x(), s.semi_axes.y(), phi, lo, hi)) + s.radius;
}

namespace {

/// The n maximizing min over the points v and the centres c of n.(v - c), in the frame where the grown obstacle at
/// yaw is a unit disc.
Vec2 maxMinNormal(const std::vector<Vec2>& v, const std::vector<Vec2>& centres, const SweptObstacle& s) {
  const double yaw = 0.5 * (s.yaw0 + s.yaw1);
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  const Eigen::Vector2d scale(s.semi_axes.x() + s.radius, s.semi_axes.y() + s.radius);
  std::vector<Eigen::Vector2d> w;  // L^-1 (v - c), L = R diag(scale)
  for (const Vec2& p : v)
    for (const Vec2& c : centres) w.push_back((R.transpose() * (p - c)).cwiseQuotient(scale));
  auto worst = [&](const Eigen::Vector2d& n) {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& q : w) m = std::min(m, n.dot(q));
    return m;
  };
  // The maximum of a minimum of sinusoids |w_i| cos(theta - angle_i) lies at some w_i's own direction or where two
  // of them tie (n perpendicular to w_j - w_i).
  std::vector<Eigen::Vector2d> candidates;
  for (size_t i = 0; i < w.size(); ++i) {
    if (w[i].norm() > 1e-12) candidates.push_back(w[i].normalized());
    for (size_t j = i + 1; j < w.size(); ++j) {
      const Eigen::Vector2d d = w[j] - w[i];
      if (d.norm() < 1e-12) continue;
      const Eigen::Vector2d perp = Eigen::Vector2d(-d.y(), d.x()).normalized();
      candidates.push_back(perp);
      candidates.push_back(-perp);
    }
  }
  Eigen::Vector2d best(1, 0);
  double best_value = -std::numeric_limits<double>::infinity();
  for (const auto& n : candidates)
    if (const double m = worst(n); m > best_value) best_value = m, best = n;
  return Vec2(R * best.cwiseQuotient(scale)).normalized();  // L^-T n'
}

/// The centres the piece's rows bound: its ends, and the keep-out ahead when it has one.
std::vector<Vec2> centres(const SweptObstacle& s) {
  if (s.ahead.squaredNorm() == 0) return {s.c0, s.c1};
  return {s.c0, s.c1, s.c1 + s.ahead};
}

/// min over v of n.v - sweptSupport(s, n): the line's slack at the points.
double slack(const std::vector<Vec2>& v, const SweptObstacle& s, const Vec2& n) {
  double m = std::numeric_limits<double>::infinity();
  for (const Vec2& p : v) m = std::min(m, n.dot(p) - sweptSupport(s, n));
  return m;
}

}  // namespace

Vec2 separatingNormal(const std::vector<Vec2>& v, const SweptObstacle& s, double lookahead) {
  std::vector<Vec2> c = centres(s);
  const Vec2 now = maxMinNormal(v, c, s);
  if (!(lookahead > 0) || s.velocity.squaredNorm() == 0) return now;
  // Also separate the obstacle's next `lookahead` seconds at its velocity, unless that line does not separate now.
  c.push_back(s.c1 + lookahead * s.velocity);
  const Vec2 ahead = maxMinNormal(v, c, s);
  return slack(v, s, ahead) >= std::min(0.0, slack(v, s, now)) ? ahead : now;
}

}  // namespace stride
