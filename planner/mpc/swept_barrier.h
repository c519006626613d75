#pragma once
// Continuous-time barriers against moving obstacles (beyond the paper, whose (10) holds at the step instants only).
//
// Within step kappa of the horizon the LIP's output runs inside the triangle conv{x_kappa, xi_kappa, xi_kappa+1}
// (x the COM, xi = x + xdot / omega the DCM; docs/mpc.md, MpcParams::dcm_safety). Over the same interval
// [t + kappa T, t + (kappa + 1) T] the obstacle, grown by the robot's disc, stays inside the set it sweeps. Cut at
// its trajectory's vertices (trajectory_pieces.h), the centre of each piece runs along a segment [c0, c1] and the
// yaw through an interval, so for a unit direction n
//   sweptSupport(n) = max(n.c0, n.c1, n.(c1 + ahead)) + max_yaw sqrt(a^2 (n.e(yaw))^2 + b^2 (n.e_perp(yaw))^2) + r
// bounds n.z for every point z of the grown obstacle at every instant of the piece (the support function of the
// ellipse (a, b) plus that of the disc r; exact when the yaw is constant). If every vertex v of the triangle has
//   n.v - sweptSupport(n) >= 0,
// the half-plane {n.y >= sweptSupport(n)} holds the robot's centre and the half-plane {n.z <= sweptSupport(n)}
// holds the grown obstacle over the whole interval: the robot's disc and the obstacle never overlap inside it.
// With n fixed (chosen at the linearization point, separatingNormal) the three conditions are linear in the
// inputs: a linearized discrete-time CBF in the sense of Peng, Paredes, Castillo & Hereid 2024 (arXiv 2411.03619),
// here on the swept set, so that it holds between the step instants too.
#include <vector>

#include "planner/geometry/vec2.h"
#include "planner/scene/scene.h"

namespace stride {

/// One moving obstacle over one trajectory piece inside one step of the horizon.
struct SweptObstacle {
  int step = 0;               ///< kappa: the piece lies in [t + kappa T, t + (kappa + 1) T] of the horizon
  int obstacle = 0;           ///< index in Scene::moving_obstacles
  Vec2 c0{0, 0}, c1{0, 0};    ///< centre at the piece's ends
  double yaw0 = 0, yaw1 = 0;  ///< yaw at the piece's ends (unwrapped: the yaw runs through [yaw0, yaw1])
  Vec2 semi_axes{0.5, 0.5};   ///< the obstacle's own, not inflated
  double radius = 0;          ///< m, the robot radius (plus any margin) the obstacle is grown by
  Vec2 velocity{0, 0};        ///< m/s of the centre over the piece
  double t0 = 0, t1 = 0;      ///< s after the horizon's start: the piece's interval
  /// m: the keep-out in front of the obstacle, velocity x MpcParams::moving_lead (zero: the piece alone). The rows
  /// bound the piece's sweep with c1 + ahead included, so they also keep the robot off the obstacle's way ahead.
  Vec2 ahead{0, 0};
};

/// The pieces of obstacle `index` of `scene` over the N steps [t + kappa T, t + (kappa + 1) T] of a horizon and
/// [t + N T, t + N T + stop] (the capture look-ahead), grown by `radius`, each with a keep-out of `lead` s of its
/// velocity in front.
std::vector<SweptObstacle> sweptObstacles(const MovingObstacle& o, int index, double radius, double t, double T, int N,
                                          double stop, double lead = 0);

/// The bound above of n.z over the grown obstacle swept over the piece, for a unit vector n.
double sweptSupport(const SweptObstacle& s, const Vec2& n);

/// The barrier of the line with unit normal n at point y: n.y - sweptSupport(s, n) (>= 0: y on the safe side).
inline double sweptBarrier(const SweptObstacle& s, const Vec2& n, const Vec2& y) {
  return n.dot(y) - sweptSupport(s, n);
}

/// A unit normal for the points `v` (the step's path polygon at the linearization point): the n maximizing
/// min over v and the piece's ends c of n.(v - c), measured where the grown obstacle at its middle yaw is a unit
/// disc (w = L^-1 (v - c) with L = R(yaw) diag(a + r, b + r)), mapped back (n ~ L^-T n'). Exact on the candidates
/// where the maximum of a minimum of sinusoids can lie (each point's own direction, and the two directions where
/// two of them tie). When the sets overlap at the linearization point this is the direction that separates them
/// after the least motion. Only the choice of the line depends on it: the rows are sound for any unit n.
Vec2 separatingNormal(const std::vector<Vec2>& v, const SweptObstacle& s, double lookahead = 0);

}  // namespace stride
