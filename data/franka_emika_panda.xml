<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  Franka Emika Panda (7 DoF), no hand, with a wrist camera at the flange, for the sovs simulations.
  Written for this project from the published figures collected in data/franka_emika_panda.md: Franka's
  kinematics (modified DH) and limits, the inertial parameters identified by Gaz et al. (RA-L 2019).
  Each body i is the modified-DH link frame i: placed at Rx(alpha_{i-1}) Tx(a_{i-1}) Tz(d_i) in its parent and
  turned by joint i about its z axis, so that the chain is exactly Franka's. Units: m, kg, kg·m², rad, N·m, s.
-->
<mujoco model="franka_emika_panda_sovs">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler">
    <flag contact="disable"/>
  </option>

  <custom>
    <!-- Placement of the study's scenes, which the paper gives in the Gen3's base frame, into this arm's workspace:
         Table II's (section IV) translated by x y z (m); Table I's (section III) turned by 180 deg about x, so that
         its camera looks down, then translated (x y z in m, rx ry rz in deg; see the .md, Choices). -->
    <numeric name="sovs_scene_placement" data="0 0.1 -0.2"/>
    <numeric name="sovs_scene_placement_section_iii" data="0.45 0.35 1.5 180 0 0"/>
    <numeric name="sovs_posture_range_margin" data="0.1"/>
    <!-- The site of the camera optical frame. -->
    <text name="sovs_camera_site" data="camera_optical"/>
    <!-- The arm's name in the study's report. -->
    <text name="sovs_display_name" data="Franka Emika Panda"/>
    <!-- Franka's joint limits (robot and interface specifications): speed (rad/s), acceleration (rad/s²), jerk
         (rad/s³), torque rate (N·m/s). -->
    <numeric name="sovs_velocity_limit" data="2.175 2.175 2.175 2.175 2.61 2.61 2.61"/>
    <numeric name="sovs_acceleration_limit" data="15 7.5 10 12.5 15 20 20"/>
    <numeric name="sovs_jerk_limit" data="7500 3750 5000 6250 7500 10000 10000"/>
    <numeric name="sovs_torque_rate_limit" data="1000 1000 1000 1000 1000 1000 1000"/>
  </custom>

  <visual>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.45 0.45 0.45" specular="0.1 0.1 0.1"/>
  </visual>

  <default>
    <geom type="capsule" contype="0" conaffinity="0" group="1" rgba="0.92 0.92 0.92 1"/>
    <!-- Coulomb friction (N·m): half the swing of the sigmoid friction identified by Gaz et al., see
         franka_emika_panda.md. -->
    <joint axis="0 0 1" damping="0" armature="0"/>
  </default>

  <worldbody>
    <light name="sun" directional="true" pos="0.5 -0.5 3" dir="-0.2 0.3 -1" diffuse="0.5 0.5 0.5"/>
    <body name="panda_link0">
      <geom fromto="0 0 0 0 0 0.2" size="0.06"/>
      <body name="panda_link1" pos="0 0 0.333">
        <joint name="panda_joint1" range="-2.8973 2.8973" frictionloss="0.273075"/>
        <inertial pos="3.875e-03 2.081e-03 0" mass="4.970684"
                  fullinertia="7.0337e-01 7.0661e-01 9.1170e-03 -1.3900e-04 6.7720e-03 1.9169e-02"/>
        <geom fromto="0 0 -0.13 0 0 0" size="0.06"/>
        <body name="panda_link2" quat="0.70710678 -0.70710678 0 0">
          <joint name="panda_joint2" range="-1.7628 1.7628" frictionloss="0.43612"/>
          <inertial pos="-3.141e-03 -2.872e-02 3.495e-03" mass="0.646926"
                    fullinertia="7.9620e-03 2.8110e-02 2.5995e-02 -3.9250e-03 1.0254e-02 7.0400e-04"/>
          <geom fromto="0 0 0 0 -0.19 0" size="0.06"/>
          <body name="panda_link3" pos="0 -0.316 0" quat="0.70710678 0.70710678 0 0">
            <joint name="panda_joint3" range="-2.8973 2.8973" frictionloss="0.32034"/>
            <inertial pos="2.7518e-02 3.9252e-02 -6.6502e-02" mass="3.228604"
                      fullinertia="3.7242e-02 3.6155e-02 1.0830e-02 -4.7610e-03 -1.1396e-02 -1.2805e-02"/>
            <geom fromto="0 0 -0.12 0.0825 0 0" size="0.055"/>
            <body name="panda_link4" pos="0.0825 0 0" quat="0.70710678 0.70710678 0 0">
              <joint name="panda_joint4" range="-3.0718 -0.0698" frictionloss="0.6397"/>
              <inertial pos="-5.317e-02 1.04419e-01 2.7454e-02" mass="3.587895"
                        fullinertia="2.5853e-02 1.9552e-02 2.8323e-02 7.7960e-03 -1.3320e-03 8.6410e-03"/>
              <geom fromto="0 0 0 -0.0825 0.12 0" size="0.055"/>
              <body name="panda_link5" pos="-0.0825 0.384 0" quat="0.70710678 -0.70710678 0 0">
                <joint name="panda_joint5" range="-2.8973 2.8973" frictionloss="0.41952"/>
                <inertial pos="-1.1953e-02 4.1065e-02 -3.8437e-02" mass="1.225946"
                          fullinertia="3.5549e-02 2.9474e-02 8.6270e-03 -2.1170e-03 -4.0370e-03 2.2900e-04"/>
                <geom fromto="0 0 -0.26 0 0 0" size="0.05"/>
                <body name="panda_link6" quat="0.70710678 0.70710678 0 0">
                  <joint name="panda_joint6" range="-0.0175 3.7525" frictionloss="0.151505"/>
                  <inertial pos="6.0149e-02 -1.4117e-02 -1.0517e-02" mass="1.666555"
                            fullinertia="1.9640e-03 4.3540e-03 5.4330e-03 1.0900e-04 -1.1580e-03 3.4100e-04"/>
                  <geom fromto="0 0 0 0.088 0 0" size="0.045"/>
                  <body name="panda_link7" pos="0.088 0 0" quat="0.70710678 0.70710678 0 0">
                    <joint name="panda_joint7" range="-2.8973 2.8973" frictionloss="0.282445"/>
                    <inertial pos="1.0517e-02 -4.252e-03 6.1597e-02" mass="7.35522e-01"
                              fullinertia="1.2516e-02 1.0027e-02 4.8150e-03 -4.2800e-04 -1.1960e-03 -7.4100e-04"/>
                    <geom fromto="0 0 0 0 0 0.107" size="0.045"/>
                    <geom type="box" pos="0 -0.06 0.12" size="0.045 0.012 0.012" rgba="0.2 0.2 0.2 1"/>
                    <!-- Flange, Franka's frame F: 0.107 m along z7, +z out of the flange. -->
                    <site name="flange" pos="0 0 0.107" size="0.005"/>
                    <!-- Wrist camera optical frame, ViSP convention: 0.06 m off the flange axis along -y and
                         0.03 m out of the flange, looking along the flange axis (z), x along the flange's x. -->
                    <site name="camera_optical" pos="0 -0.06 0.137" size="0.005"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <keyframe>
    <!-- libfranka's ready posture (0, -45, 0, -135, 0, 90, 45 deg): every joint away from its range ends, the flange
         looking down in front of the base. -->
    <key name="home" qpos="0 -0.78539816 0 -2.35619449 0 1.57079633 0.78539816"/>
  </keyframe>

  <actuator>
    <!-- Direct joint torques; ctrlrange = Franka's maximum joint torques (N·m). -->
    <motor name="motor_1" joint="panda_joint1" ctrlrange="-87 87"/>
    <motor name="motor_2" joint="panda_joint2" ctrlrange="-87 87"/>
    <motor name="motor_3" joint="panda_joint3" ctrlrange="-87 87"/>
    <motor name="motor_4" joint="panda_joint4" ctrlrange="-87 87"/>
    <motor name="motor_5" joint="panda_joint5" ctrlrange="-12 12"/>
    <motor name="motor_6" joint="panda_joint6" ctrlrange="-12 12"/>
    <motor name="motor_7" joint="panda_joint7" ctrlrange="-12 12"/>
  </actuator>
</mujoco>
