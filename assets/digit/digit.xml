<!--
  Digit (Agility Robotics, v3) for the stride project: a primitive-geometry MuJoCo model (MuJoCo 2.2.2).
  Written for this project; the physical numbers (body frames, inertias, joint axes and ranges, rotor armature,
  joint damping/friction, loop anchors, gears and motor torque limits) are those of Agility's digit-v3 model as
  published by osudrl/roadrunner (MIT), commit 55a092eb326f18606d61ed69c6120ae78bb9596d,
  sim/digit_sim/digit-v3-fast.xml. See assets/digit/README.md for the source of every group of numbers.

  Naming: every robot element is called "digit/<side>_<part>" (bodies, joints, actuators share names);
  everything of the robot sits under the one top-level body "digit/torso". The floor and the light are
  the only other elements, so a renderer can drop them and build its own scene around the robot.
  Angles in degrees, euler sequence xyz (rotating axes), as in the source file.
  Closed loops: per leg an achilles rod (hip pitch -> heel spring) and two toe rods (toe A/B motor cranks ->
  toe roll) are bodies on ball joints, closed by 6 <connect> constraints. Leaf springs (shin, heel) are stiff
  hinge springs. qpos layout (61): free base (x y z qw qx qy qz), then the left leg, left arm, right leg, right
  arm in body order; the "stand" keyframe is a standing pose with the feet resting on z = 0.
-->
<mujoco model="digit">
  <compiler angle="degree" eulerseq="xyz" autolimits="false"/>
  <!-- 2 kHz; solver settings of the source model. jacobian="sparse" (MuJoCo's "auto" picks dense below nv = 60;
       this model has nv = 54): the same constraint solution to round-off, faster (assets/digit/README.md). -->
  <!-- The sensor stage is off: stride's controller reads the state (qpos, qvel), not the IMU, and skipping the
       accelerometer's post-constraint pass saves ~4 % of a step; the IMU stays declared (clear the flag to use it). -->
  <option timestep="0.0005" gravity="0 0 -9.80665" solver="Newton" iterations="50" jacobian="sparse">
    <flag sensor="disable"/>
  </option>

  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <asset>
    <texture name="floor" type="2d" builtin="checker" width="512" height="512" rgb1="0.2 0.2 0.2" rgb2="0.3 0.3 0.3"/>
    <material name="floor" texture="floor" texrepeat="1 1" texuniform="true"/>
    <material name="digit/shell" rgba="0.55 0.57 0.60 1"/>
    <material name="digit/joint" rgba="0.25 0.26 0.28 1"/>
    <material name="digit/rod" rgba="0.80 0.80 0.82 1"/>
    <material name="digit/sole" rgba="0.10 0.10 0.10 1"/>
  </asset>

  <default>
    <default class="digit">
      <joint limited="true" solreflimit="0.001 1"/>
      <!-- By default a robot geom is visual only (group 1, no contacts). -->
      <geom contype="0" conaffinity="0" group="1" material="digit/joint"/>
      <site group="4" size="0.005" rgba="0.8 0.2 0.1 1"/>
      <motor ctrllimited="true"/>
      <!-- Loop closures: stiff (solref 1 ms) as in the source model. -->
      <equality solref="0.001 1.1" solimp="0.9 0.95 0.001 0.1 2"/>

      <!-- Geoms that touch the floor (and only the floor: conaffinity 0, so no self-collision). -->
      <default class="digit-collision">
        <geom contype="1" conaffinity="0" group="2" condim="3" friction="0.7 0.01 0.005" solref="0.005 1" material="digit/shell"/>
        <default class="digit-foot">
          <geom type="box" size="0.04 0.1175 0.0115" material="digit/sole"/>
        </default>
      </default>
      <default class="digit-visual">
        <geom material="digit/joint"/>
      </default>

      <!-- Actuated joints: rotor armature (reflected through the gear), damping, friction loss, and the motor
           (gear, motor-side torque limit = ctrlrange in Nm, user = no-load motor rpm). -->
      <default class="digit-drive-hip-roll">
        <joint armature="0.173823936" damping="1" frictionloss="1"/>
        <motor gear="80" ctrlrange="-1.4125 1.4125" user="3500"/>
      </default>
      <default class="digit-drive-hip-yaw">
        <joint armature="0.067899975" damping="1" frictionloss="1"/>
        <motor gear="50" ctrlrange="-1.5835307242068533 1.5835307242068533" user="3500"/>
      </default>
      <default class="digit-drive-hip-pitch-knee">
        <joint armature="0.1204731904" damping="1" frictionloss="0.5"/>
        <motor gear="16" user="1300"/>
      </default>
      <default class="digit-drive-toe">
        <joint armature="0.036089475" damping="1" frictionloss="1"/>
        <motor gear="50" ctrlrange="-0.8395188473154137 0.8395188473154137" user="5500"/>
      </default>
      <default class="digit-drive-arm">
        <joint armature="0.173823936" damping="2" frictionloss="2"/>
        <motor gear="80" ctrlrange="-1.4125 1.4125" user="3500"/>
      </default>
      <default class="digit-drive-arm-yaw">
        <joint armature="0.067899975" damping="2" frictionloss="2"/>
        <motor gear="50" ctrlrange="-1.5835307242068533 1.5835307242068533" user="3500"/>
      </default>

      <!-- Unactuated joints. -->
      <default class="digit-passive">
        <joint damping="0.1"/>
      </default>
      <default class="digit-spring">
        <joint damping="0" springref="0"/>
      </default>
      <default class="digit-rod">
        <joint type="ball" limited="false" damping="0.01"/>
        <geom type="capsule" size="0.007" material="digit/rod"/>
      </default>
    </default>
  </default>

  <worldbody>
    <light name="light" directional="true" pos="0 0 4" dir="0.3 0.2 -1" diffuse="0.8 0.8 0.8" specular="0.1 0.1 0.1"/>
    <geom name="floor" type="plane" size="20 20 0.05" material="floor" contype="1" conaffinity="1" condim="3"
          friction="0.7 0.01 0.005" solref="0.005 1"/>

    <body name="digit/torso" pos="0 0 1.01" childclass="digit">
      <freejoint name="digit/base"/>
      <inertial pos="0.001636612541 0.0002001180789 0.2593064529" mass="15.028392"
                fullinertia="0.3759052548 0.3441935 0.09873232746 -8.776732849e-05 0.008498611229 6.621611757e-05"/>
      <geom name="digit/torso" class="digit-collision" type="box" size="0.0975 0.087 0.245" pos="0.008 0 0.21"/>
      <geom name="digit/head" class="digit-collision" type="cylinder" size="0.05 0.0325" pos="0.02 0 0.49"/>
      <!-- base: the torso frame at the hip level; imu: the IMU frame of the real robot (x up, z backward). -->
      <site name="digit/base" pos="0 0 0"/>
      <site name="digit/imu" pos="0 0 0" euler="0 -90 0"/>
      <camera name="digit/track" mode="trackcom" pos="0 -3 0.5" xyaxes="1 0 0 0 0.2 1"/>
    <!-- left leg: hip roll -> hip yaw -> hip pitch (thigh) -> knee -> shin (leaf spring) -> tarsus -> toe pitch -> toe roll -->
    <body name="digit/left_hip_roll" pos="-0.001 0.091 0" euler="21.49994484 -90 0">
      <inertial pos="-0.001967 0.000244 0.031435" mass="0.915088" fullinertia="0.001017 0.001148 0.000766 -3e-06 1.3e-05 -4e-06"/>
      <joint name="digit/left_hip_roll" class="digit-drive-hip-roll" range="-60 60"/>
      <geom class="digit-visual" type="capsule" size="0.045" fromto="0 0 0 -0.0505 0 0.044"/>
      <body name="digit/left_hip_yaw" pos="-0.0505 0 0.044" euler="0 -90 0">
        <inertial pos="1e-05 -0.001945 0.042033" mass="0.818753" fullinertia="0.001627 0.001929 0.00077 -1e-06 2e-06 5.3e-05"/>
        <joint name="digit/left_hip_yaw" class="digit-drive-hip-yaw" range="-40 40"/>
        <geom class="digit-visual" type="capsule" size="0.045" fromto="0 0 0 0 0.004 0.068"/>
        <body name="digit/left_hip_pitch" pos="0 0.004 0.068" euler="90 0 134.9999776">
          <inertial pos="0.060537 0.000521 -0.038857" mass="6.244279" fullinertia="0.011533 0.033345 0.033958 -0.000171 0.000148 0.000178"/>
          <joint name="digit/left_hip_pitch" class="digit-drive-hip-pitch-knee" axis="0 0 -1" range="-60 90"/>
          <geom name="digit/left_thigh" class="digit-collision" type="box" size="0.06 0.05 0.072" pos="0.06 0 -0.04"/>
          <geom class="digit-collision" type="cylinder" size="0.05 0.072" pos="0 0 -0.04"/>
          <geom class="digit-collision" type="cylinder" size="0.05 0.072" pos="0.12 0 -0.04"/>
          <body name="digit/left_achilles_rod" pos="0 0 0.046" euler="4.089984946 0.05002908482 -82.27004088">
            <inertial pos="0.2506 0 0" mass="0.178148" fullinertia="3e-06 0.004501 0.004501 0 0 0"/>
            <joint name="digit/left_achilles_rod" class="digit-rod"/>
            <geom class="digit-rod" fromto="0 0 0 0.5012 0 0"/>
          </body>
          <body name="digit/left_knee" pos="0.12 0 0.0045" euler="0 0 -90">
            <inertial pos="0.045641 0.042154 0.001657" mass="1.227077" fullinertia="0.002643 0.005098 0.007019 -0.001832 6.6e-05 4.5e-05"/>
            <joint name="digit/left_knee" class="digit-drive-hip-pitch-knee" range="-80 58.4"/>
            <geom class="digit-visual" type="capsule" size="0.035" fromto="0 0 0 0.060677 0.047406 0"/>
            <body name="digit/left_shin" pos="0.060677 0.047406 0">
              <inertial pos="0.174265 0.010265 0.00107" mass="0.895793" fullinertia="0.001128 0.022492 0.022793 0.001098 0.000196 -3e-06"/>
              <joint name="digit/left_shin" class="digit-spring" stiffness="6000" limited="false"/>
              <geom name="digit/left_shin" class="digit-collision" type="capsule" size="0.03" fromto="0.0585 0 0 0.4015 0 0"/>
              <body name="digit/left_tarsus" pos="0.434759 0.02 0" euler="0 0 102.9999562">
                <inertial pos="0.100777 -0.029183 0.000678" mass="1.322865" fullinertia="0.000932 0.016409 0.016501 0.00061 0.000102 9e-06"/>
                <joint name="digit/left_tarsus" class="digit-passive" range="-50.3 71.6"/>
                <geom name="digit/left_tarsus" class="digit-collision" type="capsule" size="0.02" fromto="0.03 -0.03 0 0.39 -0.03 0"/>
                <body name="digit/left_heel_spring" pos="-0.01766 -0.029456 0.00104" euler="4.470028555 0.3199786449 155.799968">
                  <inertial pos="0.049086 0.004739 -4.5e-05" mass="0.230018" fullinertia="5.5e-05 0.00074 0.000701 1.5e-05 1e-06 0"/>
                  <joint name="digit/left_heel_spring" class="digit-spring" stiffness="4375" range="-6 6"/>
                  <geom class="digit-visual" type="capsule" size="0.012" fromto="0 0 0 0.113789 -0.011056 0"/>
                </body>
                <body name="digit/left_toe_a" pos="0.059 -0.034 -0.0276" euler="180 0 88.9599851">
                  <inertial pos="0.005161 1e-06 -0.002248" mass="0.139557" fullinertia="2.9e-05 5.8e-05 7.4e-05 0 -4e-06 0"/>
                  <joint name="digit/left_toe_a" class="digit-drive-toe" range="-46.2755 44.9815"/>
                  <geom class="digit-visual" type="capsule" size="0.012" fromto="0 0 0 0.057 0 -0.008"/>
                  <body name="digit/left_toe_a_rod" pos="0.057 0 -0.008" euler="0.3399877019 2.140028166 -88.44995297">
                    <inertial pos="0.171071 0 0" mass="0.090983" fullinertia="1e-06 0.001182 0.001182 0 0 0"/>
                    <joint name="digit/left_toe_a_rod" class="digit-rod"/>
                    <geom class="digit-rod" fromto="0 0 0 0.3401 0 0"/>
                  </body>
                </body>
                <body name="digit/left_toe_b" pos="0.111 -0.034 0.0276" euler="0 0 -88.9599851">
                  <inertial pos="0.005161 1e-06 -0.002248" mass="0.139557" fullinertia="2.9e-05 5.8e-05 7.4e-05 0 -4e-06 0"/>
                  <joint name="digit/left_toe_b" class="digit-drive-toe" range="-45.8918 45.5476"/>
                  <geom class="digit-visual" type="capsule" size="0.012" fromto="0 0 0 0.057 0 -0.008"/>
                  <body name="digit/left_toe_b_rod" pos="0.057 0 -0.008" euler="-0.220057762 -3.079997902 88.34004019">
                    <inertial pos="0.142991 0 0" mass="0.079507" fullinertia="1e-06 0.000768 0.000768 0 0 0"/>
                    <joint name="digit/left_toe_b_rod" class="digit-rod"/>
                    <geom class="digit-rod" fromto="0 0 0 0.2881 0 0"/>
                  </body>
                </body>
                <body name="digit/left_toe_pitch" pos="0.408 -0.04 0" euler="0 0 71.75004157">
                  <inertial pos="-0.000141 2e-06 3e-06" mass="0.043881" fullinertia="5e-06 8e-06 4e-06 0 0 0"/>
                  <joint name="digit/left_toe_pitch" class="digit-passive" range="-44 34"/>
                  <body name="digit/left_toe_roll" pos="0 0 0" euler="0 90 0">
                    <inertial pos="9e-06 -0.028084 -0.023204" mass="0.531283" fullinertia="0.00187 0.001616 0.000843 0 0 0.000566"/>
                    <joint name="digit/left_toe_roll" class="digit-passive" range="-37 33"/>
                    <geom name="digit/left_foot" class="digit-foot" pos="0 -0.0437 -0.0255" euler="-60.00002314 0 0"/>
                    <site name="digit/left_foot_mid" pos="0 -0.053659 -0.03125" xyaxes="0 -0.5 0.8660254 1 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <!-- left arm: shoulder roll -> shoulder pitch -> shoulder yaw (upper arm) -> elbow (forearm, hand) -->
    <body name="digit/left_shoulder_roll" pos="-0.001 0.12 0.4" euler="-9.999933098 -90 0">
      <inertial pos="-0.000819 -0.003158 0.023405" mass="0.535396" fullinertia="0.000704 0.00075 0.000298 1.4e-05 1.2e-05 3.5e-05"/>
      <joint name="digit/left_shoulder_roll" class="digit-drive-arm" range="-75 75"/>
      <geom class="digit-visual" type="capsule" size="0.035" fromto="0 0 0 -0.00317 -0.011055 0.0555"/>
      <body name="digit/left_shoulder_pitch" pos="-0.00317 -0.011055 0.0555" euler="89.99999034 -16.0000415 -44.99997193">
        <inertial pos="-4.2e-05 -0.061882 -0.073788" mass="1.440357" fullinertia="0.006761 0.002087 0.005778 -6e-06 -3e-06 -0.002046"/>
        <joint name="digit/left_shoulder_pitch" class="digit-drive-arm" axis="0 0 -1" range="-145 145"/>
        <geom name="digit/left_shoulder" class="digit-collision" type="cylinder" size="0.038" fromto="0 -0.023 -0.1 0 -0.163 -0.1"/>
        <body name="digit/left_shoulder_yaw" pos="0 -0.165 -0.1" euler="90 0 0">
          <inertial pos="-3e-05 0.001937 0.11407" mass="1.065387" fullinertia="0.006967 0.007003 0.000673 -1e-06 -1e-06 -1.5e-05"/>
          <joint name="digit/left_shoulder_yaw" class="digit-drive-arm-yaw" range="-100 100"/>
          <geom name="digit/left_upper_arm" class="digit-collision" type="cylinder" size="0.038" fromto="0 0 0.025058 0 0 0.160058"/>
          <geom class="digit-collision" type="cylinder" size="0.03" fromto="0 0.0435 0.185 0 -0.0365 0.185"/>
          <body name="digit/left_elbow" pos="0 -0.0385 0.185" euler="90 0 22.50004688">
            <inertial pos="0.107996 0.000521 -0.017765" mass="0.550582" fullinertia="0.000476 0.009564 0.009437 -2.9e-05 0.001403 9e-06"/>
            <joint name="digit/left_elbow" class="digit-drive-arm" range="-77.5 77.5"/>
            <geom name="digit/left_forearm" class="digit-collision" type="cylinder" size="0.013" fromto="0.03091989544 0.01565023263 0.006043820903 0.3370801046 0.004349767368 -0.0580438209"/>
            <geom name="digit/left_hand" class="digit-collision" type="sphere" size="0.015" pos="0.37937 0 -0.061912"/>
            <site name="digit/left_hand" pos="0.35 0 -0.05"/>
          </body>
        </body>
      </body>
    </body>
    <!-- right leg: hip roll -> hip yaw -> hip pitch (thigh) -> knee -> shin (leaf spring) -> tarsus -> toe pitch -> toe roll -->
    <body name="digit/right_hip_roll" pos="-0.001 -0.091 0" euler="-21.49994484 -90 0">
      <inertial pos="-0.001967 -0.000244 0.031435" mass="0.915088" fullinertia="0.001017 0.001148 0.000766 3e-06 1.3e-05 4e-06"/>
      <joint name="digit/right_hip_roll" class="digit-drive-hip-roll" range="-60 60"/>
      <geom class="digit-visual" type="capsule" size="0.045" fromto="0 0 0 -0.0505 0 0.044"/>
      <body name="digit/right_hip_yaw" pos="-0.0505 0 0.044" euler="0 -90 0">
        <inertial pos="1e-05 0.001945 0.042033" mass="0.818753" fullinertia="0.001627 0.001929 0.00077 1e-06 2e-06 -5.3e-05"/>
        <joint name="digit/right_hip_yaw" class="digit-drive-hip-yaw" range="-40 40"/>
        <geom class="digit-visual" type="capsule" size="0.045" fromto="0 0 0 0 -0.004 0.068"/>
        <body name="digit/right_hip_pitch" pos="0 -0.004 0.068" euler="-90 0 -134.9999776">
          <inertial pos="0.060537 -0.000521 -0.038857" mass="6.244279" fullinertia="0.011533 0.033345 0.033958 0.000171 0.000148 -0.000178"/>
          <joint name="digit/right_hip_pitch" class="digit-drive-hip-pitch-knee" axis="0 0 -1" range="-90 60"/>
          <geom name="digit/right_thigh" class="digit-collision" type="box" size="0.06 0.05 0.072" pos="0.06 0 -0.04"/>
          <geom class="digit-collision" type="cylinder" size="0.05 0.072" pos="0 0 -0.04"/>
          <geom class="digit-collision" type="cylinder" size="0.05 0.072" pos="0.12 0 -0.04"/>
          <body name="digit/right_achilles_rod" pos="0 0 0.046" euler="-4.089984946 0.05002908482 82.27004088">
            <inertial pos="0.2506 0 0" mass="0.178148" fullinertia="3e-06 0.004501 0.004501 0 0 0"/>
            <joint name="digit/right_achilles_rod" class="digit-rod"/>
            <geom class="digit-rod" fromto="0 0 0 0.5012 0 0"/>
          </body>
          <body name="digit/right_knee" pos="0.12 0 0.0045" euler="0 0 90">
            <inertial pos="0.045641 -0.042154 0.001657" mass="1.227077" fullinertia="0.002643 0.005098 0.007019 0.001832 6.6e-05 -4.5e-05"/>
            <joint name="digit/right_knee" class="digit-drive-hip-pitch-knee" range="-58.4 80"/>
            <geom class="digit-visual" type="capsule" size="0.035" fromto="0 0 0 0.060677 -0.047406 0"/>
            <body name="digit/right_shin" pos="0.060677 -0.047406 0">
              <inertial pos="0.174265 -0.010265 0.00107" mass="0.895793" fullinertia="0.001128 0.022492 0.022793 -0.001098 0.000196 3e-06"/>
              <joint name="digit/right_shin" class="digit-spring" stiffness="6000" limited="false"/>
              <geom name="digit/right_shin" class="digit-collision" type="capsule" size="0.03" fromto="0.0585 0 0 0.4015 0 0"/>
              <body name="digit/right_tarsus" pos="0.434759 -0.02 0" euler="0 0 -102.9999562">
                <inertial pos="0.100777 0.029183 0.000678" mass="1.322865" fullinertia="0.000932 0.016409 0.016501 -0.00061 0.000102 -9e-06"/>
                <joint name="digit/right_tarsus" class="digit-passive" range="-71.6 50.3"/>
                <geom name="digit/right_tarsus" class="digit-collision" type="capsule" size="0.02" fromto="0.03 0.03 0 0.39 0.03 0"/>
                <body name="digit/right_heel_spring" pos="-0.01766 0.029456 0.00104" euler="-4.470028555 0.3199786449 -155.799968">
                  <inertial pos="0.049086 -0.004739 -4.5e-05" mass="0.230018" fullinertia="5.5e-05 0.00074 0.000701 -1.5e-05 1e-06 0"/>
                  <joint name="digit/right_heel_spring" class="digit-spring" stiffness="4375" range="-6 6"/>
                  <geom class="digit-visual" type="capsule" size="0.012" fromto="0 0 0 0.113789 0.011056 0"/>
                </body>
                <body name="digit/right_toe_a" pos="0.059 0.034 -0.0276" euler="-180 0 -88.9599851">
                  <inertial pos="0.005161 -1e-06 -0.002248" mass="0.139557" fullinertia="2.9e-05 5.8e-05 7.4e-05 0 -4e-06 0"/>
                  <joint name="digit/right_toe_a" class="digit-drive-toe" range="-44.9815 46.2755"/>
                  <geom class="digit-visual" type="capsule" size="0.012" fromto="0 0 0 0.057 0 -0.008"/>
                  <body name="digit/right_toe_a_rod" pos="0.057 0 -0.008" euler="-0.3399877019 2.140028166 88.44995297">
                    <inertial pos="0.171071 0 0" mass="0.090983" fullinertia="1e-06 0.001182 0.001182 0 0 0"/>
                    <joint name="digit/right_toe_a_rod" class="digit-rod"/>
                    <geom class="digit-rod" fromto="0 0 0 0.3401 0 0"/>
                  </body>
                </body>
                <body name="digit/right_toe_b" pos="0.111 0.034 0.0276" euler="0 0 88.9599851">
                  <inertial pos="0.005161 -1e-06 -0.002248" mass="0.139557" fullinertia="2.9e-05 5.8e-05 7.4e-05 0 -4e-06 0"/>
                  <joint name="digit/right_toe_b" class="digit-drive-toe" range="-45.5476 45.8918"/>
                  <geom class="digit-visual" type="capsule" size="0.012" fromto="0 0 0 0.057 0 -0.008"/>
                  <body name="digit/right_toe_b_rod" pos="0.057 0 -0.008" euler="0.220057762 -3.079997902 -88.34004019">
                    <inertial pos="0.142991 0 0" mass="0.079507" fullinertia="1e-06 0.000768 0.000768 0 0 0"/>
                    <joint name="digit/right_toe_b_rod" class="digit-rod"/>
                    <geom class="digit-rod" fromto="0 0 0 0.2881 0 0"/>
                  </body>
                </body>
                <body name="digit/right_toe_pitch" pos="0.408 0.04 0" euler="0 0 -71.75004157">
                  <inertial pos="-0.000141 -2e-06 3e-06" mass="0.043881" fullinertia="5e-06 8e-06 4e-06 0 0 0"/>
                  <joint name="digit/right_toe_pitch" class="digit-passive" range="-34 44"/>
                  <body name="digit/right_toe_roll" pos="0 0 0" euler="0 90 0">
                    <inertial pos="9e-06 0.028084 -0.023204" mass="0.531283" fullinertia="0.00187 0.001616 0.000843 0 0 -0.000566"/>
                    <joint name="digit/right_toe_roll" class="digit-passive" range="-33 37"/>
                    <geom name="digit/right_foot" class="digit-foot" pos="0 0.0437 -0.0255" euler="60.00002314 0 0"/>
                    <site name="digit/right_foot_mid" pos="0 0.053659 -0.03125" xyaxes="0 0.5 0.8660254 -1 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <!-- right arm: shoulder roll -> shoulder pitch -> shoulder yaw (upper arm) -> elbow (forearm, hand) -->
    <body name="digit/right_shoulder_roll" pos="-0.001 -0.12 0.4" euler="9.999933098 -90 0">
      <inertial pos="-0.000819 0.003158 0.023405" mass="0.535396" fullinertia="0.000704 0.00075 0.000298 -1.4e-05 1.2e-05 -3.5e-05"/>
      <joint name="digit/right_shoulder_roll" class="digit-drive-arm" range="-75 75"/>
      <geom class="digit-visual" type="capsule" size="0.035" fromto="0 0 0 -0.00317 0.011055 0.0555"/>
      <body name="digit/right_shoulder_pitch" pos="-0.00317 0.011055 0.0555" euler="-89.99999034 -16.0000415 44.99997193">
        <inertial pos="-4.2e-05 0.061882 -0.073788" mass="1.440357" fullinertia="0.006761 0.002087 0.005778 6e-06 -3e-06 0.002046"/>
        <joint name="digit/right_shoulder_pitch" class="digit-drive-arm" axis="0 0 -1" range="-145 145"/>
        <geom name="digit/right_shoulder" class="digit-collision" type="cylinder" size="0.038" fromto="0 0.023 -0.1 0 0.163 -0.1"/>
        <body name="digit/right_shoulder_yaw" pos="0 0.165 -0.1" euler="-90 0 0">
          <inertial pos="-3e-05 -0.001937 0.11407" mass="1.065387" fullinertia="0.006967 0.007003 0.000673 1e-06 -1e-06 1.5e-05"/>
          <joint name="digit/right_shoulder_yaw" class="digit-drive-arm-yaw" range="-100 100"/>
          <geom name="digit/right_upper_arm" class="digit-collision" type="cylinder" size="0.038" fromto="0 0 0.025058 0 0 0.160058"/>
          <geom class="digit-collision" type="cylinder" size="0.03" fromto="0 -0.0435 0.185 0 0.0365 0.185"/>
          <body name="digit/right_elbow" pos="0 0.0385 0.185" euler="-90 0 -22.50004688">
            <inertial pos="0.107996 -0.000521 -0.017765" mass="0.550582" fullinertia="0.000476 0.009564 0.009437 2.9e-05 0.001403 -9e-06"/>
            <joint name="digit/right_elbow" class="digit-drive-arm" range="-77.5 77.5"/>
            <geom name="digit/right_forearm" class="digit-collision" type="cylinder" size="0.013" fromto="0.03091989544 -0.01565023263 0.006043820903 0.3370801046 -0.004349767368 -0.0580438209"/>
            <geom name="digit/right_hand" class="digit-collision" type="sphere" size="0.015" pos="0.37937 0 -0.061912"/>
            <site name="digit/right_hand" pos="0.35 0 -0.05"/>
          </body>
        </body>
      </body>
    </body>
    </body>
  </worldbody>

  <equality>
    <!-- anchor: point on body1 (in its frame); MuJoCo finds the matching point on the rod at qpos0. -->
    <connect name="digit/left_achilles" class="digit" body1="digit/left_heel_spring" body2="digit/left_achilles_rod" anchor="0.113789 -0.011056 0"/>
    <connect name="digit/left_toe_a" class="digit" body1="digit/left_toe_roll" body2="digit/left_toe_a_rod" anchor="0.0179 -0.009551 -0.054164"/>
    <connect name="digit/left_toe_b" class="digit" body1="digit/left_toe_roll" body2="digit/left_toe_b_rod" anchor="-0.0181 -0.009551 -0.054164"/>
    <connect name="digit/right_achilles" class="digit" body1="digit/right_heel_spring" body2="digit/right_achilles_rod" anchor="0.113789 0.011056 0"/>
    <connect name="digit/right_toe_a" class="digit" body1="digit/right_toe_roll" body2="digit/right_toe_a_rod" anchor="0.0179 0.009551 -0.054164"/>
    <connect name="digit/right_toe_b" class="digit" body1="digit/right_toe_roll" body2="digit/right_toe_b_rod" anchor="-0.0181 0.009551 -0.054164"/>
  </equality>

  <actuator>
    <!-- Order = the source model's: left leg, left arm, right leg, right arm. Joint torque = gear * ctrl. -->
    <motor name="digit/left_hip_roll" class="digit-drive-hip-roll" joint="digit/left_hip_roll"/>
    <motor name="digit/left_hip_yaw" class="digit-drive-hip-yaw" joint="digit/left_hip_yaw"/>
    <motor name="digit/left_hip_pitch" class="digit-drive-hip-pitch-knee" joint="digit/left_hip_pitch" ctrlrange="-13.557993638726353 13.557993638726353"/>
    <motor name="digit/left_knee" class="digit-drive-hip-pitch-knee" joint="digit/left_knee" ctrlrange="-14.457309387714753 14.457309387714753"/>
    <motor name="digit/left_toe_a" class="digit-drive-toe" joint="digit/left_toe_a"/>
    <motor name="digit/left_toe_b" class="digit-drive-toe" joint="digit/left_toe_b"/>
    <motor name="digit/left_shoulder_roll" class="digit-drive-arm" joint="digit/left_shoulder_roll"/>
    <motor name="digit/left_shoulder_pitch" class="digit-drive-arm" joint="digit/left_shoulder_pitch"/>
    <motor name="digit/left_shoulder_yaw" class="digit-drive-arm-yaw" joint="digit/left_shoulder_yaw"/>
    <motor name="digit/left_elbow" class="digit-drive-arm" joint="digit/left_elbow"/>
    <motor name="digit/right_hip_roll" class="digit-drive-hip-roll" joint="digit/right_hip_roll"/>
    <motor name="digit/right_hip_yaw" class="digit-drive-hip-yaw" joint="digit/right_hip_yaw"/>
    <motor name="digit/right_hip_pitch" class="digit-drive-hip-pitch-knee" joint="digit/right_hip_pitch" ctrlrange="-13.557993638726353 13.557993638726353"/>
    <motor name="digit/right_knee" class="digit-drive-hip-pitch-knee" joint="digit/right_knee" ctrlrange="-14.457309387714753 14.457309387714753"/>
    <motor name="digit/right_toe_a" class="digit-drive-toe" joint="digit/right_toe_a"/>
    <motor name="digit/right_toe_b" class="digit-drive-toe" joint="digit/right_toe_b"/>
    <motor name="digit/right_shoulder_roll" class="digit-drive-arm" joint="digit/right_shoulder_roll"/>
    <motor name="digit/right_shoulder_pitch" class="digit-drive-arm" joint="digit/right_shoulder_pitch"/>
    <motor name="digit/right_shoulder_yaw" class="digit-drive-arm-yaw" joint="digit/right_shoulder_yaw"/>
    <motor name="digit/right_elbow" class="digit-drive-arm" joint="digit/right_elbow"/>
  </actuator>

  <sensor>
    <gyro name="digit/imu_gyro" site="digit/imu" noise="0.00173" cutoff="34.9"/>
    <accelerometer name="digit/imu_accel" site="digit/imu" noise="0.0396" cutoff="157"/>
    <framequat name="digit/imu_quat" objtype="site" objname="digit/imu"/>
  </sensor>

  <keyframe>
    <key name="stand" qpos="0 0 0.999634 1 0 0 0
          0.333020155 -0.026617873 0.192369587 0.993409734 -0.00104126145 0.00182534311 0.114597921 0.228971047 0.00148527831 -0.231455693 0.000455857916 -0.0129734322 0.989327705 0.145524756 0.00173630859 0.00708678995 -0.0203852305 0.988035432 0.153876629 6.5976956e-05 0.0103905844 -0.00352778547 -0.0554992074
          -0.105542715 0.894852532 -0.00863756398 0.34478028
          -0.33302007 0.026619536 -0.19238219 0.993409659 0.00104481446 0.00182489637 -0.114598546 -0.228971188 -0.00148636971 0.231454977 -0.000453425792 0.014129994 0.989323654 -0.14552155 0.00180177609 -0.00767726135 0.0193767895 0.988041418 -0.153872399 1.26073837e-05 -0.0098711779 0.0023687421 0.0555559678
          0.105444698 -0.894890429 0.00885979401 -0.344723293"/>
  </keyframe>
</mujoco>
