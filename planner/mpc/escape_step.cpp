#include "planner/mpc/escape_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/core/lipschitz_minimum.h"
#include "planner/geometry/ellipse_distance.h"
#include "planner/lip/step_hull.h"
#include "planner/mpc/path_clearance.h"

namespace stride {
namespace {

/// Grid of the reachability rectangle (5) in the heading frame: fore-aft and lateral samples.
constexpr int kForeAft = 9, kLateral = 5;
/// m: clearances above this rank equal (then the slowest next state wins).
constexpr double kEnough = 0.1;

/// The certified clearance of the step from x0 with input u against the step-0 pieces, over their times.
double stepClearance(const MpcInstance& inst, const LipParams& lp, const LipInput& u, double floor) {
  const double w = lp.omega(), T = lp.T;
  const double speed =
      w * u.head<2>().norm() * std::sinh(w * T) + std::hypot(inst.x0(1), inst.x0(3)) * std::cosh(w * T);
  double best = std::numeric_limits<double>::infinity();
  for (const SweptObstacle& s : inst.swept) {
    if (s.step != 0 || !(s.t1 > s.t0)) continue;
    const double v = (s.c1 - s.c0).norm() / (s.t1 - s.t0), turn = std::abs(s.yaw1 - s.yaw0) / (s.t1 - s.t0);
    auto f = [&](double tau) {
      const double a = (tau - s.t0) / (s.t1 - s.t0);
      const Vec2 c = s.c0 + a * (s.c1 - s.c0), y = outputOf(lipStateAt(lp, inst.x0, u, tau));
      return ellipseSignedDistance(s.semi_axes, c, s.yaw0 + a * (s.yaw1 - s.yaw0), y) - s.radius;
    };
    const double reach = (outputOf(inst.x0) - s.c0).norm() + T * (speed + v);
    const IntervalMinimum m = lipschitzMinimum(f, s.t0, s.t1, speed + v + turn * reach, kClearanceTolerance,
                                               std::min(best, floor + 1.0));
    best = std::min(best, m.bound);
    if (best < floor) break;  // worse than a foot already found
  }
  return best;
}

/// The clearance of the robot's rest after the step from the later pieces (step >= 1: the rest of the horizon and
/// the capture look-ahead): the foot after the step placed at xi_1 brings the COM from C x_1 to xi_1 along
/// y(tau) = xi_1 + (C x_1 - xi_1) e^{-omega (tau - T)}; sampled every kRestSample s. A ranking, not a certificate.
double restClearance(const MpcInstance& inst, const LipDiscrete& lip, const LipState& x1) {
  constexpr double kRestSample = 0.05;
  const Vec2 y1 = outputOf(x1), xi1 = dcmOf(x1, lip.omega);
  double best = std::numeric_limits<double>::infinity();
  for (const SweptObstacle& s : inst.swept) {
    if (s.step < 1 || !(s.t1 > s.t0)) continue;
    const int n = std::max(1, static_cast<int>(std::ceil((s.t1 - s.t0) / kRestSample)));
    for (int k = 0; k <= n; ++k) {
      const double a = static_cast<double>(k) / n, tau = s.t0 + a * (s.t1 - s.t0);
      const Vec2 y = xi1 + (y1 - xi1) * std::exp(-lip.omega * std::max(0.0, tau - lip.T));
      const Vec2 c = s.c0 + a * (s.c1 - s.c0);
      best = std::min(best, ellipseSignedDistance(s.semi_axes, c, s.yaw0 + a * (s.yaw1 - s.yaw0), y) - s.radius);
    }
  }
  return best;
}

/// The first of H_i, H_{i-1} and H_{i+1} (those with faces) that contains every point, or nullptr.
const HPolytope* containing(const std::vector<Vec2>& points, const MpcInstance& inst) {
  for (const HPolytope* h : {&inst.polytope, &inst.previous_polytope, &inst.next_polytope}) {
    if (h->faces() == 0) continue;
    if (std::all_of(points.begin(), points.end(), [&](const Vec2& p) { return h->margin(p) >= 0; })) return h;
  }
  return nullptr;
}

}  // namespace

std::optional<EscapeStep> escapeStep(const MpcInstance& inst, const LipDiscrete& lip, const MpcParams& params) {
  LipParams lp;
  lp.T = lip.T;
  lp.H = 9.80665 / (lip.omega * lip.omega), lp.g = 9.80665;  // omega = sqrt(g / H): the same LIP
  const StepHull hull = stepHull(lip.omega, lip.T);
  const Vec2 x0 = outputOf(inst.x0), xi0 = dcmOf(inst.x0, lip.omega);
  const double th = inst.x0(4), sign = inst.first_foot == Foot::Left ? 1 : -1;
  const Vec2 fwd(std::cos(th), std::sin(th)), left(-std::sin(th), std::cos(th));
  const double floor = -inst.moving_margin;  // the robot's true radius clear of the obstacles
  // Lexicographic: the next DCM inside H_i (the robot can stop there), then the clearance of the step and of the
  // rest after it up to kEnough (a foot clear of the step alone lets an obstacle on its way in push the robot
  // back step by step), then the slowest next state: the clearest foot alone runs away at up to 1.5 m/s into
  // states with no next step.
  struct Score {
    bool capturable = false;
    double clearance = -1, speed = 1e9;
    bool operator>(const Score& o) const {
      if (capturable != o.capturable) return capturable;
      const double a = std::min(clearance, kEnough), b = std::min(o.clearance, kEnough);
      if (a != b) return a > b;
      return speed < o.speed;
    }
  };
  // The travel bound: recovery_delta_max, or the capture step's travel (the foot at xi_0, what the robot does when
  // the escape finds nothing) when the robot moves faster than that allows (a wide sway, a push).
  const double max_travel = std::max(params.recovery_delta_max, captureStepTravel(inst.x0, lip));
  std::optional<EscapeStep> best;
  Score best_score;
  for (int i = 0; i < kForeAft; ++i)
    for (int j = 0; j < kLateral; ++j) {
      const double fx = params.reach_x_min + (params.reach_x_max - params.reach_x_min) * i / (kForeAft - 1);
      const double fy = params.reach_y_inner + (params.reach_y_outer - params.reach_y_inner) * j / (kLateral - 1);
      const Vec2 off = fx * fwd + sign * fy * left;
      const LipInput u(off.x(), off.y(), 0);
      const LipState x1 = lip.A * inst.x0 + lip.B * u;
      if ((outputOf(x1) - x0).norm() > max_travel) continue;
      const std::vector<Vec2> polygon = stepHullVertices(hull, x0, xi0, x0 + off);
      const HPolytope* region = containing(polygon, inst);
      if (!region) continue;
      const double c = stepClearance(inst, lp, u, floor);
      if (c < floor) continue;
      const double rest = std::min(c, restClearance(inst, lip, x1));
      const Score score{region->margin(dcmOf(x1, lip.omega)) >= 0, rest, std::hypot(x1(1), x1(3))};
      if (!best || score > best_score) best = EscapeStep{u, c}, best_score = score;
    }
  return best;
}

}  // namespace stride
