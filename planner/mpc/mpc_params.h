#pragma once
// Parameters of the MPC(i) programs (paper Sec. II (5) and III-B (9)-(14)), Digit-like; each default's source is
// given at the field. Frames: the heading frame of a foot is rotated by its heading theta from the world frame,
// x forward, y to the LEFT.
#include <Eigen/Core>

#include "planner/lip/lip_params.h"

namespace stride {

/// Which foot is placed (becomes the stance foot) at a step. Feet alternate every step.
enum class Foot { Left, Right };
inline Foot other(Foot f) { return f == Foot::Left ? Foot::Right : Foot::Left; }
const char* toString(Foot f);

struct MpcParams {
  /// Horizon N (steps). Paper Fig. 5 compares 2, 3, 4 and picks N = 3 as the trade-off.
  int N = 3;
  /// Reachability rectangle (5) for the placed foot relative to the COM, u^{x,y} = foot - COM, in the frame of the
  /// new heading theta_k + u^theta_k. Source: a public Digit footstep MPC bounds the foot in the heading frame to
  /// x in [-0.2, 0.6] m and y in [0.1, 0.5] m "on right stance" ([-0.5, -0.1] on left). There the stance named is
  /// the current one, so the foot being placed is the other one: on right stance the LEFT foot is placed, to the
  /// left of the COM (y > 0 with y to the left). Here we name the placed foot: Left -> y in [0.1, 0.5],
  /// Right -> y in [-0.5, -0.1]. Check: with u^y > 0, ydd = -(g/H) u^y < 0, the COM is pushed away from the foot
  /// to the right, as a pendulum over a left foot does.
  double reach_x_min = -0.2, reach_x_max = 0.6;
  double reach_y_inner = 0.1, reach_y_outer = 0.5;  ///< |y| range, sign by foot
  /// COM travel per step (5), m. delta_max = 0.3 m/s (the same public Digit MPC's speed bound) x T (0.35 s).
  /// delta_min = 0.01 m keeps the plan moving (the paper uses a positive delta_min, value not given); Remark 3
  /// sets it to 0 on infeasibility.
  double delta_min = 0.01, delta_max = 0.105;
  /// Heading change per step, rad: +-10 degrees (the same public Digit MPC).
  double utheta_max = 10.0 * M_PI / 180.0;
  /// Diagonal weights on S x - S x_des = [x, y, theta, xd, yd] (13)-(14) and on u (14). Our choice (the paper gives
  /// no values): position dominates; heading 1 so the feet face the waypoint; velocity 1 damps the LIP as the
  /// paper asks ("minimizing (13)-(14) also penalizes the velocity"); the input weight 0.1 regularizes.
  Eigen::Matrix<double, 5, 1> W1 = (Eigen::Matrix<double, 5, 1>() << 10, 10, 1, 1, 1).finished();
  Eigen::Matrix<double, 5, 1> W2 = (Eigen::Matrix<double, 5, 1>() << 1, 1, 0.5, 0.5, 0.5).finished();
  Eigen::Vector3d W3 = Eigen::Vector3d(0.1, 0.1, 0.1);
  /// The frame of W3's (u^x, u^y) weights. false: the world frame, as (14) is written (for the paper's isotropic
  /// W3 the frame does not matter). true (beyond the paper): the heading frame of step k, rotated by
  /// theta_0 + the turn toward theta_des (12) that the u^theta bounds (5) allow by step k + 1, so that an
  /// anisotropic W3 (Digit's lateral x 100) weighs the forward and the lateral foot offset whatever the heading.
  /// The frame does not depend on u, so (14) stays quadratic.
  bool input_weights_in_heading_frame = false;
  /// CBF rates, 0 < gamma <= 1: (9) static faces and (10) moving obstacles. Small gamma is conservative (Remark 3);
  /// 0.3 lets the LIP approach a face to 70% of its distance per step. Our choice.
  double gamma = 0.3;
  double gamma_nu = 0.3;
  /// Moving obstacles enter MPC(i) only while their centre is within this distance of the robot (paper: 5 m).
  double moving_inclusion_distance = 5.0;
  /// Remark 3 recovery: the gamma (both kinds) of the first retry.
  double recovery_gamma = 1.0;
  /// The travel bound of the last retry (recovery.h), m per step: 3 x delta_max (0.9 m/s). Not unbounded: without a
  /// travel bound the N-step plan lets the unstable LIP run away toward the waypoint (measured: 17 m/s within 5
  /// steps after a 0.3 m/s kick).
  double recovery_delta_max = 0.315;
  /// Continuous-time safety (beyond the paper, whose CBFs hold only at the step instants): when > 0, the CBF
  /// conditions (9) and (10) are also imposed between x_k and the LIP output at this many interior instants
  /// tau_s = s T / (S + 1), s = 1..S, of every step of the horizon, through (1):
  /// (1 - gamma) h(x_k) - h(C x(k T + tau_s)) <= 0. C x(tau) is affine in u, so the static rows stay linear and
  /// the moving rows quadratic. 0 = off (the paper). `--continuous-safety` sets 3.
  int continuous_safety_samples = 0;
  /// Sound continuous-time safety against the static faces (beyond the paper): when true, the DCM (divergent
  /// component of motion) xi = C x + C xdot / omega of every step instant of the horizon is kept in H_i by the CBF
  /// rows (1 - dcm_gamma) h_ij(xi_k) - h_ij(xi_{k+1}) <= 0. Within step k the LIP has xi' = omega (xi - p) and
  /// x' = omega (xi - x), so xi(t) runs along the segment [xi_k, xi_{k+1}] and x(t) is a convex combination of x_k
  /// and that segment: x(t) is in conv{x_k, xi_k, xi_{k+1}}, inside the convex H_i whenever those three points are.
  /// With (9) on x and h(xi_0) >= 0 the whole continuous LIP path stays in H_i, not only the step instants.
  /// Linear rows (N l more). Remark 3's retries (recovery.h) drop them: after a push xi_0 can be outside H_i.
  /// Moving ellipses are not convex complements, so (10) stays sampled (continuous_safety_samples).
  bool dcm_safety = false;
  /// The rate of the DCM rows, in (0, 1]. 1 (default): h(xi_{k+1}) >= 0, a plain state constraint. A paper-like
  /// rate does not suit the DCM: the feet alternate at least reach_y_inner beside the COM, so xi swings across the
  /// path by about reach_y_inner (e^{omega T} - 1) / 2 ~ 0.1 m every step, and (9) with gamma 0.15 would keep it
  /// 0.7 m from a side face (measured: with dcm_gamma = gamma the LIP stalled on 2 of the 24 sample maps and Digit
  /// at a thin overlap of fig7).
  double dcm_gamma = 1.0;
  /// m. The DCM rows use H_i shrunk by this: h_ij(xi) - dcm_margin in place of h_ij(xi). 0 (default): the proof
  /// above. Digit (digitCorridorMpcOptions): a push that cancels the sway just before a foot lands makes the next
  /// step drift toward a face (the foot must land reach_y_inner beside the COM); the margin keeps the DCM far
  /// enough from the faces for that step to be caught (docs/control.md).
  double dcm_margin = 0.0;
};

/// Throws std::invalid_argument with a clear message for N <= 0, gamma outside (0, 1], empty or inverted ranges.
void validate(const MpcParams& p);

}  // namespace stride
