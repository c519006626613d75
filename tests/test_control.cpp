// The Digit controller code in control/: the swing-foot and COM reference trajectories (gait), the whole-body
// quantities taken from MuJoCo (osc/whole_body), one OSC-QP tick checked against MuJoCo's own forward dynamics,
// standing and walking closed loops (sim), and the velocity-command footstep source (planner/mpc).
// References are independent where possible: finite differences of positions along mj_integratePos paths,
// planner's lipStateAt, MuJoCo's subtree_com / subtree_angmom / qfrc_bias, a numerically integrated unicycle.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <atomic>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "control/digit/digit_model.h"
#include "control/gait/lip_reference.h"
#include "control/gait/swing_trajectory.h"
#include "control/gait/walking_controller.h"
#include "control/osc/osc_qp.h"
#include "control/osc/whole_body.h"
#include "control/sim/digit_simulation.h"
#include "loop/corridor_run.h"
#include "loop/push_schedule.h"
#include "planner/core/input_error.h"
#include "planner/corridor/pipeline.h"
#include "planner/lip/lip_model.h"
#include "planner/mpc/velocity_command.h"
#include "planner/scene/scene_io.h"

using namespace stride;
using namespace stride::control;
using namespace stride::loop;

namespace {

// ---------------------------------------------------------------------------------------------------------------
// Helpers

double relErr(const Eigen::VectorXd& a, const Eigen::VectorXd& ref) {
  return (a - ref).norm() / std::max(1.0, ref.norm());
}

// Rotation vector of q (shortest way round).
Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.normalized());
  return aa.axis() * aa.angle();
}

// Angle between two orientations, rad (sign of the quaternion ignored).
double orientationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a * b.inverse()).angle();
}

const control::DigitModel& digitModel() {
  static const control::DigitModel* model =
      new control::DigitModel(control::loadDigitModel(control::defaultDigitModelPath()));
  return *model;
}

// Same criterion as DigitSimulation: a robot geom other than a foot in a contact.
bool nonFootContact(const control::DigitIndex& ix, const mjData& d) {
  for (int i = 0; i < d.ncon; ++i)
    for (int g : {d.contact[i].geom1, d.contact[i].geom2})
      if (g >= ix.robot_geom_begin && g < ix.robot_geom_end && g != ix.foot_geom[0] && g != ix.foot_geom[1])
        return true;
  return false;
}

std::array<bool, 2> footContacts(const control::DigitIndex& ix, const mjData& d) {
  std::array<bool, 2> c{false, false};
  for (int i = 0; i < d.ncon; ++i)
    for (int g : {d.contact[i].geom1, d.contact[i].geom2}) {
      if (g == ix.foot_geom[0]) c[0] = true;
      if (g == ix.foot_geom[1]) c[1] = true;
    }
  return c;
}

// Whole-robot COM (subtree of the torso) from a fresh mj_forward of (qpos, qvel).
Eigen::Vector3d mjCom(const mjModel* m, int root, const double* qpos) {
  control::MjDataPtr d(mj_makeData(m));
  mju_copy(d->qpos, qpos, m->nq);
  mj_kinematics(m, d.get());
  mj_comPos(m, d.get());
  return Eigen::Vector3d(d->subtree_com + 3 * root);
}

// ---------------------------------------------------------------------------------------------------------------
// 1. SwingTrajectory

struct SwingCase {
  Eigen::Vector3d p0{0.1, -0.12, 0.02}, p1{0.35, -0.05, -0.01};
  Eigen::Quaterniond q0 = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, -0.4, 1).normalized()));
  Eigen::Quaterniond q1 = Eigen::Quaterniond(Eigen::AngleAxisd(-0.5, Eigen::Vector3d(-0.3, 0.1, 1).normalized()));
  double T = 0.35, height = 0.08;
  SwingTrajectory traj() const { return SwingTrajectory(p0, q0, p1, q1, T, height); }
};

TEST(ControlSwing, EndpointsHaveZeroVelocityAndAcceleration) {
  const SwingCase c;
  const SwingTrajectory s = c.traj();
  const SwingSample a = s.at(0), b = s.at(c.T);
  EXPECT_LT((a.position - c.p0).norm(), 1e-12);
  EXPECT_LT((b.position - c.p1).norm(), 1e-12);
  EXPECT_LT(orientationDistance(a.orientation, c.q0), 1e-9);
  EXPECT_LT(orientationDistance(b.orientation, c.q1), 1e-9);
  for (const SwingSample* x : {&a, &b}) {
    EXPECT_LT(x->velocity.norm(), 1e-12);
    EXPECT_LT(x->acceleration.norm(), 1e-12);
    EXPECT_LT(x->angular_velocity.norm(), 1e-12);
    EXPECT_LT(x->angular_acceleration.norm(), 1e-12);
  }
  // Clamped outside [0, T].
  EXPECT_LT((s.at(-1).position - c.p0).norm(), 1e-12);
  EXPECT_LT((s.at(c.T + 1).position - c.p1).norm(), 1e-12);
}

TEST(ControlSwing, ApexAtHalfDuration) {
  const SwingCase c;
  const SwingTrajectory s = c.traj();
  const Eigen::Vector3d expected = 0.5 * (c.p0 + c.p1) + Eigen::Vector3d(0, 0, c.height);
  EXPECT_LT((s.at(0.5 * c.T).position - expected).norm(), 1e-12);
  // The bump is the highest point above the straight line: nowhere does the height above it exceed `height`.
  for (int k = 0; k <= 100; ++k) {
    const double t = c.T * k / 100.0;
    const double line_z = c.p0.z() + (s.at(t).position - c.p0).head<2>().norm() /
                                         std::max(1e-12, (c.p1 - c.p0).head<2>().norm()) * (c.p1.z() - c.p0.z());
    EXPECT_LE(s.at(t).position.z() - line_z, c.height + 1e-9) << "t=" << t;
  }
}

TEST(ControlSwing, DerivativesMatchFiniteDifferences) {
  const SwingCase c;
  const SwingTrajectory s = c.traj();
  const double h = 1e-5;
  double worst_v = 0, worst_a = 0, worst_w = 0, worst_wd = 0;
  for (int k = 1; k < 40; ++k) {
    const double t = c.T * k / 40.0;
    const SwingSample m = s.at(t - h), x = s.at(t), p = s.at(t + h);
    const Eigen::Vector3d v_fd = (p.position - m.position) / (2 * h);
    const Eigen::Vector3d a_fd = (p.velocity - m.velocity) / (2 * h);
    // Independent of the velocity field: the second difference of the position.
    const Eigen::Vector3d a_fd2 = (p.position - 2 * x.position + m.position) / (h * h);
    const Eigen::Vector3d w_fd = rotationVector(p.orientation * m.orientation.inverse()) / (2 * h);
    const Eigen::Vector3d wd_fd = (p.angular_velocity - m.angular_velocity) / (2 * h);
    worst_v = std::max(worst_v, relErr(x.velocity, v_fd));
    worst_a = std::max(worst_a, relErr(x.acceleration, a_fd));
    worst_w = std::max(worst_w, relErr(x.angular_velocity, w_fd));
    worst_wd = std::max(worst_wd, relErr(x.angular_acceleration, wd_fd));
    EXPECT_LT(relErr(x.acceleration, a_fd2), 1e-3) << "t=" << t;  // h^2 round-off ~ 1e-16 / 1e-10
  }
  EXPECT_LT(worst_v, 1e-5);
  EXPECT_LT(worst_a, 1e-5);
  EXPECT_LT(worst_w, 1e-5);
  EXPECT_LT(worst_wd, 1e-5);
}

TEST(ControlSwing, SetTargetKeepsStartAndMovesEnd) {
  const SwingCase c;
  SwingTrajectory s = c.traj();
  const Eigen::Vector3d p2(0.5, 0.1, 0.0);
  const Eigen::Quaterniond q2(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  s.setTarget(p2, q2);
  EXPECT_LT((s.target() - p2).norm(), 1e-15);
  EXPECT_LT((s.at(0).position - c.p0).norm(), 1e-12);
  EXPECT_LT(orientationDistance(s.at(0).orientation, c.q0), 1e-9);
  EXPECT_LT((s.at(c.T).position - p2).norm(), 1e-12);
  EXPECT_LT(orientationDistance(s.at(c.T).orientation, q2), 1e-9);
  EXPECT_LT((s.at(0.5 * c.T).position - (0.5 * (c.p0 + p2) + Eigen::Vector3d(0, 0, c.height))).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(s.duration(), c.T);
}

// ---------------------------------------------------------------------------------------------------------------
// 2. LipReference and QuinticComPath

TEST(ControlLipReference, MatchesPlannerLipStateAt) {
  LipParams p;
  p.H = 0.9;
  const double w = p.omega(), t0 = 1.3;
  const Eigen::Vector2d c0(0.12, -0.04), cd0(0.3, 0.18), pivot(0.05, -0.11);
  const LipReference ref(w, t0, c0, cd0, pivot, p.H);
  LipState x0;
  x0 << c0.x(), cd0.x(), c0.y(), cd0.y(), 0.2;
  // lipStateAt's input is the COP minus the COM at the start of the step: u = pivot - c0.
  const LipInput u(pivot.x() - c0.x(), pivot.y() - c0.y(), 0);
  for (double tau : {0.0, 0.05, 0.12, 0.2, 0.35, 0.5}) {
    const LipState x = lipStateAt(p, x0, u, tau);
    const ComSample s = ref.at(t0 + tau);
    EXPECT_NEAR(s.position.x(), x(0), 1e-12) << tau;
    EXPECT_NEAR(s.velocity.x(), x(1), 1e-12) << tau;
    EXPECT_NEAR(s.position.y(), x(2), 1e-12) << tau;
    EXPECT_NEAR(s.velocity.y(), x(3), 1e-12) << tau;
    EXPECT_DOUBLE_EQ(s.position.z(), p.H);
    EXPECT_EQ(s.velocity.z(), 0);
    EXPECT_EQ(s.acceleration.z(), 0);
    const Eigen::Vector2d a_expected = w * w * (s.position.head<2>() - pivot);
    EXPECT_LT((s.acceleration.head<2>() - a_expected).norm(), 1e-12) << tau;
  }
  EXPECT_EQ(ref.pivot(), pivot);
}

TEST(ControlLipReference, QuinticComPathHitsBoundaryConditions) {
  ComSample from{{0.1, -0.2, 0.95}, {0.3, 0.1, -0.05}, {1.0, -2.0, 0.5}};
  ComSample to{{0.25, 0.05, 0.9}, {-0.1, 0.4, 0.0}, {-3.0, 1.5, 0.2}};
  const double t0 = 2.0, T = 0.8;
  const QuinticComPath path(t0, T, from, to);
  EXPECT_DOUBLE_EQ(path.endTime(), t0 + T);
  const ComSample a = path.at(t0), b = path.at(t0 + T);
  EXPECT_LT((a.position - from.position).norm(), 1e-9);
  EXPECT_LT((a.velocity - from.velocity).norm(), 1e-9);
  EXPECT_LT((a.acceleration - from.acceleration).norm(), 1e-9);
  EXPECT_LT((b.position - to.position).norm(), 1e-9);
  EXPECT_LT((b.velocity - to.velocity).norm(), 1e-9);
  EXPECT_LT((b.acceleration - to.acceleration).norm(), 1e-9);
  // Interior: the velocity and acceleration are the derivatives of the position.
  const double h = 1e-5;
  for (double t : {t0 + 0.1, t0 + 0.4, t0 + 0.7}) {
    const ComSample m = path.at(t - h), x = path.at(t), p = path.at(t + h);
    EXPECT_LT(relErr(x.velocity, (p.position - m.position) / (2 * h)), 1e-6);
    EXPECT_LT(relErr(x.acceleration, (p.velocity - m.velocity) / (2 * h)), 1e-6);
  }
}

// ---------------------------------------------------------------------------------------------------------------
// 3. WholeBody against MuJoCo and finite differences

class ControlWholeBody : public ::testing::Test {
 protected:
  void SetUp() override {
    const control::DigitModel& dm = digitModel();
    m_ = dm.model();
    ix_ = &dm.index();
    control::MjDataPtr d = dm.makeStandingData();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-1, 1);
    // A slightly perturbed pose: integrate the standing pose along a random direction (keeps quaternions unit).
    Eigen::VectorXd dq(m_->nv);
    for (int i = 0; i < m_->nv; ++i) dq(i) = 0.05 * U(rng);
    qpos_.assign(d->qpos, d->qpos + m_->nq);
    mj_integratePos(m_, qpos_.data(), dq.data(), 1.0);
    qvel_.resize(m_->nv);
    for (int i = 0; i < m_->nv; ++i) qvel_[i] = U(rng);
    wb_ = std::make_unique<WholeBody>(m_);
    wb_->update(qpos_.data(), qvel_.data());
  }

  // qpos integrated along qvel for time t (the path with constant generalized velocity).
  std::vector<double> along(double t) const {
    std::vector<double> q = qpos_;
    mj_integratePos(m_, q.data(), qvel_.data(), t);
    return q;
  }

  const mjModel* m_ = nullptr;
  const control::DigitIndex* ix_ = nullptr;
  std::vector<double> qpos_, qvel_;
  std::unique_ptr<WholeBody> wb_;
};

// Along q(t) = integratePos(q, v, t) the generalized velocity is constant (MuJoCo's free joint: world-frame linear
// velocity and body-frame angular velocity, both integrated exactly by mj_integratePos; ball joints likewise in
// their local frame; hinges linearly), so d^2 p / dt^2 = J vdot + Jdot v = Jdot v. The second difference with
// Richardson extrapolation (h = 1e-3 and 5e-4, error O(h^4)) is an independent reference for the drift.
TEST_F(ControlWholeBody, PointDriftEqualsSecondDerivativeAlongPath) {
  const Eigen::Vector3d local(0.03, -0.02, 0.05);
  auto positions = [&](double t) {
    control::MjDataPtr d(mj_makeData(m_));
    const std::vector<double> q = along(t);
    mju_copy(d->qpos, q.data(), m_->nq);
    mj_kinematics(m_, d.get());
    std::vector<Eigen::Vector3d> p(m_->nbody);
    for (int b = 1; b < m_->nbody; ++b) {
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
      p[b] = Eigen::Vector3d(d->xpos + 3 * b) + R * local;
    }
    return p;
  };
  const double h = 1e-3;
  const auto p0 = positions(0), ph = positions(h), pm = positions(-h), ph2 = positions(h / 2), pm2 = positions(-h / 2);
  const auto p1 = positions(1e-6), pm1 = positions(-1e-6);
  double worst = 0, worst_rel = 0, largest = 0, worst_rate = 0;
  int worst_body = -1;
  for (int b = 1; b < m_->nbody; ++b) {
    const Eigen::Vector3d D1 = (ph[b] - 2 * p0[b] + pm[b]) / (h * h);
    const Eigen::Vector3d D2 = (ph2[b] - 2 * p0[b] + pm2[b]) / (h * h / 4);
    const Eigen::Vector3d ref = (4 * D2 - D1) / 3;
    const Kinematics3 k = wb_->point(b, local);
    EXPECT_LT((k.value - p0[b]).norm(), 1e-12) << m_->names + m_->name_bodyadr[b];
    const Eigen::Vector3d rate_fd = (p1[b] - pm1[b]) / 2e-6;
    worst_rate = std::max(worst_rate, (k.rate - rate_fd).norm());
    const double e = (k.drift - ref).norm();
    largest = std::max(largest, ref.norm());
    if (e > worst) worst = e, worst_body = b;
    worst_rel = std::max(worst_rel, e / std::max(1.0, ref.norm()));
  }
  std::printf("[ drift ] max |drift - d2p/dt2| = %.3g m/s^2 (body %s), max rel %.3g, largest |drift| %.3g; "
              "max |Jv - dp/dt| = %.3g m/s\n",
              worst, m_->names + m_->name_bodyadr[worst_body], worst_rel, largest, worst_rate);
  // The drift is a forward difference of J with eps = 1e-6 s: error ~ eps |v|^3 (lever arms ~1 m, |v_i| <= 1 and
  // up to ~10 joints in a chain), i.e. ~1e-4 at most; round-off of the difference ~1e-16 |J||v| / eps ~ 1e-9.
  EXPECT_LT(worst_rel, 1e-3);
  EXPECT_LT(worst_rate, 1e-6);
  EXPECT_GT(largest, 0.5);  // the check is not vacuous: the drifts are O(1) m/s^2

  // The angular drift: along the path the body's world angular velocity is J_r v, so Jdot_r v is its derivative.
  auto angular = [&](double t) {
    control::MjDataPtr d(mj_makeData(m_));
    const std::vector<double> q = along(t);
    mju_copy(d->qpos, q.data(), m_->nq);
    mju_copy(d->qvel, qvel_.data(), m_->nv);
    mj_kinematics(m_, d.get());
    mj_comPos(m_, d.get());
    mj_comVel(m_, d.get());
    std::vector<Eigen::Vector3d> w(m_->nbody);
    for (int b = 1; b < m_->nbody; ++b) {
      double res[6];
      mj_objectVelocity(m_, d.get(), mjOBJ_BODY, b, res, 0);
      w[b] = Eigen::Vector3d(res[0], res[1], res[2]);
    }
    return w;
  };
  const double ha = 1e-5;
  const auto wp = angular(ha), wm = angular(-ha), w0 = angular(0);
  double worst_ang = 0, worst_angrate = 0;
  for (int b = 1; b < m_->nbody; ++b) {
    const Kinematics3 k = wb_->angular(b);
    worst_angrate = std::max(worst_angrate, (k.rate - w0[b]).norm());
    worst_ang = std::max(worst_ang, (k.drift - (wp[b] - wm[b]) / (2 * ha)).norm() / std::max(1.0, k.drift.norm()));
  }
  std::printf("[ drift ] angular: max rel |drift - dw/dt| = %.3g, max |J_r v - omega| = %.3g\n", worst_ang,
              worst_angrate);
  EXPECT_LT(worst_angrate, 1e-9);
  EXPECT_LT(worst_ang, 1e-3);
}

TEST_F(ControlWholeBody, ComMatchesMuJoCoAndFiniteDifferences) {
  const int root = ix_->torso_body;
  const Kinematics3 c = wb_->com(root);
  EXPECT_LT((c.value - mjCom(m_, root, qpos_.data())).norm(), 1e-12);
  const double h = 1e-5;
  const Eigen::Vector3d rate_fd =
      (mjCom(m_, root, along(h).data()) - mjCom(m_, root, along(-h).data())) / (2 * h);
  EXPECT_LT((c.rate - rate_fd).norm(), 1e-7) << c.rate.transpose() << " vs " << rate_fd.transpose();
  EXPECT_GT(c.rate.norm(), 0.1);
  const double H = 1e-3;
  const Eigen::Vector3d c0 = mjCom(m_, root, qpos_.data());
  const Eigen::Vector3d D1 = (mjCom(m_, root, along(H).data()) - 2 * c0 + mjCom(m_, root, along(-H).data())) / (H * H);
  const Eigen::Vector3d D2 =
      (mjCom(m_, root, along(H / 2).data()) - 2 * c0 + mjCom(m_, root, along(-H / 2).data())) / (H * H / 4);
  const Eigen::Vector3d ref = (4 * D2 - D1) / 3;
  std::printf("[ com ] |Jv - dc/dt| = %.3g, |drift - d2c/dt2| = %.3g (|drift| %.3g)\n", (c.rate - rate_fd).norm(),
              (c.drift - ref).norm(), ref.norm());
  EXPECT_LT((c.drift - ref).norm(), 1e-3 * std::max(1.0, ref.norm()));
  EXPECT_NEAR(wb_->totalMass(root), 47.9, 0.1);
}

TEST_F(ControlWholeBody, CentroidalAngularMomentumMatchesBodySum) {
  const int root = ix_->torso_body;
  control::MjDataPtr d(mj_makeData(m_));
  mju_copy(d->qpos, qpos_.data(), m_->nq);
  mju_copy(d->qvel, qvel_.data(), m_->nv);
  mj_forward(m_, d.get());
  const Eigen::Vector3d c(d->subtree_com + 3 * root);
  Eigen::Vector3d L = Eigen::Vector3d::Zero();
  for (int b = 1; b < m_->nbody; ++b) {
    if (m_->body_rootid[b] != m_->body_rootid[root]) continue;
    double res[6];  // [angular; linear] at the body COM (xipos), world orientation
    mj_objectVelocity(m_, d.get(), mjOBJ_BODY, b, res, 0);
    const Eigen::Vector3d w(res[0], res[1], res[2]), vb(res[3], res[4], res[5]);
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->ximat + 9 * b);
    const Eigen::Matrix3d Iw = R * Eigen::Vector3d(m_->body_inertia + 3 * b).asDiagonal() * R.transpose();
    L += Iw * w + m_->body_mass[b] * (Eigen::Vector3d(d->xipos + 3 * b) - c).cross(vb);
  }
  const Eigen::Vector3d LA = wb_->centroidalAngular(root) * Eigen::Map<const Eigen::VectorXd>(qvel_.data(), m_->nv);
  // A second reference: MuJoCo's own subtree angular momentum about the subtree COM.
  mj_subtreeVel(m_, d.get());
  const Eigen::Vector3d Lmj(d->subtree_angmom + 3 * root);
  std::printf("[ angmom ] A v = %s, sum = %s, mj_subtreeVel = %s\n",
              ([&] {
                char s[96];
                std::snprintf(s, 96, "(%.5g %.5g %.5g)", LA.x(), LA.y(), LA.z());
                return std::string(s);
              })()
                  .c_str(),
              ([&] {
                char s[96];
                std::snprintf(s, 96, "(%.5g %.5g %.5g)", L.x(), L.y(), L.z());
                return std::string(s);
              })()
                  .c_str(),
              ([&] {
                char s[96];
                std::snprintf(s, 96, "(%.5g %.5g %.5g)", Lmj.x(), Lmj.y(), Lmj.z());
                return std::string(s);
              })()
                  .c_str());
  EXPECT_GT(L.norm(), 0.1);
  EXPECT_LT((LA - L).norm(), 1e-9 * std::max(1.0, L.norm()));
  EXPECT_LT((LA - Lmj).norm(), 1e-9 * std::max(1.0, L.norm()));
}

TEST_F(ControlWholeBody, InertiaAndBiasMatchMjForward) {
  const Eigen::MatrixXd& D = wb_->inertia();
  ASSERT_EQ(D.rows(), m_->nv);
  ASSERT_EQ(D.cols(), m_->nv);
  EXPECT_LT((D - D.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (D + D.transpose()));
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0) << eig.eigenvalues().minCoeff();

  control::MjDataPtr d(mj_makeData(m_));
  mju_copy(d->qpos, qpos_.data(), m_->nq);
  mju_copy(d->qvel, qvel_.data(), m_->nv);
  mj_forward(m_, d.get());
  std::vector<double> full(static_cast<size_t>(m_->nv) * m_->nv);
  mj_fullM(m_, full.data(), d->qM);
  const Eigen::MatrixXd Dmj = Eigen::Map<const Eigen::MatrixXd>(full.data(), m_->nv, m_->nv);
  EXPECT_LT((D - Dmj).cwiseAbs().maxCoeff(), 1e-12);
  Eigen::VectorXd c_mj(m_->nv);
  for (int i = 0; i < m_->nv; ++i) c_mj(i) = d->qfrc_bias[i] - d->qfrc_passive[i];
  EXPECT_GT((Eigen::Map<const Eigen::VectorXd>(d->qfrc_passive, m_->nv)).norm(), 1.0);  // the springs are in it
  EXPECT_LT((wb_->bias() - c_mj).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, c_mj.cwiseAbs().maxCoeff()));
  // The simulation's dynamics in the QP's form: D qacc_smooth + c = qfrc_actuator (zero here) + applied.
  Eigen::VectorXd lhs = D * Eigen::Map<const Eigen::VectorXd>(d->qacc_smooth, m_->nv) + wb_->bias();
  EXPECT_LT(lhs.cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, c_mj.cwiseAbs().maxCoeff()));
}

// ---------------------------------------------------------------------------------------------------------------
// 4. One OSC-QP tick against MuJoCo

TEST(ControlOscQp, StandingTickIsConsistentWithMuJoCo) {
  const control::DigitModel& dm = digitModel();
  const mjModel* m = dm.model();
  const control::DigitIndex& ix = dm.index();
  control::MjDataPtr d = dm.makeStandingData();
  WalkingController ctl(m, ix);
  const ControlTick tick = ctl.update(0, d->qpos, d->qvel, {true, true});
  ASSERT_EQ(tick.status, control::qp::QpStatus::Optimal) << control::qp::toString(tick.status);
  const Eigen::VectorXd x = ctl.lastFullSolution();
  const int nv = m->nv, nu = m->nu;
  const int nf = 2 * 4 * 3;  // two feet, four sole corners each, 3-D forces
  ASSERT_GE(x.size(), nv + nu + nf);
  const Eigen::VectorXd tau = x.segment(nv, nu);
  for (int a = 0; a < nu; ++a) {
    EXPECT_LE(std::abs(tau(a)), ix.torque_limit[a] * (1 + 1e-9)) << control::digit::motorName(a);
    EXPECT_NEAR(tick.ctrl(a) * ix.gear[a], tau(a), 1e-9);
    EXPECT_LE(std::abs(tick.ctrl(a)), ix.ctrl_limit[a] * (1 + 1e-9));
  }
  double fz = 0;
  for (int k = 0; k < nf / 3; ++k) fz += x(nv + nu + 3 * k + 2);
  const double weight = 47.9 * 9.80665;
  std::printf("[ osc ] normal forces %.2f N, weight %.2f N, QP iterations %d\n", fz, weight, tick.iterations);
  EXPECT_NEAR(fz, weight, 0.05 * weight);

  // MuJoCo's view of the keyframe: the feet rest exactly on z = 0, so with zero contact margin MuJoCo reports no
  // contact there (ncon = 0) and its qacc at t = 0 is a free fall (base z ~ -g): comparing against the QP's
  // rigid-contact vdot at t = 0 measures nothing about the QP. The comparison is therefore made on ticks after
  // 0.5 s of controlled standing, when MuJoCo's contacts carry the weight.
  mj_forward(m, d.get());
  std::printf("[ osc ] MuJoCo contacts in the standing keyframe: %d\n", d->ncon);
  for (int a = 0; a < nu; ++a) d->ctrl[a] = tick.ctrl(a);
  double worst_joint = 0, worst_base = 0;
  const int steps = static_cast<int>(std::lround(0.75 / m->opt.timestep));
  for (int i = 1; i <= steps; ++i) {
    mj_step(m, d.get());
    if (i % 5 != 0) continue;
    const ControlTick k = ctl.update(d->time, d->qpos, d->qvel, footContacts(ix, *d));
    ASSERT_EQ(k.status, control::qp::QpStatus::Optimal) << "t=" << d->time;
    for (int a = 0; a < nu; ++a) d->ctrl[a] = k.ctrl(a);
    if (d->time < 0.5) continue;
    mj_forward(m, d.get());  // MuJoCo's forward dynamics at this state with the commanded ctrl
    ASSERT_GT(d->ncon, 0);
    const Eigen::VectorXd xs = ctl.lastFullSolution();
    for (int a = 0; a < nu; ++a) {
      const int dof = ix.motor_joint[a].dof;
      worst_joint = std::max(worst_joint, std::abs(d->qacc[dof] - xs(dof)));
    }
    for (int j = 0; j < 6; ++j)
      worst_base = std::max(worst_base, std::abs(d->qacc[ix.base_dof + j] - xs(ix.base_dof + j)));
  }
  std::printf("[ osc ] max |qacc - vdot| over the ticks in [0.5, 0.75] s: actuated joints %.3g rad/s^2, "
              "floating base %.3g (m/s^2 or rad/s^2)\n", worst_joint, worst_base);
  // MuJoCo's contacts and loop constraints are soft (solref 5 ms) and its leaf springs are stiff joints, while the
  // QP imposes rigid feet, rigid loops and rigid springs: the two accelerations differ by O(1) even for a correct
  // QP (measured 1.6 rad/s^2 at the joints, 1.0 at the base). 3 rad/s^2 is small against the free-fall accelerations of
  // an unsupported robot
  // (~500 rad/s^2 at the knees, 9.8 m/s^2 at the base at t = 0) and catches sign, frame or layout errors.
  EXPECT_LT(worst_joint, 3.0);
  EXPECT_LT(worst_base, 3.0);
}

// ---------------------------------------------------------------------------------------------------------------
// 5. Standing under the controller

TEST(ControlStanding, StandsTwoSecondsWithoutDrift) {
  const control::DigitModel& dm = digitModel();
  const mjModel* m = dm.model();
  const control::DigitIndex& ix = dm.index();
  control::MjDataPtr d = dm.makeStandingData();
  WalkingController ctl(m, ix);
  const Eigen::Vector3d com0 = mjCom(m, ix.torso_body, d->qpos);
  // The controller's standing target: at its first update it settles the COM to the sole centres' midpoint over
  // settle_duration (walking_controller.cpp, beginSettle). In the keyframe that is ~4 cm ahead of the COM, so the
  // COM is checked against the start only up to that offset, and against the target once the settle is over.
  const Eigen::Vector2d mid = 0.5 * (Eigen::Vector2d(d->site_xpos + 3 * ix.foot_site[0]) +
                                     Eigen::Vector2d(d->site_xpos + 3 * ix.foot_site[1]));
  const double offset = (mid - com0.head<2>()).norm();
  const double settle = WalkingParams{}.settle_duration;
  double max_target_err = 0, max_late_drift = 0;
  Eigen::Vector2d com_at_settle = com0.head<2>();
  double min_z = 1e9, max_xy = 0, max_loop = 0;
  bool bad_contact = false;
  long failures = 0;
  const int steps = static_cast<int>(std::lround(2.0 / m->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    if (i % 5 == 0) {
      const ControlTick tick = ctl.update(d->time, d->qpos, d->qvel, footContacts(ix, *d));
      if (tick.status == control::qp::QpStatus::Optimal)
        for (int a = 0; a < m->nu; ++a) d->ctrl[a] = tick.ctrl(a);
      else
        ++failures;
    }
    mj_step(m, d.get());
    bad_contact = bad_contact || nonFootContact(ix, *d);
    min_z = std::min(min_z, d->qpos[ix.base_qpos + 2]);
    const Eigen::Vector2d c(d->subtree_com + 3 * ix.torso_body);
    max_xy = std::max(max_xy, (c - com0.head<2>()).norm());
    if (d->time <= settle) com_at_settle = c;
    if (d->time > settle + 0.1) {
      max_target_err = std::max(max_target_err, (c - mid).norm());
      max_late_drift = std::max(max_late_drift, (c - com_at_settle).norm());
    }
    max_loop = std::max(max_loop, control::loopResidual(*m, ix, *d));
  }
  EXPECT_EQ(ctl.phase(), GaitPhase::Stand);
  std::printf("[ stand ] min torso z %.4f m, max COM xy move from start %.4g m (start-to-target offset %.4g m), "
              "after the settle: max |COM - target| %.3g m, max drift %.3g m; max loop residual %.3g m, "
              "QP failures %ld\n", min_z, max_xy, offset, max_target_err, max_late_drift, max_loop, failures);
  EXPECT_FALSE(bad_contact);
  EXPECT_GT(min_z, 0.9);
  EXPECT_LT(max_xy, offset + 0.005);
  EXPECT_LT(max_target_err, 0.005);
  EXPECT_LT(max_late_drift, 0.005);
  EXPECT_LT(max_loop, 1e-3);
  EXPECT_EQ(failures, 0);
}

// ---------------------------------------------------------------------------------------------------------------
// 6. Walking smoke test and the negative control of the fall criterion

TEST(ControlWalking, WalksForwardSixSeconds) {
  const control::DigitModel& dm = digitModel();
  const VelocityCommand cmd = parseVelocityCommand("forward:0.2");
  control::MjDataPtr d0 = dm.makeStandingData();
  const Eigen::Vector3d com0 = mjCom(dm.model(), dm.index().torso_body, d0->qpos);
  auto mpc =
      std::make_shared<VelocityCommandMpc>(cmd, Eigen::Vector3d(com0.x(), com0.y(), 0), walkFootstepOptions(cmd));
  long mpc_calls = 0;
  FootstepSource source = [mpc, &mpc_calls](const LipState& x, Foot placed, int step, double t_init,
                                            double* ms) -> std::optional<Eigen::Vector3d> {
    ++mpc_calls;
    const auto f = mpc->plan(x, placed, step, t_init);
    if (ms) *ms = f ? f->solve.solve_ms : 0;
    if (!f) return std::nullopt;
    return f->landing;
  };
  DigitSimulation sim(dm, WalkingParams{}, DigitSimOptions{}, source);
  double max_loop = 0;  // the closed loops stay closed while walking (the model check)
  std::vector<double> step_starts, durations;  // the single-support phases, start to touchdown
  while (sim.time() < 6.0 && !sim.fell()) {
    sim.step();
    max_loop = std::max(max_loop, control::loopResidual(*dm.model(), dm.index(), *sim.data()));
    const double start = sim.controller().stepStart();
    if (sim.controller().phase() == GaitPhase::Single && (step_starts.empty() || start != step_starts.back()))
      step_starts.push_back(start);
  }
  std::printf("[ walk ] max loop residual while walking %.2e m\n", max_loop);
  EXPECT_LT(max_loop, 1e-3);
  // The steps last the MPC's T (the x_init it plans from is the state at T): with the swing curve ending at T the
  // foot touched down at 0.313 s (WalkingParams::swing_duration).
  for (size_t j = 1; j < step_starts.size(); ++j) durations.push_back(step_starts[j] - step_starts[j - 1]);
  ASSERT_GE(durations.size(), 5u);
  std::sort(durations.begin(), durations.end());
  const double T = WalkingParams{}.lip.T, median = durations[durations.size() / 2];
  std::printf("[ walk ] step durations: min %.3f median %.3f max %.3f s (T = %.3f s)\n", durations.front(), median,
              durations.back(), T);
  EXPECT_NEAR(median, T, 0.05 * T);
  const Eigen::Vector3d com1(sim.data()->subtree_com + 3 * dm.index().torso_body);
  const DigitRunMetrics& mt = sim.metrics();
  std::printf("[ walk ] t %.2f s, fell %d, steps %d, COM dx %.3f m dy %.3f m, max error %.4f m (rms %.4f), "
              "QP failures %ld, MPC calls %ld failures %ld, saturated ticks %ld\n",
              sim.time(), sim.fell(), sim.controller().steps(), com1.x() - com0.x(), com1.y() - com0.y(),
              mt.max_error, mt.rmsError(), mt.qp_failures, mpc_calls, mt.mpc_failures, mt.saturated_ticks);
  EXPECT_FALSE(sim.fell());
  EXPECT_GE(sim.time(), 6.0);
  EXPECT_GE(sim.controller().steps(), 12);
  // Measured 1.02 m: x_des moves at the commanded 0.2 m/s (walkFootstepOptions), so the ~5 s after the weight
  // shift cover about 5 x 0.2 m.
  EXPECT_GT(com1.x() - com0.x(), 0.8);
  EXPECT_LT(mt.max_error, 0.035);
  EXPECT_EQ(mt.qp_failures, 0);
  EXPECT_GT(mpc_calls, 0);
  EXPECT_EQ(mt.mpc_failures, 0);
}

// The stop (WalkingController's Settle): from 0.3 m/s the COM first comes to rest at its capture point, then moves
// to the feet's midpoint. Against the single quintic straight to the midpoint, which the arriving COM overshoots and
// must be brought back from, the reference asks for less horizontal acceleration (so less of the support polygon
// for the COP), and both end standing over the midpoint.
struct StopResult {
  double peak_acceleration = 0;  // m/s^2, of the COM reference during the stop
  double final_offset = 0;       // m, COM to the feet's midpoint at the end
  double final_speed = 0;        // m/s
  bool fell = true;
};

StopResult walkAndStop(bool at_capture_point) {
  const control::DigitModel& dm = digitModel();
  const VelocityCommand cmd = parseVelocityCommand("forward:0.3");
  control::MjDataPtr d0 = dm.makeStandingData();
  const Eigen::Vector3d com0 = mjCom(dm.model(), dm.index().torso_body, d0->qpos);
  auto mpc =
      std::make_shared<VelocityCommandMpc>(cmd, Eigen::Vector3d(com0.x(), com0.y(), 0), walkFootstepOptions(cmd));
  FootstepSource source = [mpc](const LipState& x, Foot placed, int step, double t_init,
                                double* ms) -> std::optional<Eigen::Vector3d> {
    const auto f = mpc->plan(x, placed, step, t_init);
    if (ms) *ms = f ? f->solve.solve_ms : 0;
    if (!f) return std::nullopt;
    return f->landing;
  };
  WalkingParams params;
  params.settle_at_capture_point = at_capture_point;
  DigitSimulation sim(dm, params, DigitSimOptions{}, source);
  StopResult r;
  while (sim.time() < 4.0 && !sim.fell()) sim.step();
  sim.requestStop();
  while (sim.time() < 7.0 && !sim.fell()) {
    sim.step();
    if (sim.controller().phase() == GaitPhase::Settle)
      r.peak_acceleration = std::max(r.peak_acceleration, sim.lastTick().com_reference.acceleration.head<2>().norm());
  }
  const WalkingController& c = sim.controller();
  const Eigen::Vector2d mid = 0.5 * (c.footPose(Foot::Left).head<2>() + c.footPose(Foot::Right).head<2>());
  r.final_offset = (sim.lastTick().com.head<2>() - mid).norm();
  r.final_speed = sim.lastTick().com_velocity.head<2>().norm();
  r.fell = sim.fell();
  EXPECT_EQ(c.phase(), GaitPhase::Stand);
  return r;
}

TEST(ControlWalking, TheStopComesToRestAtTheCapturePointThenCentres) {
  const StopResult capture = walkAndStop(true), direct = walkAndStop(false);
  std::printf("[ stop ] peak reference acceleration %.2f m/s^2 at the capture point, %.2f straight to the midpoint; "
              "final offset %.1f / %.1f mm, speed %.3f / %.3f m/s\n",
              capture.peak_acceleration, direct.peak_acceleration, 1e3 * capture.final_offset,
              1e3 * direct.final_offset, capture.final_speed, direct.final_speed);
  EXPECT_FALSE(capture.fell);
  EXPECT_FALSE(direct.fell);
  EXPECT_LT(capture.peak_acceleration, 0.75 * direct.peak_acceleration);
  EXPECT_LT(capture.final_offset, 0.01);
  EXPECT_LT(capture.final_speed, 0.02);
}

// A short scene: one box between start and goal, so the corridor has a bend.
Scene shortScene() {
  Scene s;
  s.name = "short";
  s.workspace = Box2{{0, 0}, {6, 4}};
  s.start = Vec2(1, 1);
  s.goal = Vec2(4.5, 2.5);
  ConvexPolygon box;
  box.vertices = {Vec2(2.4, 1.6), Vec2(3.2, 1.6), Vec2(3.2, 2.4), Vec2(2.4, 2.4)};
  s.static_obstacles.push_back(box);
  return s;
}

TEST(ControlCorridorRun, DigitReachesTheGoalOfAShortScene) {
  const Scene scene = shortScene();
  const auto cres = buildCorridorForScene(scene, CorridorPipelineOptions{});
  ASSERT_TRUE(cres.ok) << cres.reason;
  CorridorRunOptions o;
  o.mpc = digitCorridorMpcOptions();
  const CorridorRunResult r = runCorridor(digitModel(), scene, cres.corridor.corridor, o);
  std::printf("[ corridor ] %s after %.1f s, %d steps, max error %.4f m, clearance %.3f m, %d capture steps\n",
              toString(r.outcome), r.time, r.steps, r.metrics.max_error, r.clearance.statics.value, r.capture_steps);
  EXPECT_EQ(r.outcome, RunOutcome::Reached) << r.reason;
  EXPECT_GT(r.clearance.statics.value, 0);
  EXPECT_LT(r.metrics.max_error, 0.035);
}

TEST(ControlCorridorRun, AStallRePlansFromWhereTheRobotStands) {
  // The stall rule with a 0.5 s window fires during the standing and weight-shift phases (no progress toward w_1
  // for 1.3 s): each stall re-plans from the COM (cause "stalled") and the run still reaches the goal; max_stalls
  // bounds them.
  const Scene scene = shortScene();
  const auto cres = buildCorridorForScene(scene, CorridorPipelineOptions{});
  ASSERT_TRUE(cres.ok) << cres.reason;
  CorridorRunOptions o;
  o.mpc = digitCorridorMpcOptions();
  o.stall_time = 0.5;
  o.max_stalls = 2;
  const CorridorRunResult r = runCorridor(digitModel(), scene, cres.corridor.corridor, o);
  std::printf("[ stall ] %s after %.1f s, %d stalls, %zu re-plans\n", toString(r.outcome), r.time, r.stalls,
              r.replans.size());
  EXPECT_EQ(r.outcome, RunOutcome::Reached) << r.reason;
  EXPECT_GE(r.stalls, 1);
  EXPECT_LE(r.stalls, 2);
  int stalled = 0;
  for (const ReplanEvent& e : r.replans) stalled += e.cause == "stalled";
  EXPECT_EQ(stalled, r.stalls);
  // The default window never fires on the unobstructed short scene.
  o.stall_time = CorridorRunOptions{}.stall_time;
  EXPECT_EQ(runCorridor(digitModel(), scene, cres.corridor.corridor, o).stalls, 0);
}

TEST(ControlCorridorRun, ADiscParkedInTheOnlyPassageStopsTheRobotAsBlocked) {
  // A wall with one gap between start and goal; a disc comes to rest in the gap at t = 3 s, before the robot gets
  // there. The corridor planned at t = 0 runs through the gap; the robot stalls in front of the disc, the stall
  // re-plan (which counts the parked disc as an obstacle) finds no way, and the robot stops: `infeasible`,
  // "blocked", long before the time limit, without touching anything.
  Scene s;
  s.name = "blocked";
  s.workspace = Box2{{0, 0}, {7, 4}};
  s.start = Vec2(1, 2);
  s.goal = Vec2(6, 2);
  s.static_obstacles.push_back(ConvexPolygon{{Vec2(3.3, 0), Vec2(3.7, 0), Vec2(3.7, 1.3), Vec2(3.3, 1.3)}});
  s.static_obstacles.push_back(ConvexPolygon{{Vec2(3.3, 2.7), Vec2(3.7, 2.7), Vec2(3.7, 4), Vec2(3.3, 4)}});
  MovingObstacle disc;
  disc.semi_axes = Vec2(0.5, 0.5);
  disc.path = {{0, Vec2(5.5, 3.2), 0}, {3, Vec2(3.5, 2), 0}};
  s.moving_obstacles.push_back(disc);
  const auto cres = buildCorridorForScene(s, CorridorPipelineOptions{});
  ASSERT_TRUE(cres.ok) << cres.reason;
  CorridorRunOptions o;
  o.mpc = digitCorridorMpcOptions();
  const CorridorRunResult r = runCorridor(digitModel(), s, cres.corridor.corridor, o);
  std::printf("[ blocked ] %s after %.1f s, %d stalls; clearances %.3f / %.3f m; %s\n", toString(r.outcome), r.time,
              r.stalls, r.clearance.statics.value, r.clearance.moving.value, r.reason.c_str());
  EXPECT_EQ(r.outcome, RunOutcome::Infeasible) << r.reason;
  EXPECT_EQ(r.reason.rfind("blocked", 0), 0u) << r.reason;
  EXPECT_GE(r.stalls, 1);
  EXPECT_GT(r.clearance.statics.value, 0);
  EXPECT_GT(r.clearance.moving.value, 0);
  EXPECT_LT(r.time, 0.5 * runTimeLimit(cres.corridor.corridor, o));
}

TEST(ControlCorridorRun, ADiscParkedOnTheCorridorAheadIsGoneRoundByANewCorridor) {
  // A generated crossing room (gen-maps --family crossing --seed 41, crossing-003): one disc comes to rest for good
  // at t = 50.5 s inside the last polytope, where the corridor planned at t = 0 leaves the robot a 0.28 m gap
  // between the grown disc and the wall. Without the re-plan Digit is squeezed into that gap, the MPC needs escape
  // steps and Digit falls at 99 s (docs/RESULTS.md). With it Algorithm 1 runs again when the disc parks, round
  // the disc, and Digit reaches the goal clear of everything.
  const Scene s = loadScene(std::string(STRIDE_SOURCE_DIR) + "/tests/data/scenes/disc_parks_on_the_corridor.json");
  const auto cres = buildCorridorForScene(s, CorridorPipelineOptions{});
  ASSERT_TRUE(cres.ok) << cres.reason;
  const CorridorRunResult r = runCorridor(digitModel(), s, cres.corridor.corridor, digitCorridorRunOptions());
  std::printf("[ parked ] %s after %.1f s, %zu re-plans, %d capture steps; clearances %.3f / %.3f m\n",
              toString(r.outcome), r.time, r.replans.size(), r.capture_steps, r.clearance.statics.value,
              r.clearance.moving.value);
  EXPECT_EQ(r.outcome, RunOutcome::Reached) << r.reason;
  ASSERT_FALSE(r.replans.empty());
  EXPECT_EQ(r.replans.front().cause, "obstacle 1 parked");
  EXPECT_EQ(r.replans.front().kind, ReplanKind::Rebuilt);
  EXPECT_NEAR(r.replans.front().t, 50.5, 0.5);
  EXPECT_GT(r.clearance.statics.value, 0);
  EXPECT_GT(r.clearance.moving.value, 0.1);
}

TEST(ControlCorridorRun, TheReportDoesNotDependOnTheMachinesLoad) {
  // The short scene with a crossing disc, run twice: alone and beside a thread that keeps a core busy (and, on a
  // 2-core machine, contends with the run). No wall-clock budget by default, so every number of the report is the
  // same bit for bit; only the timings may differ.
  Scene scene = shortScene();
  MovingObstacle disc;
  disc.semi_axes = Vec2(0.3, 0.3);
  disc.path = {{0, Vec2(3.8, 0.3), 0}, {8, Vec2(3.8, 3.7), 0}};  // crosses the corridor's second leg once
  scene.moving_obstacles.push_back(disc);
  const auto cres = buildCorridorForScene(scene, CorridorPipelineOptions{});
  ASSERT_TRUE(cres.ok) << cres.reason;
  CorridorRunOptions o;
  o.mpc = digitCorridorMpcOptions();
  ASSERT_EQ(o.mpc.solve.max_time_ms, 0);
  const CorridorRunResult quiet = runCorridor(digitModel(), scene, cres.corridor.corridor, o);
  std::atomic<bool> stop{false};
  std::vector<std::thread> hogs;
  for (int k = 0; k < 2; ++k)
    hogs.emplace_back([&stop] {
      volatile double x = 1;
      while (!stop) x = x * 1.0000001 + 1e-9;
    });
  const CorridorRunResult busy = runCorridor(digitModel(), scene, cres.corridor.corridor, o);
  stop = true;
  for (auto& h : hogs) h.join();
  std::printf("[ determinism ] %s after %.3f s, %d steps, clearances %.6f / %.6f m, max error %.6f m\n",
              toString(quiet.outcome), quiet.time, quiet.steps, quiet.clearance.statics.value,
              quiet.clearance.moving.value, quiet.metrics.max_error);
  EXPECT_EQ(quiet.outcome, busy.outcome);
  EXPECT_EQ(quiet.reason, busy.reason);
  EXPECT_EQ(quiet.steps, busy.steps);
  EXPECT_EQ(quiet.time, busy.time);
  EXPECT_EQ(quiet.clearance.statics.value, busy.clearance.statics.value);
  EXPECT_EQ(quiet.clearance.moving.value, busy.clearance.moving.value);
  EXPECT_EQ(quiet.metrics.max_error, busy.metrics.max_error);
  EXPECT_EQ(quiet.metrics.rmsError(), busy.metrics.rmsError());
  EXPECT_EQ(quiet.recovery, busy.recovery);
  EXPECT_EQ(quiet.trace.com.back(), busy.trace.com.back());
}

TEST(ControlCorridorRun, DigitReachesTheGoalOfFig7) {
  // The README's scene, as `stride run scenes/fig7.json` runs it (about half a minute of wall clock at 3x real
  // time): the goal without a fall or a collision, the tracking error within the paper's 3.5 cm. Measured: reached
  // after 80.5 s, 8.0 mm, 103 mm clearance (docs/RESULTS.md).
  const Scene scene = loadScene(std::string(STRIDE_SOURCE_DIR) + "/scenes/fig7.json");
  const auto cres = buildCorridorForScene(scene, CorridorPipelineOptions{});
  ASSERT_TRUE(cres.ok) << cres.reason;
  CorridorRunOptions o;
  o.mpc = digitCorridorMpcOptions();
  const CorridorRunResult r = runCorridor(digitModel(), scene, cres.corridor.corridor, o);
  std::printf("[ corridor ] fig7: %s after %.1f s, %d steps, max error %.4f m, clearance %.3f m, %d safest, %d "
              "capture steps, %d steps shortened\n", toString(r.outcome), r.time, r.steps, r.metrics.max_error,
              r.clearance.statics.value, r.safest_steps, r.capture_steps, r.shortened_steps);
  EXPECT_EQ(r.outcome, RunOutcome::Reached) << r.reason;
  EXPECT_GT(r.clearance.statics.value, 0);
  EXPECT_GT(r.clearance.moving.value, 0);
  EXPECT_LT(r.metrics.max_error, 0.035);
}

TEST(ControlCorridorRun, AnObstacleDroppedOnTheCorridorMidRunIsWalkedAround) {
  // The scene edited while Digit walks (the GUI's SceneEdits). A straight corridor from (1, 2) to
  // (5, 2); at t = 4 s a box lands across it 1.5 m ahead. The run must re-plan from Digit's COM (one "scene changed"
  // event, rebuilt) and reach the goal without its disc touching the box, which the outcome now checks.
  Scene scene;
  scene.name = "drop";
  scene.workspace = Box2{{0, 0}, {6, 4}};
  scene.start = Vec2(1, 2);
  scene.goal = Vec2(5, 2);
  const auto cres = buildCorridorForScene(scene, CorridorPipelineOptions{});
  ASSERT_TRUE(cres.ok) << cres.reason;
  Scene edited = scene;
  ConvexPolygon box;
  box.vertices = {Vec2(2.8, 1.7), Vec2(3.2, 1.7), Vec2(3.2, 2.3), Vec2(2.8, 2.3)};
  edited.static_obstacles.push_back(box);
  ASSERT_GE(containingPolytope(cres.corridor.corridor, Vec2(3.0, 2.0)), 0);  // the first corridor crosses the box
  CorridorRunOptions o;
  o.mpc = digitCorridorMpcOptions();
  double now = 0;
  bool sent = false;
  const CorridorRunResult r = runCorridor(
      digitModel(), scene, cres.corridor.corridor, o,
      [&](const DigitSimulation& sim, const ReplanningMpc&) { now = sim.time(); },
      [&]() -> std::optional<Scene> {
        if (sent || now < 4.0) return std::nullopt;
        sent = true;
        return edited;
      });
  std::printf("[ corridor ] edited: %s after %.1f s, %d steps, clearance %.3f m, %zu re-plans\n", toString(r.outcome),
              r.time, r.steps, r.clearance.statics.value, r.replans.size());
  ASSERT_EQ(r.replans.size(), 1u);
  const ReplanEvent& e = r.replans[0];
  EXPECT_EQ(e.kind, ReplanKind::Rebuilt) << e.reason;
  EXPECT_EQ(e.cause, "scene changed");
  EXPECT_NEAR(e.t, 4.0, 1e-3);
  EXPECT_LT((e.from - scene.start).norm(), 1.0);  // from where Digit was, not from the start
  EXPECT_EQ(r.outcome, RunOutcome::Reached) << r.reason;
  EXPECT_GT(r.clearance.statics.value, 0);  // includes the box
  // The control: the box there from the start, but the first corridor kept: Digit walks into it.
  const CorridorRunResult blind = runCorridor(digitModel(), edited, cres.corridor.corridor, o);
  std::printf("[ corridor ] not re-planned: %s after %.1f s (%s)\n", toString(blind.outcome), blind.time,
              blind.reason.c_str());
  EXPECT_EQ(blind.outcome, RunOutcome::Collided);
}

TEST(ControlCorridorRun, StepTimingCatchesThePushesThatMadeFixedStepsCollide) {
  // Trial 1 of `stride bench push scenes/fig7.json --seed 1`: with every step lasting T (`--fixed-step-timing`) a push
  // cancels the sway before a foot lands, the next step drifts toward the first passage's wall and the disc touches it
  // at 26.1 s. With the step timing (loop/step_timing.h) the steps after such pushes end early and the robot is still
  // walking, clear of the walls, at 28 s. Each run takes about 25 s of wall clock.
  Scene scene = loadScene(std::string(STRIDE_SOURCE_DIR) + "/scenes/fig7.json");
  scene.moving_obstacles.clear();  // as the bench (and the paper's Fig. 7(c))
  const auto cres = buildCorridorForScene(scene, CorridorPipelineOptions{});
  ASSERT_TRUE(cres.ok) << cres.reason;
  CorridorRunOptions o;
  o.mpc = digitCorridorMpcOptions();
  o.pushes = pushSchedules(1, 2)[1];
  o.time_limit = 28;
  o.step_timing.enabled = false;
  const CorridorRunResult fixed = runCorridor(digitModel(), scene, cres.corridor.corridor, o);
  o.step_timing.enabled = true;
  const CorridorRunResult timed = runCorridor(digitModel(), scene, cres.corridor.corridor, o);
  std::printf("[ corridor ] trial 1's pushes: fixed T %s at %.1f s; step timing %s at %.1f s, %d steps shortened, "
              "clearance %.3f m\n", toString(fixed.outcome), fixed.time, toString(timed.outcome), timed.time,
              timed.shortened_steps, timed.clearance.statics.value);
  EXPECT_EQ(fixed.outcome, RunOutcome::Collided) << fixed.reason;
  EXPECT_EQ(fixed.shortened_steps, 0);
  EXPECT_EQ(timed.outcome, RunOutcome::Timeout) << timed.reason;  // walking until the limit
  EXPECT_GT(timed.clearance.statics.value, 0);
  EXPECT_GT(timed.shortened_steps, 0);
}

TEST(ControlCorridorRun, AHardPushEndsTheRunAsAFailure) {
  // 600 N sideways for 0.2 s, about ten times the paper's pushes: the run must end promptly as a reported failure,
  // not hang or pass. With every step lasting T it is a fall; with the step timing the shortened steps come so fast
  // that three of them without an MPC solution end the run as infeasible first (measured: at 3.9 s).
  const Scene scene = shortScene();
  const auto cres = buildCorridorForScene(scene, CorridorPipelineOptions{});
  ASSERT_TRUE(cres.ok) << cres.reason;
  CorridorRunOptions o;
  o.mpc = digitCorridorMpcOptions();
  o.pushes.push_back(Push{3.0, 0.2, Eigen::Vector3d(0, 600, 0)});
  const CorridorRunResult r = runCorridor(digitModel(), scene, cres.corridor.corridor, o);
  o.step_timing.enabled = false;
  const CorridorRunResult fixed = runCorridor(digitModel(), scene, cres.corridor.corridor, o);
  std::printf("[ corridor ] pushed: %s after %.1f s (%s); fixed T: %s after %.1f s\n", toString(r.outcome), r.time,
              r.reason.c_str(), toString(fixed.outcome), fixed.time);
  EXPECT_TRUE(r.outcome == RunOutcome::Fell || r.outcome == RunOutcome::Infeasible) << toString(r.outcome);
  EXPECT_LT(r.time, 6.0);
  EXPECT_EQ(fixed.outcome, RunOutcome::Fell);
  EXPECT_LT(fixed.time, 6.0);
}

TEST(ControlWalking, RejectsInvalidTouchdownParameters) {
  WalkingParams p;
  p.swing_duration = 0;
  EXPECT_THROW(WalkingController(digitModel().model(), digitModel().index(), p), std::invalid_argument);
  p = WalkingParams{};
  p.earliest_touchdown = 1.2;  // after latest_touchdown
  EXPECT_THROW(WalkingController(digitModel().model(), digitModel().index(), p), std::invalid_argument);
}

TEST(ControlWalking, ZeroTorqueFalls) {
  const control::DigitModel& dm = digitModel();
  const mjModel* m = dm.model();
  const control::DigitIndex& ix = dm.index();
  control::MjDataPtr d = dm.makeStandingData();
  const DigitSimOptions opt;
  bool fell = false;
  double fall_time = -1;
  const int steps = static_cast<int>(std::lround(2.0 / m->opt.timestep));
  for (int i = 0; i < steps && !fell; ++i) {
    for (int a = 0; a < m->nu; ++a) d->ctrl[a] = 0;
    mj_step(m, d.get());
    fell = d->qpos[ix.base_qpos + 2] < opt.fall_height || nonFootContact(ix, *d);
    if (fell) fall_time = d->time;
  }
  std::printf("[ fall ] zero torque: fell %d at t = %.3f s, torso z %.3f m\n", fell, fall_time,
              d->qpos[ix.base_qpos + 2]);
  EXPECT_TRUE(fell);
}

// ---------------------------------------------------------------------------------------------------------------
// 7. Velocity commands

TEST(ControlVelocityCommand, ParsesValidCommands) {
  VelocityCommand c = parseVelocityCommand("forward:0.3");
  EXPECT_DOUBLE_EQ(c.speed, 0.3);
  EXPECT_DOUBLE_EQ(c.yaw_rate, 0);
  c = parseVelocityCommand("turn:0.3");
  EXPECT_DOUBLE_EQ(c.speed, 0.1);
  EXPECT_DOUBLE_EQ(c.yaw_rate, 0.3);
  c = parseVelocityCommand("arc:0.3,0.2");
  EXPECT_DOUBLE_EQ(c.speed, 0.3);
  EXPECT_DOUBLE_EQ(c.yaw_rate, 0.2);
  c = parseVelocityCommand("arc:0.2,-0.4");
  EXPECT_DOUBLE_EQ(c.yaw_rate, -0.4);
}

TEST(ControlVelocityCommand, RejectsGarbage) {
  for (const char* s : {"forward", "forward:x", "jump:1", "forward:9", "forward:", "arc:0.3", "arc:0.3,x",
                        "forward:0.3x", "turn:5", "forward:-0.1", ""}) {
    EXPECT_THROW(parseVelocityCommand(s), InputError) << "'" << s << "'";
  }
  try {
    parseVelocityCommand("jump:1", "--cmd");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--cmd");
  }
}

// Unicycle x' = V cos psi, y' = V sin psi, psi' = W integrated by RK4: an independent reference for carrotAt.
Eigen::Vector3d integrateUnicycle(const VelocityCommand& c, Eigen::Vector3d s, double t) {
  const int n = 20000;
  const double h = t / n;
  auto f = [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(c.speed * std::cos(x.z()), c.speed * std::sin(x.z()), c.yaw_rate);
  };
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d k1 = f(s), k2 = f(s + 0.5 * h * k1), k3 = f(s + 0.5 * h * k2), k4 = f(s + h * k3);
    s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return s;
}

TEST(ControlVelocityCommand, CarrotFollowsUnicycle) {
  const Eigen::Vector3d start(1.0, -2.0, 0.4);
  const VelocityCommand straight = parseVelocityCommand("forward:0.3");
  for (double t : {0.0, 1.0, 3.7}) {
    const Eigen::Vector3d p = carrotAt(straight, start, t);
    EXPECT_NEAR(p.x(), start.x() + 0.3 * t * std::cos(0.4), 1e-12);
    EXPECT_NEAR(p.y(), start.y() + 0.3 * t * std::sin(0.4), 1e-12);
    EXPECT_NEAR(p.z(), 0.4, 1e-12);
  }
  for (const char* text : {"arc:0.3,0.2", "arc:0.25,-0.5", "turn:0.3"}) {
    const VelocityCommand arc = parseVelocityCommand(text);
    for (double t : {0.5, 2.0, 7.0}) {
      const Eigen::Vector3d p = carrotAt(arc, start, t), ref = integrateUnicycle(arc, start, t);
      EXPECT_LT((p.head<2>() - ref.head<2>()).norm(), 1e-9) << text << " t=" << t;
      EXPECT_NEAR(p.z(), start.z() + arc.yaw_rate * t, 1e-12) << text;
    }
    // A full circle returns to the start; half way it is a diameter 2 V / |W| away.
    const double period = 2 * M_PI / std::abs(arc.yaw_rate);
    EXPECT_LT((carrotAt(arc, start, period).head<2>() - start.head<2>()).norm(), 1e-9) << text;
    EXPECT_NEAR((carrotAt(arc, start, period / 2).head<2>() - start.head<2>()).norm(),
                2 * arc.speed / std::abs(arc.yaw_rate), 1e-9)
        << text;
  }
}

}  // namespace
