#pragma once
// One MPC(i) program (paper Sec. III-B-3) in condensed form: the decision variables are the inputs
// u = [u_0; ...; u_{N-1}] (3N), the states x_kappa = xbar_kappa + G_kappa u follow from (3). Every constraint is
// written c(u) <= 0. Both solvers (Ipopt, SQP) evaluate this one object, so they solve the same program.
#include <Eigen/Core>
#include <vector>

#include "planner/geometry/hpolytope.h"
#include "planner/lip/lip_model.h"
#include "planner/mpc/moving_barrier.h"
#include "planner/mpc/mpc_params.h"

namespace stride {

struct MpcInstance {
  LipState x0 = LipState::Zero();  ///< x_init
  Foot first_foot = Foot::Left;    ///< the foot u_0 places; then they alternate
  HPolytope polytope;              ///< H_i
  Vec2 waypoint{0, 0};             ///< w_{i+1}
  /// Included moving obstacles: for each, its inflated ellipse at the step instants kappa = 0..N of the horizon.
  std::vector<std::vector<BarrierEllipse>> moving;
  /// Only with MpcParams::continuous_safety_samples S > 0: for each included moving obstacle (same order as
  /// `moving`), its inflated ellipse at the interior instants k T + s T / (S + 1), index k S + s - 1, k = 0..N-1,
  /// s = 1..S (times relative to x0).
  std::vector<std::vector<BarrierEllipse>> moving_between;
};

/// theta_des of (12): the angle of w - C x0, unwrapped to within pi of x0's theta.
double desiredHeading(const LipState& x0, const Vec2& w);

class MpcProblem {
 public:
  /// Throws std::invalid_argument on bad params or an instance whose obstacle predictions do not span N + 1 instants.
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
  static void addQuadForm(QuadRow& row, double scale, const Eigen::Vector2d& e0, const Eigen::MatrixXd& Z,
                          const Vec2& p, const Eigen::Matrix2d& P);
  /// The LIP output at time tau in (0, T) of step kappa, (1), as e0 + Z u.
  void outputBetween(int kappa, double tau, Eigen::Vector2d* e0, Eigen::MatrixXd* Z) const;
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
  double omega_ = 0;
};

}  // namespace stride
