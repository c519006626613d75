#pragma once
// The 3-D LIP (paper Sec. II): state x = [x, xd, y, yd, theta], input u = [u^x, u^y, u^theta] where (u^x, u^y) is
// the stance-foot COP minus the COM at the start of the step (so xdd = -(g/H) u^x and the foot sits at
// C x_k + (u^x, u^y)), and u^theta the heading change of the new stance foot, (2).
#include <Eigen/Core>

#include "planner/geometry/vec2.h"
#include "planner/lip/lip_params.h"

namespace stride {

using LipState = Eigen::Matrix<double, 5, 1>;
using LipInput = Eigen::Vector3d;

/// x_{k+1} = A x_k + B u_k, (3), with A = diag{Â, Â, 1}, B = diag{B̂, B̂, 1} and Â, B̂ from (1) at t = T.
struct LipDiscrete {
  Eigen::Matrix<double, 5, 5> A;
  Eigen::Matrix<double, 5, 3> B;
  double omega = 0;  ///< sqrt(g / H) of the parameters it came from (intermediate times of (1))
  double T = 0;      ///< step duration it came from
};

LipDiscrete discretize(const LipParams& p);

/// The continuous-time state at time t in [0, T] after the start of a step from x0 with input u: (1) on each
/// axis; theta follows (2), theta(t) = theta(0) + u^theta (the heading of the foot taking over support).
LipState lipStateAt(const LipParams& p, const LipState& x0, const LipInput& u, double t);

/// C of (4): C x = [x, y].
Eigen::Matrix<double, 2, 5> outputMatrix();

/// S of (12): S x = [x, y, theta, xd, yd].
Eigen::Matrix<double, 5, 5> selectionMatrix();

inline Vec2 outputOf(const LipState& x) { return Vec2(x(0), x(2)); }

/// The divergent component of motion (DCM, capture point) xi = C x + (xd, yd) / omega.
inline Vec2 dcmOf(const LipState& x, double omega) { return Vec2(x(0) + x(1) / omega, x(2) + x(3) / omega); }

/// m: how far the COM moves over one step whose foot is at the DCM (the capture step, which brings the LIP to rest
/// over the foot): |C x_1 - C x_0| = |(xd, yd)| (1 - e^{-omega T}) / omega. Stopping within a step travels about
/// this far: a foot that stops the COM in less lies beyond the DCM, by coth(omega T / 2) ~ 1.9 times as far.
double captureStepTravel(const LipState& x0, const LipDiscrete& lip);

}  // namespace stride
