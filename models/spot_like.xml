<!-- Spot-like quadruped with spherical feet: the model MuJoCo simulates.
     Must agree with spot_like.urdf (tests/test_robot_model.cpp proves it).
     Frames: x forward, y left, z up (REP-103). Units SI, angles in radians. -->
<mujoco model="spot_like">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <default class="robot">
      <joint damping="0.3" armature="0.02" frictionloss="0.1"/>
      <!-- Robot geoms (group 1) collide with the world only (contype 1, conaffinity 0). -->
      <geom group="1" contype="1" conaffinity="0" condim="3" friction="0.8 0.005 0.0001" rgba="0.95 0.75 0.1 1"/>
      <default class="foot">
        <!-- Round foot: sliding friction only, so it rolls freely and can slip. -->
        <geom type="sphere" size="0.04" condim="3" rgba="0.1 0.1 0.1 1"/>
      </default>
    </default>
  </default>
  <worldbody>
    <body name="trunk" pos="0 0 0.55" childclass="robot">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="17" diaginertia="0.3203 1.7601 1.9883"/>
      <geom name="trunk" type="box" size="0.55 0.22 0.09"/>
      <site name="imu" pos="0 0 0" size="0.01"/>
      <site name="radar" pos="0.56 0 0.05" size="0.015" rgba="1 0 0 1"/>
      <body name="FL_hip" pos="0.4 0.12 0">
        <joint name="FL_hip_x" axis="1 0 0" range="-0.785 0.785"/>
        <inertial pos="0 0.05 0" mass="1.2" diaginertia="0.0015 0.002 0.0015"/>
        <geom name="FL_hip" type="cylinder" size="0.05 0.04" pos="0 0.05 0" quat="0.7071068 0.7071068 0 0"/>
        <body name="FL_thigh" pos="0 0.1 0">
          <joint name="FL_hip_y" axis="0 1 0" range="-0.9 2.3"/>
          <inertial pos="0 0 -0.12" mass="1.6" diaginertia="0.016 0.016 0.0012"/>
          <geom name="FL_thigh" type="capsule" size="0.035" fromto="0 0 0 0 0 -0.34"/>
          <body name="FL_shank" pos="0 0 -0.34">
            <joint name="FL_knee" axis="0 1 0" range="-2.79 -0.25"/>
            <inertial pos="0 0 -0.15" mass="0.55" diaginertia="0.0062 0.0062 0.0003"/>
            <geom name="FL_shank" type="capsule" size="0.02" fromto="0 0 0 0 0 -0.3"/>
            <geom name="FL_foot" class="foot" pos="0 0 -0.34"/>
            <site name="FL_foot" pos="0 0 -0.34" size="0.01"/>
          </body>
        </body>
      </body>
      <body name="FR_hip" pos="0.4 -0.12 0">
        <joint name="FR_hip_x" axis="1 0 0" range="-0.785 0.785"/>
        <inertial pos="0 -0.05 0" mass="1.2" diaginertia="0.0015 0.002 0.0015"/>
        <geom name="FR_hip" type="cylinder" size="0.05 0.04" pos="0 -0.05 0" quat="0.7071068 0.7071068 0 0"/>
        <body name="FR_thigh" pos="0 -0.1 0">
          <joint name="FR_hip_y" axis="0 1 0" range="-0.9 2.3"/>
          <inertial pos="0 0 -0.12" mass="1.6" diaginertia="0.016 0.016 0.0012"/>
          <geom name="FR_thigh" type="capsule" size="0.035" fromto="0 0 0 0 0 -0.34"/>
          <body name="FR_shank" pos="0 0 -0.34">
            <joint name="FR_knee" axis="0 1 0" range="-2.79 -0.25"/>
            <inertial pos="0 0 -0.15" mass="0.55" diaginertia="0.0062 0.0062 0.0003"/>
            <geom name="FR_shank" type="capsule" size="0.02" fromto="0 0 0 0 0 -0.3"/>
            <geom name="FR_foot" class="foot" pos="0 0 -0.34"/>
            <site name="FR_foot" pos="0 0 -0.34" size="0.01"/>
          </body>
        </body>
      </body>
      <body name="HL_hip" pos="-0.4 0.12 0">
        <joint name="HL_hip_x" axis="1 0 0" range="-0.785 0.785"/>
        <inertial pos="0 0.05 0" mass="1.2" diaginertia="0.0015 0.002 0.0015"/>
        <geom name="HL_hip" type="cylinder" size="0.05 0.04" pos="0 0.05 0" quat="0.7071068 0.7071068 0 0"/>
        <body name="HL_thigh" pos="0 0.1 0">
          <joint name="HL_hip_y" axis="0 1 0" range="-0.9 2.3"/>
          <inertial pos="0 0 -0.12" mass="1.6" diaginertia="0.016 0.016 0.0012"/>
          <geom name="HL_thigh" type="capsule" size="0.035" fromto="0 0 0 0 0 -0.34"/>
          <body name="HL_shank" pos="0 0 -0.34">
            <joint name="HL_knee" axis="0 1 0" range="-2.79 -0.25"/>
            <inertial pos="0 0 -0.15" mass="0.55" diaginertia="0.0062 0.0062 0.0003"/>
            <geom name="HL_shank" type="capsule" size="0.02" fromto="0 0 0 0 0 -0.3"/>
            <geom name="HL_foot" class="foot" pos="0 0 -0.34"/>
            <site name="HL_foot" pos="0 0 -0.34" size="0.01"/>
          </body>
        </body>
      </body>
      <body name="HR_hip" pos="-0.4 -0.12 0">
        <joint name="HR_hip_x" axis="1 0 0" range="-0.785 0.785"/>
        <inertial pos="0 -0.05 0" mass="1.2" diaginertia="0.0015 0.002 0.0015"/>
        <geom name="HR_hip" type="cylinder" size="0.05 0.04" pos="0 -0.05 0" quat="0.7071068 0.7071068 0 0"/>
        <body name="HR_thigh" pos="0 -0.1 0">
          <joint name="HR_hip_y" axis="0 1 0" range="-0.9 2.3"/>
          <inertial pos="0 0 -0.12" mass="1.6" diaginertia="0.016 0.016 0.0012"/>
          <geom name="HR_thigh" type="capsule" size="0.035" fromto="0 0 0 0 0 -0.34"/>
          <body name="HR_shank" pos="0 0 -0.34">
            <joint name="HR_knee" axis="0 1 0" range="-2.79 -0.25"/>
            <inertial pos="0 0 -0.15" mass="0.55" diaginertia="0.0062 0.0062 0.0003"/>
            <geom name="HR_shank" type="capsule" size="0.02" fromto="0 0 0 0 0 -0.3"/>
            <geom name="HR_foot" class="foot" pos="0 0 -0.34"/>
            <site name="HR_foot" pos="0 0 -0.34" size="0.01"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <!-- Torque-limited joint motors (gear 1: ctrl is joint torque in N m). -->
  <actuator>
    <motor name="FL_hip_x" joint="FL_hip_x" gear="1" ctrllimited="true" ctrlrange="-80.0 80.0"/>
    <motor name="FL_hip_y" joint="FL_hip_y" gear="1" ctrllimited="true" ctrlrange="-80.0 80.0"/>
    <motor name="FL_knee" joint="FL_knee" gear="1" ctrllimited="true" ctrlrange="-120.0 120.0"/>
    <motor name="FR_hip_x" joint="FR_hip_x" gear="1" ctrllimited="true" ctrlrange="-80.0 80.0"/>
    <motor name="FR_hip_y" joint="FR_hip_y" gear="1" ctrllimited="true" ctrlrange="-80.0 80.0"/>
    <motor name="FR_knee" joint="FR_knee" gear="1" ctrllimited="true" ctrlrange="-120.0 120.0"/>
    <motor name="HL_hip_x" joint="HL_hip_x" gear="1" ctrllimited="true" ctrlrange="-80.0 80.0"/>
    <motor name="HL_hip_y" joint="HL_hip_y" gear="1" ctrllimited="true" ctrlrange="-80.0 80.0"/>
    <motor name="HL_knee" joint="HL_knee" gear="1" ctrllimited="true" ctrlrange="-120.0 120.0"/>
    <motor name="HR_hip_x" joint="HR_hip_x" gear="1" ctrllimited="true" ctrlrange="-80.0 80.0"/>
    <motor name="HR_hip_y" joint="HR_hip_y" gear="1" ctrllimited="true" ctrlrange="-80.0 80.0"/>
    <motor name="HR_knee" joint="HR_knee" gear="1" ctrllimited="true" ctrlrange="-120.0 120.0"/>
  </actuator>
</mujoco>
