<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Universal Robots UR5e (6 DoF), no tool, with a wrist camera at the flange, for the sovs simulations.
  Written for this project from the published figures collected in data/universal_robots_ur5e.md: Universal
  Robots' DH parameters, masses and centres of mass, the e-Series limits; link inertias are assumptions (UR publishes
  none for the UR5e), see the .md file.
  Each body i is the DH frame i-1 turned by joint i about its z axis; the next body sits at (a_i, 0, d_i), turned by
  Rx(alpha_i), so that the chain is exactly the standard DH chain. Units: m, kg, kg·m², rad, N·m, s.
-->
<mujoco model="universal_robots_ur5e_sovs">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler">
    <flag contact="disable"/>
  </option>

  <custom>
    <!-- Translation x y z (m) of the study's scenes, which the paper gives in the Gen3's base frame, into this arm's
         workspace (see the .md, Choices). -->
    <numeric name="sovs_scene_placement" data="0 0.4 -0.6"/>
    <numeric name="sovs_posture_range_margin" data="0.1"/>
    <!-- The site of the camera optical frame. -->
    <text name="sovs_camera_site" data="camera_optical"/>
    <!-- The arm's name in the study's report. -->
    <text name="sovs_display_name" data="Universal Robots UR5e"/>
    <!-- Joint speed limits (rad/s), UR5e technical specifications: 180 deg/s on every joint. -->
    <numeric name="sovs_velocity_limit" data="3.1415927 3.1415927 3.1415927 3.1415927 3.1415927 3.1415927"/>
  </custom>

  <visual>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.45 0.45 0.45" specular="0.1 0.1 0.1"/>
  </visual>

  <default>
    <geom type="capsule" contype="0" conaffinity="0" group="1" rgba="0.7 0.75 0.8 1"/>
    <default class="size4">
      <!-- Assumed residual friction, viscous (N·m·s/rad) and Coulomb (N·m), see universal_robots_ur5e.md. -->
      <joint axis="0 0 1" range="-6.2831853 6.2831853" damping="0.3" frictionloss="0.9" armature="0"/>
    </default>
    <default class="size2">
      <joint axis="0 0 1" range="-6.2831853 6.2831853" damping="0.1" frictionloss="0.17" armature="0"/>
    </default>
  </default>

  <worldbody>
    <light name="sun" directional="true" pos="0.5 -0.5 3" dir="-0.2 0.3 -1" diffuse="0.5 0.5 0.5"/>
    <body name="base_link">
      <geom fromto="0 0 0 0 0 0.09" size="0.045"/>
      <body name="shoulder_link">
        <joint name="shoulder_pan_joint" class="size4"/>
        <!-- DH link 1: COM (0, -0.02561, 0.00193) m in frame 1, cylinder r 0.06 m, l 0.15 m along z1. -->
        <inertial pos="0 -0.00193 0.13689" quat="0.70710678 0.70710678 0 0" mass="3.761"
                  diaginertia="0.010437 0.010437 0.0067698"/>
        <geom fromto="0 0 0.09 0 0 0.1625" size="0.045"/>
        <body name="upper_arm_link" pos="0 0 0.1625" quat="0.70710678 0.70710678 0 0">
          <joint name="shoulder_lift_joint" class="size4"/>
          <!-- DH link 2: COM (0.2125, 0, 0.11336) m in frame 2, cylinder r 0.06 m, l 0.425 m along x2. -->
          <inertial pos="-0.2125 0 0.11336" mass="8.058" diaginertia="0.0145044 0.128542 0.128542"/>
          <geom fromto="0 0 0.13 -0.425 0 0.13" size="0.045"/>
          <body name="forearm_link" pos="-0.425 0 0">
            <joint name="elbow_joint" class="size4"/>
            <!-- DH link 3: COM (0.15, 0, 0.0265) m in frame 3, cylinder r 0.06 m, l 0.3922 m along x3. -->
            <inertial pos="-0.2422 0 0.0265" mass="2.846" diaginertia="0.0051228 0.039042 0.039042"/>
            <geom fromto="0 0 0.01 -0.3922 0 0.01" size="0.035"/>
            <body name="wrist_1_link" pos="-0.3922 0 0">
              <joint name="wrist_1_joint" class="size2"/>
              <!-- DH link 4: COM (0, -0.0018, 0.01634) m in frame 4, cylinder r 0.06 m, l 0.12 m along z4. -->
              <inertial pos="0 -0.01634 0.1315" quat="0.70710678 0.70710678 0 0" mass="1.37"
                        diaginertia="0.002877 0.002877 0.002466"/>
              <geom fromto="0 0 0 0 0 0.1333" size="0.035"/>
              <body name="wrist_2_link" pos="0 0 0.1333" quat="0.70710678 0.70710678 0 0">
                <joint name="wrist_2_joint" class="size2"/>
                <!-- DH link 5: COM (0, 0.0018, 0.01634) m in frame 5, cylinder r 0.06 m, l 0.12 m along z5. -->
                <inertial pos="0 0.01634 0.0979" quat="0.70710678 -0.70710678 0 0" mass="1.3"
                          diaginertia="0.00273 0.00273 0.00234"/>
                <geom fromto="0 0 0 0 0 0.0997" size="0.035"/>
                <body name="wrist_3_link" pos="0 0 0.0997" quat="0.70710678 -0.70710678 0 0">
                  <joint name="wrist_3_joint" class="size2"/>
                  <!-- DH link 6: COM (0, 0, -0.001159) m in frame 6, cylinder r 0.0375 m, l 0.0458 m along z6. -->
                  <inertial pos="0 0 0.098441" mass="0.365" diaginertia="0.000192124 0.000192124 0.000256641"/>
                  <geom fromto="0 0 0 0 0 0.0996" size="0.035"/>
                  <geom type="box" pos="0 -0.06 0.115" size="0.045 0.012 0.012" rgba="0.2 0.2 0.2 1"/>
                  <!-- Tool flange, DH frame 6: +z out of the flange. -->
                  <site name="flange" pos="0 0 0.0996" size="0.005"/>
                  <!-- Wrist camera optical frame, ViSP convention: 0.06 m off the flange axis along -y6 and
                       0.03 m out of the flange, looking along the tool axis (z), x along x6. -->
                  <site name="camera_optical" pos="0 -0.06 0.1296" size="0.005"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <keyframe>
    <!-- Home (0, -100, 110, -100, -90, 0 deg): elbow bent, wrist 2 at a right angle, every joint far from its range
         ends, the camera looking down in front of the base. -->
    <key name="home" qpos="0 -1.7453293 1.9198622 -1.7453293 -1.5707963 0"/>
  </keyframe>

  <actuator>
    <!-- Direct joint torques; ctrlrange = the e-Series maximum joint torques (N·m): size 4 (150), size 2 (28). -->
    <motor name="motor_1" joint="shoulder_pan_joint" ctrlrange="-150 150"/>
    <motor name="motor_2" joint="shoulder_lift_joint" ctrlrange="-150 150"/>
    <motor name="motor_3" joint="elbow_joint" ctrlrange="-150 150"/>
    <motor name="motor_4" joint="wrist_1_joint" ctrlrange="-28 28"/>
    <motor name="motor_5" joint="wrist_2_joint" ctrlrange="-28 28"/>
    <motor name="motor_6" joint="wrist_3_joint" ctrlrange="-28 28"/>
  </actuator>
</mujoco>
