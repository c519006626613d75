#pragma once
// Parameters of the MPC(i) programs (paper Sec. II (5) and III-B (9)-(14)), Digit-like; each default's source is
// given at the field. Frames: the heading frame of a foot is rotated by its heading theta from the world frame,
// x forward, y to the LEFT.
#include <Eigen/Core>
#include <string>

#include "planner/lip/lip_params.h"

namespace stride {

/// Which foot is placed (becomes the stance foot) at a step. Feet alternate every step.
/// How moving obstacles enter MPC(i).
enum class MovingBarriers {
  /// Beyond the paper (default): the linear rows of swept_barrier.h keep the robot's disc off every obstacle over
  /// the whole of each step of the horizon, not only at its instants.
  Swept,
  /// The paper's (10): the discrete-time CBF on the inflated ellipse at the step instants only.
  Discrete,
};
const char* toString(MovingBarriers m);
/// "swept" | "discrete"; throws std::invalid_argument otherwise.
MovingBarriers movingBarriersFromString(const std::string& s);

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
  /// m/s, >= 0 (beyond the paper): the velocity of x_des in (13)-(14). 0 (default, the paper): x_des rests at the
  /// waypoint, so the velocity weights pull the LIP toward standing still. > 0: x_des moves toward the waypoint at
  /// this speed, tapered to |w - C x0| / desired_speed_taper near it, so the velocity weights damp the sway
  /// and hold the walking speed instead of braking it (the nominal-velocity tracking of Wang & Hubicki 2025).
  double desired_speed = 0;
  double desired_speed_taper = 2.0;  ///< s: the speed toward a waypoint d m away is at most d / taper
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
  /// Moving obstacles enter MPC(i) only while their centre is within this distance of the robot (paper: 5 m) at
  /// some instant of the horizon (the paper: at the current instant; the same for obstacles slower than 5 m per
  /// horizon).
  double moving_inclusion_distance = 5.0;
  /// Swept (default): the rows of swept_barrier.h, each step's path polygon on the safe side of a line against the
  /// obstacle's sweep over the step, with the rate gamma_nu of (10) on the COM; Discrete: the paper's (10).
  MovingBarriers moving_barriers = MovingBarriers::Swept;
  /// s, >= 0 (Swept only): the state at the end of the horizon must also be safe to stop in: the segment C x_N,
  /// xi_N that a capture step (the foot at xi_N) keeps the COM on, clear of every obstacle's sweep over
  /// [t + N T, t + N T + capture_lookahead]. It looks past the 1.05 s horizon for obstacles on their way in. A
  /// look-ahead, not a condition of the planned steps' safety: Remark 3's retries drop it. 1.4 s = 4 T: 0.7-2.1 s
  /// differ within the scatter between scene sets, and 0 (off) reaches fewer crossing scenes (docs/RESULTS.md,
  /// "Ablations on the crossing development set").
  double capture_lookahead = 1.4;
  /// s, >= 0 (Swept only): the separating lines are chosen to clear the obstacle's next swept_lookahead seconds at
  /// its velocity too, where a line that clears the present allows it (swept_barrier.h separatingNormal): the
  /// robot then passes behind a crossing obstacle instead of racing it to the gap, a velocity-aware choice in the
  /// sense of Wang & Hubicki 2025 (arXiv 2505.13715). Only which line is chosen depends on it, not what the rows
  /// guarantee. 2 s; 0 to 4 s differ within the scatter between scene sets (docs/RESULTS.md, "Ablations"); 0 picks
  /// the line of the widest margin now.
  double swept_lookahead = 2.0;
  /// s, >= 0 (Swept only; beyond the paper): each piece's rows also keep the robot off the place the obstacle
  /// reaches moving on at its velocity for moving_lead seconds (SweptObstacle::ahead), a velocity-aware keep-out
  /// in front of it in the sense of Wang & Hubicki 2025 (arXiv 2505.13715), who stretch the ellipse along the
  /// velocity: the robot stays out of a crossing obstacle's way instead of waiting in it. 0 (default): the sweep
  /// alone.
  double moving_lead = 0;
  /// Remark 3 recovery: the gamma (both kinds) of the first retry.
  double recovery_gamma = 1.0;
  /// The travel bound of the last retry (recovery.h), m per step: 3 x delta_max (0.9 m/s). Not unbounded: without a
  /// travel bound the N-step plan lets the unstable LIP run away toward the waypoint (measured: 17 m/s within 5
  /// steps after a 0.3 m/s kick).
  double recovery_delta_max = 0.315;
  /// Sound continuous-time safety against the static faces (beyond the paper, default): every vertex of a step's
  /// path polygon (planner/lip/step_hull.h) inside H_i, h_ij(v) >= 0, so the whole continuous LIP path of the step
  /// stays in H_i, not only its instants. Linear rows, 4 l per step: on step 0 only while the DCM rows hold (they
  /// imply it for the later steps), on every step without them.
  bool path_safety = true;
  /// DCM safety (beyond the paper, default): the DCM (divergent component of motion) xi = C x + C xdot / omega of
  /// every step instant of the horizon is kept in H_i by the rows (1 - dcm_gamma) h_ij(xi_k) - h_ij(xi_{k+1}) <= 0
  /// (N l rows). Within step k the LIP has xi' = omega (xi - p) and x' = omega (xi - x), so xi(t) runs along the
  /// segment [xi_k, xi_{k+1}] and x(t) lies in conv{x_k, xi_k, xi_{k+1}}: with (9) on x the later steps' paths stay
  /// in H_i, and the robot can always stop inside H_i (a foot at xi brings it to rest there). MPC(i+1) takes over
  /// only once xi is inside H_{i+1} too (CorridorMpc::advance). They cost the LIP a few crossing scenes (docs/RESULTS.md,
  /// "Ablations": 94.0 % reached with them, 96.0 % without) and buy a state the robot can always stop from inside H_i,
  /// which Digit's capture-step fallback relies on. Remark 3's retries keep them only while xi_0 is inside H_i
  /// (after a push it can be outside, where no foot brings it back in one step).
  bool dcm_safety = true;
  /// The rate of the DCM rows, in (0, 1]. 1 (default): h(xi_{k+1}) >= 0, a plain state constraint. A paper-like
  /// rate does not suit the DCM: the feet alternate at least reach_y_inner beside the COM, so xi swings across the
  /// path by about reach_y_inner (e^{omega T} - 1) / 2 ~ 0.1 m every step, and (9) with gamma 0.15 would keep it
  /// 0.7 m from a side face (measured: with dcm_gamma = gamma the LIP stalled on 2 of the 24 sample maps and Digit
  /// at a thin overlap of fig7).
  double dcm_gamma = 1.0;
  /// The rate of the DCM rows while the DCM at x_init is outside H_i (after MPC(i+1) took over, a push or a
  /// re-plan): (1 - rate) h(xi_k) <= h(xi_{k+1}) brings it back instead of demanding it inside at once. Our choice.
  double dcm_return_gamma = 0.5;
  /// m. MPC(i) keeps the DCM rows only while H_i ∩ H_{i+1} holds a disc of this radius: the DCM sways about 0.1 m
  /// across the path every step (the feet land at least reach_y_inner beside the COM), and with it inside H_i the
  /// COM cannot enter a thinner overlap: with the rows kept, the LIP stalls before overlaps of 2 cm (4 of the 600
  /// generated maps). The path rows keep that MPC(i) sound.
  double dcm_min_overlap = 0.1;
  /// m. The DCM rows use H_i shrunk by this: h_ij(xi) - dcm_margin in place of h_ij(xi). 0 (default): the proof
  /// above. Digit (digitCorridorMpcOptions): a push that cancels the sway just before a foot lands makes the next
  /// step drift toward a face (the foot must land reach_y_inner beside the COM); the margin keeps the DCM far
  /// enough from the faces for that step to be caught (docs/control.md).
  double dcm_margin = 0.0;
};

/// Throws std::invalid_argument with a clear message for N <= 0, gamma outside (0, 1], empty or inverted ranges.
void validate(const MpcParams& p);

}  // namespace stride
