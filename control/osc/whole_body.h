#pragma once
// The rigid-body quantities of the whole robot at one state (q, v) that the weighted OSC-QP needs (paper Sec. IV-A,
// (16), and IV-B): the joint-space inertia D(q), the bias forces c(q, v), Jacobians of points, frames and the
// centre of mass with their drift terms Jdot v, and the angular part of the centroidal momentum matrix A_G^ang.
// Everything comes from MuJoCo itself (no second dynamics library): mj_fullM, qfrc_bias, qfrc_passive, mj_jac*,
// mj_jacSubtreeCom. MuJoCo 2.2 has no Jacobian time derivative, so Jdot v is a forward difference of the Jacobian
// along v: (J(q + eps v) - J(q)) v / eps, with q + eps v integrated on the configuration manifold
// (mj_integratePos), which is exact to O(eps |v|^2).
#include <mujoco/mujoco.h>

#include <Eigen/Core>

namespace stride::control {

/// A 3-row task quantity: its value, its rate J v, its Jacobian J (3 x nv) and the drift Jdot v, so that its
/// second derivative is J vdot + Jdot v.
struct Kinematics3 {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();  ///< world position of a point (zero for angular quantities)
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();   ///< J v: world linear or angular velocity
  Eigen::MatrixXd J;                                ///< 3 x nv
  Eigen::Vector3d drift = Eigen::Vector3d::Zero();  ///< Jdot v
};

class WholeBody {
 public:
  /// `m` must outlive this object. Allocates two scratch mjData (at q and at q + eps v).
  explicit WholeBody(const mjModel* m);
  ~WholeBody();
  WholeBody(const WholeBody&) = delete;
  WholeBody& operator=(const WholeBody&) = delete;

  /// Evaluates everything at (qpos, qvel) of length nq and nv. The simulation's own mjData is never touched.
  void update(const double* qpos, const double* qvel);

  int nv() const { return nv_; }
  const mjModel* model() const { return m_; }
  /// D(q) of (16): the joint-space inertia including the rotor armature, nv x nv.
  const Eigen::MatrixXd& inertia() const { return D_; }
  /// c(q, v) of (16) minus the passive forces (leaf springs, joint damping): D vdot + c = S^T tau + J^T lambda.
  const Eigen::VectorXd& bias() const { return c_; }
  const Eigen::VectorXd& velocity() const { return v_; }

  /// The world point fixed to `body` at `local` (body frame).
  Kinematics3 point(int body, const Eigen::Vector3d& local) const;
  /// The world angular velocity of `body` (value is zero; use rotation() for the orientation).
  Kinematics3 angular(int body) const;
  /// The whole-robot centre of mass (the subtree of `root`, MuJoCo's body 1 for a single free-floating robot).
  Kinematics3 com(int root) const;
  /// A_G^ang (3 x nv): the angular momentum about the centre of mass of the subtree of `root` is A_G^ang v (Psi_2).
  /// Its drift is neglected, as in the paper's Psi_2 = |etadot_2 + K_G eta_2|^2 with etadot_2 ~ A_G^ang vdot.
  Eigen::MatrixXd centroidalAngular(int root) const;

  Eigen::Vector3d position(int body) const;  ///< body frame origin, world
  Eigen::Matrix3d rotation(int body) const;  ///< body frame orientation, world
  double totalMass(int root) const;

  /// The scratch data at q (kinematics, inertia and bias forces computed; no contacts or constraints).
  const mjData* data() const { return d0_; }

 private:
  void jacobianAt(const mjData* d, int body, const Eigen::Vector3d& world_point, Eigen::MatrixXd* jacp,
                  Eigen::MatrixXd* jacr) const;

  const mjModel* m_;
  int nv_;
  mjData* d0_;  // at q
  mjData* d1_;  // at q + eps v (kinematics only)
  double eps_ = 1e-6;  // s; |v| eps ~ 1e-5 keeps the difference far above round-off
  Eigen::MatrixXd D_;
  Eigen::VectorXd c_, v_;
};

}  // namespace stride::control
