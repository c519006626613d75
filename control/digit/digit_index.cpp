#include "control/digit/digit_index.h"

#include <cmath>
#include <cstring>

#include "planner/core/input_error.h"

namespace stride::control {
namespace digit {

namespace {
const char* const kMotorNames[kNumMotors] = {
    "digit/left_hip_roll",       "digit/left_hip_yaw",        "digit/left_hip_pitch",    "digit/left_knee",
    "digit/left_toe_a",          "digit/left_toe_b",          "digit/left_shoulder_roll", "digit/left_shoulder_pitch",
    "digit/left_shoulder_yaw",   "digit/left_elbow",          "digit/right_hip_roll",    "digit/right_hip_yaw",
    "digit/right_hip_pitch",     "digit/right_knee",          "digit/right_toe_a",       "digit/right_toe_b",
    "digit/right_shoulder_roll", "digit/right_shoulder_pitch", "digit/right_shoulder_yaw", "digit/right_elbow",
};
const char* const kSpringNames[kNumSprings] = {"digit/left_shin", "digit/left_heel_spring", "digit/right_shin",
                                               "digit/right_heel_spring"};
const char* const kPassiveNames[kNumPassive] = {"digit/left_tarsus",  "digit/left_toe_pitch",  "digit/left_toe_roll",
                                                "digit/right_tarsus", "digit/right_toe_pitch", "digit/right_toe_roll"};
const char* const kRodNames[kNumLoops] = {"digit/left_achilles_rod",  "digit/left_toe_a_rod",  "digit/left_toe_b_rod",
                                          "digit/right_achilles_rod", "digit/right_toe_a_rod", "digit/right_toe_b_rod"};
const char* const kLoopNames[kNumLoops] = {"digit/left_achilles",  "digit/left_toe_a",  "digit/left_toe_b",
                                           "digit/right_achilles", "digit/right_toe_a", "digit/right_toe_b"};
}  // namespace

const char* motorName(int motor) { return kMotorNames[motor]; }
const char* springName(int spring) { return kSpringNames[spring]; }
const char* passiveName(int passive) { return kPassiveNames[passive]; }
const char* rodName(int loop) { return kRodNames[loop]; }
const char* loopName(int loop) { return kLoopNames[loop]; }

}  // namespace digit

namespace {

const char* kindName(mjtObj type) {
  switch (type) {
    case mjOBJ_BODY: return "body";
    case mjOBJ_JOINT: return "joint";
    case mjOBJ_GEOM: return "geom";
    case mjOBJ_SITE: return "site";
    case mjOBJ_ACTUATOR: return "actuator";
    case mjOBJ_EQUALITY: return "equality";
    case mjOBJ_KEY: return "keyframe";
    default: return "element";
  }
}

struct Resolver {
  const mjModel& m;
  const std::string& source;

  [[noreturn]] void fail(mjtObj type, const char* name, const std::string& problem) const {
    throw InputError(source, std::string(kindName(type)) + " '" + name + "'", problem);
  }
  int id(mjtObj type, const char* name) const {
    const int i = mj_name2id(&m, type, name);
    if (i < 0) fail(type, name, "not found in the Digit model");
    return i;
  }
  JointAddress joint(const char* name, mjtJoint type) const {
    JointAddress a;
    a.joint = id(mjOBJ_JOINT, name);
    if (m.jnt_type[a.joint] != type)
      fail(mjOBJ_JOINT, name, type == mjJNT_BALL ? "is not a ball joint" : "is not a hinge joint");
    a.qpos = m.jnt_qposadr[a.joint];
    a.dof = m.jnt_dofadr[a.joint];
    return a;
  }
};

}  // namespace

DigitIndex resolveDigitIndex(const mjModel& m, const std::string& source) {
  using namespace digit;
  const Resolver r{m, source};
  DigitIndex x;

  x.torso_body = r.id(mjOBJ_BODY, "digit/torso");
  if (m.body_parentid[x.torso_body] != 0) r.fail(mjOBJ_BODY, "digit/torso", "is not a top-level body");
  x.base_joint = r.id(mjOBJ_JOINT, "digit/base");
  if (m.jnt_type[x.base_joint] != mjJNT_FREE || m.jnt_bodyid[x.base_joint] != x.torso_body)
    r.fail(mjOBJ_JOINT, "digit/base", "is not the free joint of body 'digit/torso'");
  x.base_qpos = m.jnt_qposadr[x.base_joint];
  x.base_dof = m.jnt_dofadr[x.base_joint];

  if (m.nu != kNumMotors)
    throw InputError(source, "actuators", "expected " + std::to_string(kNumMotors) + ", the model has " +
                                              std::to_string(m.nu));
  for (int k = 0; k < kNumMotors; ++k) {
    const char* name = motorName(k);
    x.actuator[k] = r.id(mjOBJ_ACTUATOR, name);
    if (x.actuator[k] != k) r.fail(mjOBJ_ACTUATOR, name, "is actuator " + std::to_string(x.actuator[k]) +
                                                            ", expected " + std::to_string(k) + " (motor order)");
    x.motor_joint[k] = r.joint(name, mjJNT_HINGE);
    const int a = x.actuator[k];
    if (m.actuator_trntype[a] != mjTRN_JOINT || m.actuator_trnid[2 * a] != x.motor_joint[k].joint)
      r.fail(mjOBJ_ACTUATOR, name, std::string("does not drive joint '") + name + "'");
    if (!m.actuator_ctrllimited[a]) r.fail(mjOBJ_ACTUATOR, name, "has no ctrlrange");
    x.gear[k] = m.actuator_gear[6 * a];
    x.ctrl_limit[k] = std::fmin(-m.actuator_ctrlrange[2 * a], m.actuator_ctrlrange[2 * a + 1]);
    x.torque_limit[k] = std::fabs(x.gear[k]) * x.ctrl_limit[k];
    const int j = x.motor_joint[k].joint;
    x.range_lo[k] = m.jnt_limited[j] ? m.jnt_range[2 * j] : -mjMAXVAL;
    x.range_hi[k] = m.jnt_limited[j] ? m.jnt_range[2 * j + 1] : mjMAXVAL;
  }
  for (int s = 0; s < kNumSprings; ++s) {
    x.spring[s] = r.joint(springName(s), mjJNT_HINGE);
    x.spring_stiffness[s] = m.jnt_stiffness[x.spring[s].joint];
    if (!(x.spring_stiffness[s] > 0)) r.fail(mjOBJ_JOINT, springName(s), "has no stiffness");
  }
  for (int p = 0; p < kNumPassive; ++p) x.passive[p] = r.joint(passiveName(p), mjJNT_HINGE);
  for (int l = 0; l < kNumLoops; ++l) {
    x.rod[l] = r.joint(rodName(l), mjJNT_BALL);
    x.loop[l] = r.id(mjOBJ_EQUALITY, loopName(l));
    if (m.eq_type[x.loop[l]] != mjEQ_CONNECT) r.fail(mjOBJ_EQUALITY, loopName(l), "is not a <connect>");
  }

  const char* const sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    const std::string p = std::string("digit/") + sides[s] + "_";
    x.foot_body[s] = r.id(mjOBJ_BODY, (p + "toe_roll").c_str());
    x.foot_geom[s] = r.id(mjOBJ_GEOM, (p + "foot").c_str());
    if (m.geom_bodyid[x.foot_geom[s]] != x.foot_body[s])
      r.fail(mjOBJ_GEOM, (p + "foot").c_str(), "is not on body '" + p + "toe_roll'");
    x.foot_site[s] = r.id(mjOBJ_SITE, (p + "foot_mid").c_str());
    x.hand_site[s] = r.id(mjOBJ_SITE, (p + "hand").c_str());
  }
  x.base_site = r.id(mjOBJ_SITE, "digit/base");
  x.imu_site = r.id(mjOBJ_SITE, "digit/imu");
  x.floor_geom = mj_name2id(&m, mjOBJ_GEOM, "floor");

  // MuJoCo stores geoms body by body in tree order, so the robot's geoms are one contiguous block.
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.body_rootid[m.geom_bodyid[g]] != x.torso_body) continue;
    if (x.robot_geom_begin < 0) x.robot_geom_begin = g;
    x.robot_geom_end = g + 1;
  }

  x.stand_key = r.id(mjOBJ_KEY, kStandKey);
  x.stand_qpos.assign(m.key_qpos + x.stand_key * m.nq, m.key_qpos + (x.stand_key + 1) * m.nq);
  return x;
}

void setStandingPose(const mjModel& m, const DigitIndex& index, mjData* d, double x, double y, double yaw) {
  mju_copy(d->qpos, index.stand_qpos.data(), m.nq);
  double* base = d->qpos + index.base_qpos;
  // Rotate the keyframe's base position and orientation about the world z axis, then translate.
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double bx = base[0], by = base[1];
  base[0] = x + c * bx - s * by;
  base[1] = y + s * bx + c * by;
  const double qyaw[4] = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  double q[4];
  mju_mulQuat(q, qyaw, base + 3);
  mju_normalize4(q);
  mju_copy4(base + 3, q);
  mju_zero(d->qvel, m.nv);
  mju_zero(d->qacc_warmstart, m.nv);
  if (m.nu) mju_zero(d->ctrl, m.nu);
  if (m.na) mju_zero(d->act, m.na);
  mju_zero(d->qfrc_applied, m.nv);
  mju_zero(d->xfrc_applied, 6 * m.nbody);
  mj_forward(&m, d);
}

double loopResidual(const mjModel& m, const DigitIndex& index, const mjData& d) {
  double worst = 0;
  for (int e : index.loop) {
    const double* data = m.eq_data + e * mjNEQDATA;  // connect: anchor in body1 frame, anchor in body2 frame
    const int b1 = m.eq_obj1id[e], b2 = m.eq_obj2id[e];
    double p1[3], p2[3];
    mju_rotVecMat(p1, data, d.xmat + 9 * b1);
    mju_addTo3(p1, d.xpos + 3 * b1);
    mju_rotVecMat(p2, data + 3, d.xmat + 9 * b2);
    mju_addTo3(p2, d.xpos + 3 * b2);
    worst = std::fmax(worst, mju_dist3(p1, p2));
  }
  return worst;
}

}  // namespace stride::control
