// The project's Digit model (assets/digit/digit.xml) and its loader (control/digit). Expected numbers come from
// the reference model's facts table, as cited in assets/digit/README.md (Agility digit-v3 as published by
// osudrl/roadrunner 55a092eb, MIT): sizes, total mass, standing COM height, loop closure, and the joint-PD
// standing check with its "5x" gains.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "control/digit/digit_model.h"
#include "planner/core/input_error.h"

using namespace stride;

namespace {

std::string modelPath() { return std::string(STRIDE_SOURCE_DIR) + "/assets/digit/digit.xml"; }

class DigitModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { digit_ = new control::DigitModel(control::loadDigitModel(modelPath())); }
  static void TearDownTestSuite() {
    delete digit_;
    digit_ = nullptr;
  }
  static control::DigitModel* digit_;
};
control::DigitModel* DigitModelTest::digit_ = nullptr;

// Largest |efc_pos| over the equality rows of the last mj_forward/mj_step (MuJoCo's own loop violation).
double equalityEfcResidual(const mjData& d) {
  double worst = 0;
  for (int i = 0; i < d.nefc; ++i)
    if (d.efc_type[i] == mjCNSTR_EQUALITY) worst = std::fmax(worst, std::fabs(d.efc_pos[i]));
  return worst;
}

// Lowest point of the two foot boxes in world z.
double lowestFootPoint(const mjModel& m, const control::DigitIndex& ix, const mjData& d) {
  double lowest = 1e9;
  for (int g : ix.foot_geom) {
    const double* s = m.geom_size + 3 * g;
    const double* R = d.geom_xmat + 9 * g;
    for (int c = 0; c < 8; ++c) {
      const double l[3] = {(c & 1 ? 1 : -1) * s[0], (c & 2 ? 1 : -1) * s[1], (c & 4 ? 1 : -1) * s[2]};
      lowest = std::fmin(lowest, d.geom_xpos[3 * g + 2] + R[6] * l[0] + R[7] * l[1] + R[8] * l[2]);
    }
  }
  return lowest;
}

bool hasNonFootContact(const control::DigitIndex& ix, const mjData& d) {
  for (int i = 0; i < d.ncon; ++i)
    for (int g : {d.contact[i].geom1, d.contact[i].geom2})
      if (g >= ix.robot_geom_begin && g < ix.robot_geom_end && g != ix.foot_geom[0] && g != ix.foot_geom[1])
        return true;
  return false;
}

struct StandResult {
  double drop = 0;          // base origin height: start minus lowest during the run, m
  double max_tilt_deg = 0;  // largest angle between the torso z axis and world z
  double max_loop = 0;      // largest loopResidual over the run, m
  double max_efc = 0;       // largest |efc_pos| of the equality rows over the run, m
  bool non_foot_contact = false;
  double us_per_step = 0;   // wall time per step, controller included
};

// Joint PD on the 20 motors towards the standing angles for `seconds` (reference README, "Standing check"):
// tau = kp (q* - q) - kd qd, ctrl = tau / gear, clipped to ctrlrange (MuJoCo clips too). Gains: the "5x" row,
// kp hip roll/yaw 400, hip pitch 550, knee 700, toe A/B 200, shoulder roll/pitch and elbow 400, shoulder yaw 250
// Nm/rad; kd 17.9, 22.4, 26.8, 13.4, 20.1, 15.7 Nm s/rad. With `pd` false every ctrl stays 0.
StandResult runStand(const control::DigitModel& digit, bool pd, double seconds) {
  const mjModel* m = digit.model();
  const control::DigitIndex& ix = digit.index();
  control::MjDataPtr data = digit.makeStandingData();
  mjData* d = data.get();
  // Per motor within a limb: leg hip roll, hip yaw, hip pitch, knee, toe A, toe B; arm roll, pitch, yaw, elbow.
  const double kp_leg[6] = {400, 400, 550, 700, 200, 200}, kd_leg[6] = {17.9, 17.9, 22.4, 26.8, 13.4, 13.4};
  const double kp_arm[4] = {400, 400, 250, 400}, kd_arm[4] = {20.1, 20.1, 15.7, 20.1};
  double kp[control::digit::kNumMotors], kd[control::digit::kNumMotors], target[control::digit::kNumMotors];
  for (int k = 0; k < control::digit::kNumMotors; ++k) {
    const int limb = k % 10;  // 0..5 leg, 6..9 arm (actuator order: leg, arm, leg, arm)
    kp[k] = limb < 6 ? kp_leg[limb] : kp_arm[limb - 6];
    kd[k] = limb < 6 ? kd_leg[limb] : kd_arm[limb - 6];
    target[k] = d->qpos[ix.motor_joint[k].qpos];
  }
  StandResult r;
  const double z0 = d->qpos[ix.base_qpos + 2];
  double z_min = z0;
  const int steps = static_cast<int>(std::lround(seconds / m->opt.timestep));
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    for (int k = 0; k < control::digit::kNumMotors; ++k) {
      const control::JointAddress& j = ix.motor_joint[k];
      const double tau = pd ? kp[k] * (target[k] - d->qpos[j.qpos]) - kd[k] * d->qvel[j.dof] : 0.0;
      d->ctrl[ix.actuator[k]] = std::fmax(-ix.ctrl_limit[k], std::fmin(ix.ctrl_limit[k], tau / ix.gear[k]));
    }
    mj_step(m, d);
    z_min = std::fmin(z_min, d->qpos[ix.base_qpos + 2]);
    const double cos_tilt = d->xmat[9 * ix.torso_body + 8];
    r.max_tilt_deg = std::fmax(r.max_tilt_deg, std::acos(std::fmin(1.0, cos_tilt)) * 180 / M_PI);
    r.max_loop = std::fmax(r.max_loop, control::loopResidual(*m, ix, *d));
    r.max_efc = std::fmax(r.max_efc, equalityEfcResidual(*d));
    r.non_foot_contact = r.non_foot_contact || hasNonFootContact(ix, *d);
  }
  const auto t1 = std::chrono::steady_clock::now();
  r.drop = z0 - z_min;
  r.us_per_step = std::chrono::duration<double, std::micro>(t1 - t0).count() / steps;
  return r;
}

}  // namespace

TEST_F(DigitModelTest, LoadsWithTheReferenceSizes) {
  const mjModel* m = digit_->model();
  EXPECT_EQ(m->nq, 61);
  EXPECT_EQ(m->nv, 54);
  EXPECT_EQ(m->nu, 20);
  EXPECT_EQ(m->neq, 6);
  EXPECT_EQ(m->nmesh, 0);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.0005);
  for (int a = 0; a < m->nu; ++a) {
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
    EXPECT_EQ(m->actuator_dyntype[a], mjDYN_NONE);
  }
  EXPECT_EQ(digit_->source(), modelPath());
}

TEST_F(DigitModelTest, TotalMassMatchesReference) {
  EXPECT_NEAR(mj_getTotalmass(digit_->model()), 47.9254, 0.02 * 47.9254);
}

TEST_F(DigitModelTest, IndexResolvesMotorsSpringsAndLimits) {
  const mjModel* m = digit_->model();
  const control::DigitIndex& ix = digit_->index();
  EXPECT_EQ(ix.base_qpos, 0);
  EXPECT_EQ(ix.base_dof, 0);
  // Joint-side torque limits gear * ctrlrange (reference README, actuator table).
  const double gear[10] = {80, 50, 16, 16, 50, 50, 80, 80, 50, 80};
  const double limit[10] = {113.0, 79.18, 216.93, 231.32, 41.98, 41.98, 113.0, 113.0, 79.18, 113.0};
  for (int k = 0; k < control::digit::kNumMotors; ++k) {
    SCOPED_TRACE(control::digit::motorName(k));
    EXPECT_EQ(ix.actuator[k], k);
    EXPECT_DOUBLE_EQ(ix.gear[k], gear[k % 10]);
    EXPECT_NEAR(ix.torque_limit[k], limit[k % 10], 0.01);
    EXPECT_EQ(m->jnt_qposadr[ix.motor_joint[k].joint], ix.motor_joint[k].qpos);
  }
  EXPECT_DOUBLE_EQ(ix.spring_stiffness[control::digit::kLeftShin], 6000);
  EXPECT_DOUBLE_EQ(ix.spring_stiffness[control::digit::kRightShin], 6000);
  EXPECT_DOUBLE_EQ(ix.spring_stiffness[control::digit::kLeftHeel], 4375);
  EXPECT_DOUBLE_EQ(ix.spring_stiffness[control::digit::kRightHeel], 4375);
  // Every qpos entry is accounted for exactly once: 7 base + 20 motors + 4 springs + 6 passive + 6 * 4 rods.
  std::vector<int> owner(m->nq, 0);
  for (int i = 0; i < 7; ++i) ++owner[ix.base_qpos + i];
  for (const auto& j : ix.motor_joint) ++owner[j.qpos];
  for (const auto& j : ix.spring) ++owner[j.qpos];
  for (const auto& j : ix.passive) ++owner[j.qpos];
  for (const auto& j : ix.rod)
    for (int i = 0; i < 4; ++i) ++owner[j.qpos + i];
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(owner[i], 1) << "qpos " << i;
  // Foot boxes: 0.235 x 0.080 x 0.023 m, friction 0.7.
  for (int s = 0; s < 2; ++s) {
    const int g = ix.foot_geom[s];
    EXPECT_NEAR(2 * m->geom_size[3 * g + 0], 0.080, 1e-9);
    EXPECT_NEAR(2 * m->geom_size[3 * g + 1], 0.235, 1e-9);
    EXPECT_NEAR(2 * m->geom_size[3 * g + 2], 0.023, 1e-9);
    EXPECT_DOUBLE_EQ(m->geom_friction[3 * g], 0.7);
    EXPECT_EQ(m->geom_bodyid[g], ix.foot_body[s]);
  }
  EXPECT_EQ(m->body_parentid[ix.torso_body], 0);
  EXPECT_GE(ix.floor_geom, 0);
  EXPECT_EQ(ix.stand_qpos.size(), static_cast<size_t>(m->nq));
}

TEST_F(DigitModelTest, StandingPoseRestsOnTheFloorWithTheReferenceComHeight) {
  const mjModel* m = digit_->model();
  const control::DigitIndex& ix = digit_->index();
  control::MjDataPtr d = digit_->makeStandingData();
  const double com_z = d->subtree_com[3 * ix.torso_body + 2];
  std::printf("[ digit    ] standing COM (%.4f, %.4f, %.4f) m, base z %.4f m\n", d->subtree_com[3 * ix.torso_body],
              d->subtree_com[3 * ix.torso_body + 1], com_z, d->qpos[2]);
  EXPECT_NEAR(com_z, 0.955, 0.02 * 0.955);
  EXPECT_NEAR(lowestFootPoint(*m, ix, *d), 0.0, 1e-4);
  for (int s = 0; s < 2; ++s) {
    const double* p = d->site_xpos + 3 * ix.foot_site[s];
    EXPECT_NEAR(p[2], 0.0, 0.005);                        // sole centre just above the floor
    EXPECT_NEAR(p[1], s == control::digit::kLeft ? 0.131 : -0.131, 0.002);  // stance width 0.262 m
    const double* R = d->site_xmat + 9 * ix.foot_site[s];
    EXPECT_GT(R[0], 0.99);  // site x axis points forward (+x world)
    EXPECT_GT(R[8], 0.99);  // site z axis points up
  }
  EXPECT_FALSE(hasNonFootContact(ix, *d));
}

TEST_F(DigitModelTest, LoopsCloseAtTheStandingPose) {
  control::MjDataPtr d = digit_->makeStandingData();
  const double anchors = control::loopResidual(*digit_->model(), digit_->index(), *d);
  const double efc = equalityEfcResidual(*d);
  std::printf("[ digit    ] standing loop residual: anchors %.3g m, efc_pos %.3g m\n", anchors, efc);
  EXPECT_LT(anchors, 1e-4);
  EXPECT_LT(efc, 1e-4);
  // At qpos0 MuJoCo's connect anchors coincide by construction; the standing pose is what must close them.
  control::MjDataPtr d0 = digit_->makeData();
  EXPECT_LT(control::loopResidual(*digit_->model(), digit_->index(), *d0), 1e-9);
}

TEST_F(DigitModelTest, StandingPoseHonoursPlacementAndHeading) {
  const control::DigitIndex& ix = digit_->index();
  control::MjDataPtr d = digit_->makeData();
  control::setStandingPose(*digit_->model(), ix, d.get(), 1.5, -2.0, M_PI / 2);
  EXPECT_LT(control::loopResidual(*digit_->model(), ix, *d), 1e-4);
  EXPECT_NEAR(lowestFootPoint(*digit_->model(), ix, *d), 0.0, 1e-4);
  // Heading +y: the left foot is now on the -x side of the base.
  const double* left = d->site_xpos + 3 * ix.foot_site[control::digit::kLeft];
  EXPECT_NEAR(left[0], 1.5 - 0.131, 0.003);
  EXPECT_NEAR(left[1], -2.0, 0.01);
}

TEST_F(DigitModelTest, JointPdStandStaysUpAndLoopsStayClosed) {
  const StandResult r = runStand(*digit_, true, 2.0);
  std::printf("[ digit    ] PD stand 2 s: drop %.4f m, max tilt %.2f deg, max loop residual %.3g m (efc %.3g m), "
              "%.1f us/step\n", r.drop, r.max_tilt_deg, r.max_loop, r.max_efc, r.us_per_step);
  EXPECT_LT(r.drop, 0.08);
  EXPECT_LT(r.max_tilt_deg, 5.0);
  EXPECT_LT(r.max_loop, 1e-3);
  EXPECT_LT(r.max_efc, 1e-3);
  EXPECT_FALSE(r.non_foot_contact);
}

TEST_F(DigitModelTest, ZeroTorqueFalls) {
  // The same check with the motors off must fail: the knees fold and a non-foot geom reaches the floor.
  const StandResult r = runStand(*digit_, false, 2.0);
  std::printf("[ digit    ] zero torque 2 s: drop %.4f m, max tilt %.2f deg, max loop residual %.3g m\n", r.drop,
              r.max_tilt_deg, r.max_loop);
  EXPECT_TRUE(r.drop >= 0.08 || r.max_tilt_deg >= 5.0);
  EXPECT_GT(r.drop, 0.3);
  EXPECT_TRUE(r.non_foot_contact);
}

TEST(DigitModel, BadPathThrowsInputErrorNamingTheFile) {
  const std::string path = "/nonexistent/stride/digit.xml";
  try {
    control::loadDigitModel(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_FALSE(e.problem().empty());
  }
}

TEST(DigitModel, MissingElementNamesTheElement) {
  // A valid MJCF that is not Digit: the index must name the first missing element.
  const char* xml = "<mujoco><worldbody><body name='digit/torso'><freejoint name='digit/base'/>"
                    "<geom size='0.1'/></body></worldbody></mujoco>";
  char err[512] = "";
  const std::string path = testing::TempDir() + "not_digit.xml";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(xml, f);
  std::fclose(f);
  ASSERT_NE(control::MjModelPtr(mj_loadXML(path.c_str(), nullptr, err, sizeof err)), nullptr)
      << err;  // loads in MuJoCo
  try {
    control::loadDigitModel(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find("actuators"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(DigitModel, DefaultPathHonoursStrideAssets) {
  const char* old = std::getenv("STRIDE_ASSETS");
  const std::string saved = old ? old : "";
  ::setenv("STRIDE_ASSETS", "/some/assets", 1);
  EXPECT_EQ(control::defaultDigitModelPath(), "/some/assets/digit/digit.xml");
  ::unsetenv("STRIDE_ASSETS");
  EXPECT_EQ(control::defaultDigitModelPath(), std::string(STRIDE_SOURCE_DIR) + "/assets/digit/digit.xml");
  if (old) ::setenv("STRIDE_ASSETS", saved.c_str(), 1);
}
