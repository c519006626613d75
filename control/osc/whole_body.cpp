#include "control/osc/whole_body.h"

#include <Eigen/Dense>
#include <stdexcept>

namespace stride::control {
namespace {

using RowMajor3 = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

// Position-dependent quantities only: body poses, subtree COMs and the motion subspaces (cdof) mj_jac uses.
void kinematicsOnly(const mjModel* m, mjData* d) {
  mj_kinematics(m, d);
  mj_comPos(m, d);
}

Eigen::Vector3d toWorld(const mjData* d, int body, const Eigen::Vector3d& local) {
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * body);
  Eigen::Map<const Eigen::Vector3d> p(d->xpos + 3 * body);
  return p + R * local;
}

}  // namespace

WholeBody::WholeBody(const mjModel* m) : m_(m), nv_(m->nv), d0_(mj_makeData(m)), d1_(mj_makeData(m)) {
  if (!d0_ || !d1_) throw std::runtime_error("WholeBody: mj_makeData failed");
  D_.resize(nv_, nv_);
  c_.resize(nv_);
  v_.resize(nv_);
}

WholeBody::~WholeBody() {
  mj_deleteData(d0_);
  mj_deleteData(d1_);
}

void WholeBody::update(const double* qpos, const double* qvel) {
  mju_copy(d0_->qpos, qpos, m_->nq);
  mju_copy(d0_->qvel, qvel, nv_);
  kinematicsOnly(m_, d0_);
  mj_crb(m_, d0_);  // qM, including armature
  mj_comVel(m_, d0_);
  mj_passive(m_, d0_);
  mj_rne(m_, d0_, 0, d0_->qfrc_bias);
  mj_fullM(m_, D_.data(), d0_->qM);  // symmetric: storage order does not matter
  for (int i = 0; i < nv_; ++i) {
    c_(i) = d0_->qfrc_bias[i] - d0_->qfrc_passive[i];
    v_(i) = qvel[i];
  }
  mju_copy(d1_->qpos, qpos, m_->nq);
  mj_integratePos(m_, d1_->qpos, qvel, eps_);
  kinematicsOnly(m_, d1_);
}

void WholeBody::jacobianAt(const mjData* d, int body, const Eigen::Vector3d& world_point, Eigen::MatrixXd* jacp,
                           Eigen::MatrixXd* jacr) const {
  RowMajor3 p(3, nv_), r(3, nv_);
  mj_jac(m_, d, p.data(), r.data(), world_point.data(), body);
  if (jacp) *jacp = p;
  if (jacr) *jacr = r;
}

Kinematics3 WholeBody::point(int body, const Eigen::Vector3d& local) const {
  Kinematics3 k;
  Eigen::MatrixXd J1;
  k.value = toWorld(d0_, body, local);
  jacobianAt(d0_, body, k.value, &k.J, nullptr);
  jacobianAt(d1_, body, toWorld(d1_, body, local), &J1, nullptr);
  k.rate = k.J * v_;
  k.drift = (J1 - k.J) * v_ / eps_;
  return k;
}

Kinematics3 WholeBody::angular(int body) const {
  Kinematics3 k;
  Eigen::MatrixXd J1;
  const Eigen::Vector3d p0 = position(body);
  jacobianAt(d0_, body, p0, nullptr, &k.J);
  jacobianAt(d1_, body, toWorld(d1_, body, Eigen::Vector3d::Zero()), nullptr, &J1);
  k.rate = k.J * v_;
  k.drift = (J1 - k.J) * v_ / eps_;
  return k;
}

Kinematics3 WholeBody::com(int root) const {
  Kinematics3 k;
  RowMajor3 J0(3, nv_), J1(3, nv_);
  mj_jacSubtreeCom(m_, d0_, J0.data(), root);
  mj_jacSubtreeCom(m_, d1_, J1.data(), root);
  k.value = Eigen::Map<const Eigen::Vector3d>(d0_->subtree_com + 3 * root);
  k.J = J0;
  k.rate = k.J * v_;
  k.drift = (Eigen::MatrixXd(J1) - k.J) * v_ / eps_;
  return k;
}

Eigen::MatrixXd WholeBody::centroidalAngular(int root) const {
  const Eigen::Vector3d c(d0_->subtree_com + 3 * root);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, nv_);
  RowMajor3 jp(3, nv_), jr(3, nv_);
  for (int b = root; b < m_->nbody; ++b) {
    // Bodies of a subtree are contiguous after their root in MuJoCo's depth-first body order.
    if (b != root && m_->body_rootid[b] != m_->body_rootid[root]) break;
    const double mass = m_->body_mass[b];
    if (mass <= 0) continue;
    mj_jacBodyCom(m_, d0_, jp.data(), jr.data(), b);
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d0_->ximat + 9 * b);
    const Eigen::Vector3d I(m_->body_inertia + 3 * b);
    const Eigen::Matrix3d Iw = R * I.asDiagonal() * R.transpose();
    const Eigen::Vector3d r = Eigen::Vector3d(d0_->xipos + 3 * b) - c;
    Eigen::Matrix3d rx;
    rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    A += Iw * jr + mass * rx * jp;
  }
  return A;
}

Eigen::Vector3d WholeBody::position(int body) const { return Eigen::Vector3d(d0_->xpos + 3 * body); }

Eigen::Matrix3d WholeBody::rotation(int body) const {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d0_->xmat + 9 * body);
}

double WholeBody::totalMass(int root) const { return m_->body_subtreemass[root]; }

}  // namespace stride::control
