#pragma once
// One MPC(i) program (paper Sec. III-B-3) in condensed form: the decision variables are the inputs
// u = [u_0; ...; u_{N-1}] (3N), the states x_kappa = xbar_kappa + G_kappa u follow from (3). Every constraint is
// written c(u) <= 0. Both solvers (Ipopt, SQP) evaluate this one object, so they solve the same program.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "planner/geometry/hpolytope.h"
#include "planner/lip/lip_model.h"
#include "planner/lip/step_hull.h"
#include "planner/mpc/moving_barrier.h"
#include "planner/mpc/mpc_params.h"
#include "planner/mpc/swept_barrier.h"

namespace stride {

struct MpcInstance {
  LipState x0 = LipState::Zero();  ///< x_init
  Foot first_foot = Foot::Left;    ///< the foot u_0 places; then they alternate
  HPolytope polytope;              ///< H_i
  /// H_{i-1} (no faces for MPC(0)): step 0's path rows may hold in it instead of H_i, whichever the step-0 polygon
  /// fits better at the linearization point; that step was planned in H_{i-1} when MPC(i) has just taken over.
  HPolytope previous_polytope;
  /// H_{i+1} (no faces for the last MPC): not in the program; the escape step (escape_step.h) may step into it.
  HPolytope next_polytope;
  Vec2 waypoint{0, 0};             ///< w_{i+1}
  /// The point theta_des of (12) faces; nullopt: the waypoint. The path timing (path_timing.h) holds the waypoint
  /// at the schedule's arc length, which may be just behind the robot: the heading stays the way's (the robot steps
  /// back a little instead of turning round).
  std::optional<Vec2> facing;
  /// Included moving obstacles, MovingBarriers::Discrete: for each, its inflated ellipse at the step instants
  /// kappa = 0..N of the horizon, rows (10).
  std::vector<std::vector<BarrierEllipse>> moving;
  /// Included moving obstacles, MovingBarriers::Swept: every trajectory piece of every step of the horizon, three
  /// linear rows each (swept_barrier.h).
  std::vector<SweptObstacle> swept;
  /// m by which `moving` and `swept` grow the obstacles beyond the robot's radius (SequentialMpcOptions::
  /// moving_margin). The escape step (escape_step.h) may spend it: it keeps the true radius clear.
  double moving_margin = 0;
  /// The inputs (3N) the swept rows' separating lines are chosen at (the warm start); empty: nominalInputs().
  Eigen::VectorXd linearization;
};

/// theta_des of (12): the angle of w - C x0, unwrapped to within pi of x0's theta.
double desiredHeading(const LipState& x0, const Vec2& w);

class MpcProblem {
 public:
  /// Throws std::invalid_argument on bad params, an instance whose obstacle predictions do not span N + 1 instants
  /// or a swept piece outside the horizon.
  MpcProblem(const MpcInstance& inst, const LipDiscrete& lip, const MpcParams& params);

  int numVars() const { return n_; }
  int numConstraints() const { return static_cast<int>(lin_b_.size() + quad_.size()) + 4 * N_; }

  /// (13)-(14): f(u) = 1/2 u^T Q u + q^T u + f0 (exactly quadratic).
  double cost(const Eigen::VectorXd& u) const;
  Eigen::VectorXd costGradient(const Eigen::VectorXd& u) const;
  const Eigen::MatrixXd& costHessian() const { return Q_; }

  /// c(u) (numConstraints) and its Jacobian (numConstraints x numVars).
  void constraints(const Eigen::VectorXd& u, Eigen::VectorXd* c, Eigen::MatrixXd* J) const;
  /// sum_i lambda_i * Hessian of c_i at u.
  Eigen::MatrixXd constraintHessian(const Eigen::VectorXd& u, const Eigen::VectorXd& lambda) const;
  /// max(0, max_i c_i(u)).
  double maxViolation(const Eigen::VectorXd& u) const;

  /// The unit normals of the swept rows' separating lines, in the order of MpcInstance::swept (the pieces after the
  /// horizon only while MpcParams::capture_lookahead > 0).
  const std::vector<Vec2>& sweptNormals() const { return swept_normals_; }

  /// x_1 .. x_N for the inputs u.
  std::vector<LipState> states(const Eigen::VectorXd& u) const;
  Foot footAt(int kappa) const { return kappa % 2 == 0 ? first_ : other(first_); }
  /// An initial guess: zero heading change, the foot at the inner lateral bound, no fore-aft offset.
  Eigen::VectorXd nominalInputs() const;

 private:
  struct QuadRow {  // c = 1/2 u^T H u + g^T u + c0
    Eigen::MatrixXd H;
    Eigen::VectorXd g;
    double c0 = 0;
  };
  void addQuadForm(QuadRow& row, double scale, int kappa, const Vec2& p, const Eigen::Matrix2d& P) const;
  /// s * (y - p)^T P (y - p) for an output y = e0 + Z u affine in u.
  /// An output point e + E u affine in the inputs.
  struct Affine {
    Eigen::Vector2d e;
    Eigen::MatrixXd E;
    Vec2 at(const Eigen::VectorXd& u) const { return e + E * u; }
  };
  /// The vertices of step k's path polygon (step_hull.h); for k = N the segment C x_N, xi_N that a capture step
  /// (the foot at xi_N) keeps the COM on.
  std::vector<Affine> pathVertices(int k) const;
  /// The polytope step 0's path rows use: H_i, or H_{i-1} if the polygon v fits it better at u_lin.
  const HPolytope& step0Polytope(const MpcInstance& inst, const std::vector<Affine>& v,
                                 const Eigen::VectorXd& u_lin) const;
  /// The swept rows of one piece: n.v - sweptSupport(n) >= 0 for the vertices v of the step's path polygon, and
  /// the rate of (10) on the COM against the same line.
  void addSweptRows(const SweptObstacle& s, const Eigen::VectorXd& u_lin, int* r);
  /// Reachability rows of step kappa: local (u^x, u^y, phi) with phi = theta_kappa + u^theta_kappa.
  double phiAt(const Eigen::VectorXd& u, int kappa) const;

  int N_, n_;
  Foot first_;
  MpcParams params_;
  std::vector<Eigen::Matrix<double, 5, 1>> xbar_;  // kappa = 0..N
  std::vector<Eigen::MatrixXd> G_;                 // 5 x n, kappa = 0..N
  Eigen::MatrixXd Q_;
  Eigen::VectorXd q_;
  double f0_ = 0;
  Eigen::MatrixXd lin_A_;  // linear rows: c = lin_A u + lin_b
  Eigen::VectorXd lin_b_;
  std::vector<QuadRow> quad_;
  double theta0_;
  Eigen::Matrix<double, 2, 5> Cxi_;  // the DCM xi = Cxi x
  StepHull hull_;
  std::vector<Vec2> swept_normals_;
};

}  // namespace stride
