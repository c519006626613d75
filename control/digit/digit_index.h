#pragma once
// Name resolution for the project's Digit model (assets/digit/digit.xml): every index a whole-body controller
// needs, looked up by name once when the model is loaded, so control code never calls mj_name2id in a loop.
//
// The model's layout (assets/digit/README.md) follows Agility's digit-v3 model as published by osudrl/roadrunner
// (MIT, commit 55a092eb326f18606d61ed69c6120ae78bb9596d, sim/digit_sim/digit-v3-fast.xml; facts in
// assets/digit/README.md): a free-floating torso, per leg 6 motors (hip roll, yaw, pitch, knee,
// toe A, toe B), 2 leaf springs (shin, heel), 3 passive hinges (tarsus, toe pitch, toe roll) and 3 rods on ball
// joints closed by <connect> constraints (achilles rod, toe A rod, toe B rod); per arm 4 motors.
#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

namespace stride::control {
namespace digit {

/// Robot sides; arrays indexed by side hold the left entry first.
enum Side : int { kLeft = 0, kRight = 1 };

/// The 20 motors in actuator order (the order of <actuator> in digit.xml, which is the reference model's): left leg,
/// left arm, right leg, right arm. Motor k drives d->ctrl[k]; DigitIndex checks that the model agrees.
enum Motor : int {
  kLeftHipRoll = 0, kLeftHipYaw, kLeftHipPitch, kLeftKnee, kLeftToeA, kLeftToeB,
  kLeftShoulderRoll, kLeftShoulderPitch, kLeftShoulderYaw, kLeftElbow,
  kRightHipRoll, kRightHipYaw, kRightHipPitch, kRightKnee, kRightToeA, kRightToeB,
  kRightShoulderRoll, kRightShoulderPitch, kRightShoulderYaw, kRightElbow,
};
inline constexpr int kNumMotors = 20;
inline constexpr int kMotorsPerLeg =
    6;  ///< motor k of the left leg is kLeftHipRoll + k, of the right kRightHipRoll + k
inline constexpr int kMotorsPerArm = 4;

/// Leaf springs (stiff hinges): left shin, left heel, right shin, right heel.
enum Spring : int { kLeftShin = 0, kLeftHeel, kRightShin, kRightHeel };
inline constexpr int kNumSprings = 4;

/// Unsprung passive hinges: left tarsus, toe pitch, toe roll, then the right ones.
enum Passive : int { kLeftTarsus = 0, kLeftToePitch, kLeftToeRoll, kRightTarsus, kRightToePitch, kRightToeRoll };
inline constexpr int kNumPassive = 6;

/// Closed loops, one rod (ball joint) and one <connect> constraint each: left achilles, toe A, toe B, then right.
enum Loop : int { kLeftAchilles = 0, kLeftToeARod, kLeftToeBRod, kRightAchilles, kRightToeARod, kRightToeBRod };
inline constexpr int kNumLoops = 6;

/// Element names in digit.xml. Bodies, joints and actuators of one part share a name ("digit/left_knee").
const char* motorName(int motor);      ///< joint and actuator name, e.g. "digit/left_hip_roll"
const char* springName(int spring);    ///< joint name, e.g. "digit/left_shin"
const char* passiveName(int passive);  ///< joint name, e.g. "digit/left_tarsus"
const char* rodName(int loop);         ///< ball joint (and body) name, e.g. "digit/left_achilles_rod"
const char* loopName(int loop);        ///< <connect> name, e.g. "digit/left_achilles"
inline constexpr const char* kStandKey = "stand";  ///< keyframe with the standing pose (feet on z = 0)

}  // namespace digit

/// Addresses of one 1-DOF joint.
struct JointAddress {
  int joint = -1;  ///< joint id
  int qpos = -1;   ///< its mjData::qpos index
  int dof = -1;    ///< its mjData::qvel / qacc / qfrc index
};

/// Everything a whole-body controller indexes, resolved by name once (resolveDigitIndex).
struct DigitIndex {
  // --- floating base (free joint "digit/base" on body "digit/torso")
  int base_joint = -1;  ///< free joint id
  int base_qpos = -1;   ///< qpos[base_qpos .. +7): x y z (world) qw qx qy qz
  int base_dof = -1;    ///< qvel[base_dof .. +6): linear velocity (world frame), angular velocity (body frame)

  // --- the 20 motors, indexed by digit::Motor (= actuator order)
  std::array<int, digit::kNumMotors> actuator{};             ///< actuator id (equal to the motor index)
  std::array<JointAddress, digit::kNumMotors> motor_joint{};  ///< the hinge each motor drives
  /// Joint torque per unit ctrl (actuator_gear[0]): hip roll 80, hip yaw 50, hip pitch/knee 16, toe A/B 50,
  /// shoulder roll/pitch and elbow 80, shoulder yaw 50 (the reference model's gears).
  std::array<double, digit::kNumMotors> gear{};
  /// Motor-side torque limit in Nm, |ctrl| <= ctrl_limit (the symmetric ctrlrange of the reference model).
  std::array<double, digit::kNumMotors> ctrl_limit{};
  /// Joint-side torque limit in Nm, gear * ctrl_limit: hip roll 113.0, hip yaw 79.18, hip pitch 216.93,
  /// knee 231.32, toe A/B 41.98, shoulder roll/pitch and elbow 113.0, shoulder yaw 79.18. (The reference
  /// README notes Agility's low-level API allows 126.68 Nm for the gear-80 motors; the model keeps 113.)
  std::array<double, digit::kNumMotors> torque_limit{};
  std::array<double, digit::kNumMotors> range_lo{};  ///< joint position limits, rad
  std::array<double, digit::kNumMotors> range_hi{};

  // --- unactuated joints
  std::array<JointAddress, digit::kNumSprings> spring{};          ///< leaf springs, indexed by digit::Spring
  std::array<double, digit::kNumSprings> spring_stiffness{};      ///< Nm/rad: shin 6000, heel 4375 (springref 0)
  std::array<JointAddress, digit::kNumPassive> passive{};         ///< tarsus / toe pitch / toe roll, digit::Passive
  /// Rod ball joints, indexed by digit::Loop: qpos holds a quaternion (4 numbers), dof 3 angular velocities.
  std::array<JointAddress, digit::kNumLoops> rod{};

  // --- bodies, sites, geoms, constraints
  int torso_body = -1;                   ///< "digit/torso", the floating base; the robot's only top-level body
  std::array<int, 2> foot_body{};        ///< toe-roll bodies "digit/<side>_toe_roll" (carry the foot boxes)
  std::array<int, 2> foot_geom{};        ///< foot boxes "digit/<side>_foot" (0.235 x 0.080 x 0.023 m)
  std::array<int, 2> foot_site{};        ///< "digit/<side>_foot_mid": sole centre; x forward along the foot, z up
  std::array<int, 2> hand_site{};        ///< "digit/<side>_hand"
  int base_site = -1;                    ///< "digit/base": the torso frame (origin between the hip-roll joints)
  int imu_site = -1;                     ///< "digit/imu": the IMU frame (x up, z backward; gyro/accel sensors)
  int floor_geom = -1;                   ///< "floor" if the model has it, else -1
  std::array<int, digit::kNumLoops> loop{};  ///< <connect> equality ids, indexed by digit::Loop
  int robot_geom_begin = -1;             ///< geoms of the robot are [robot_geom_begin, robot_geom_end)
  int robot_geom_end = -1;

  // --- standing pose
  int stand_key = -1;               ///< keyframe id of "stand"
  std::vector<double> stand_qpos;   ///< its qpos (nq numbers): loops closed, feet resting on z = 0
};

/// Resolves every index by name. Throws InputError(source, "<kind> '<name>'", problem) if an element is missing
/// or has the wrong type, if the actuators are not in digit::Motor order, or if the keyframe is missing.
/// `source` names the model file in messages.
DigitIndex resolveDigitIndex(const mjModel& m, const std::string& source);

/// Puts the robot in the standing keyframe pose with its base origin at (x, y) and heading yaw (rad), feet on
/// the z = 0 floor, at rest (qvel = 0, ctrl = 0, act = 0, time unchanged), then runs mj_forward.
void setStandingPose(const mjModel& m, const DigitIndex& index, mjData* d, double x = 0, double y = 0,
                     double yaw = 0);

/// Largest distance in m between the two anchor points of the 6 loop <connect> constraints, from the body poses
/// in d (so mj_kinematics or mj_forward must have run). 0 when all loops are closed exactly.
double loopResidual(const mjModel& m, const DigitIndex& index, const mjData& d);

}  // namespace stride::control
