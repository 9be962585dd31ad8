<?xml version="1.0"?>
<!-- Spot-like quadruped with spherical feet: the model the estimator reads (through urdfdom).
     Must agree with spot_like.xml (tests/test_robot_model.cpp proves it).
     Frames: x forward, y left, z up (REP-103). Units SI, angles in radians. -->
<robot name="spot_like">
  <link name="trunk">
    <inertial><origin xyz="0 0 0"/><mass value="17"/><inertia ixx="0.3203" iyy="1.7601" izz="1.9883" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="1.1 0.44 0.18"/></geometry></visual>
  </link>
  <link name="imu"/>
  <joint name="imu_mount" type="fixed"><parent link="trunk"/><child link="imu"/><origin xyz="0 0 0"/></joint>
  <link name="radar"/>
  <joint name="radar_mount" type="fixed"><parent link="trunk"/><child link="radar"/><origin xyz="0.56 0 0.05"/></joint>
  <link name="FL_hip"><inertial><origin xyz="0 0.05 0"/><mass value="1.2"/><inertia ixx="0.0015" iyy="0.002" izz="0.0015" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="FL_hip_x" type="revolute"><parent link="trunk"/><child link="FL_hip"/><origin xyz="0.4 0.12 0"/><axis xyz="1 0 0"/><limit lower="-0.785" upper="0.785" effort="80.0" velocity="20.0"/></joint>
  <link name="FL_thigh"><inertial><origin xyz="0 0 -0.12"/><mass value="1.6"/><inertia ixx="0.016" iyy="0.016" izz="0.0012" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="FL_hip_y" type="revolute"><parent link="FL_hip"/><child link="FL_thigh"/><origin xyz="0 0.1 0"/><axis xyz="0 1 0"/><limit lower="-0.9" upper="2.3" effort="80.0" velocity="20.0"/></joint>
  <link name="FL_shank"><inertial><origin xyz="0 0 -0.15"/><mass value="0.55"/><inertia ixx="0.0062" iyy="0.0062" izz="0.0003" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.34"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="FL_knee" type="revolute"><parent link="FL_thigh"/><child link="FL_shank"/><origin xyz="0 0 -0.34"/><axis xyz="0 1 0"/><limit lower="-2.79" upper="-0.25" effort="120.0" velocity="20.0"/></joint>
  <link name="FL_foot"/>
  <joint name="FL_foot_fixed" type="fixed"><parent link="FL_shank"/><child link="FL_foot"/><origin xyz="0 0 -0.34"/></joint>
  <link name="FR_hip"><inertial><origin xyz="0 -0.05 0"/><mass value="1.2"/><inertia ixx="0.0015" iyy="0.002" izz="0.0015" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="FR_hip_x" type="revolute"><parent link="trunk"/><child link="FR_hip"/><origin xyz="0.4 -0.12 0"/><axis xyz="1 0 0"/><limit lower="-0.785" upper="0.785" effort="80.0" velocity="20.0"/></joint>
  <link name="FR_thigh"><inertial><origin xyz="0 0 -0.12"/><mass value="1.6"/><inertia ixx="0.016" iyy="0.016" izz="0.0012" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="FR_hip_y" type="revolute"><parent link="FR_hip"/><child link="FR_thigh"/><origin xyz="0 -0.1 0"/><axis xyz="0 1 0"/><limit lower="-0.9" upper="2.3" effort="80.0" velocity="20.0"/></joint>
  <link name="FR_shank"><inertial><origin xyz="0 0 -0.15"/><mass value="0.55"/><inertia ixx="0.0062" iyy="0.0062" izz="0.0003" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.34"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="FR_knee" type="revolute"><parent link="FR_thigh"/><child link="FR_shank"/><origin xyz="0 0 -0.34"/><axis xyz="0 1 0"/><limit lower="-2.79" upper="-0.25" effort="120.0" velocity="20.0"/></joint>
  <link name="FR_foot"/>
  <joint name="FR_foot_fixed" type="fixed"><parent link="FR_shank"/><child link="FR_foot"/><origin xyz="0 0 -0.34"/></joint>
  <link name="HL_hip"><inertial><origin xyz="0 0.05 0"/><mass value="1.2"/><inertia ixx="0.0015" iyy="0.002" izz="0.0015" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="HL_hip_x" type="revolute"><parent link="trunk"/><child link="HL_hip"/><origin xyz="-0.4 0.12 0"/><axis xyz="1 0 0"/><limit lower="-0.785" upper="0.785" effort="80.0" velocity="20.0"/></joint>
  <link name="HL_thigh"><inertial><origin xyz="0 0 -0.12"/><mass value="1.6"/><inertia ixx="0.016" iyy="0.016" izz="0.0012" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="HL_hip_y" type="revolute"><parent link="HL_hip"/><child link="HL_thigh"/><origin xyz="0 0.1 0"/><axis xyz="0 1 0"/><limit lower="-0.9" upper="2.3" effort="80.0" velocity="20.0"/></joint>
  <link name="HL_shank"><inertial><origin xyz="0 0 -0.15"/><mass value="0.55"/><inertia ixx="0.0062" iyy="0.0062" izz="0.0003" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.34"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="HL_knee" type="revolute"><parent link="HL_thigh"/><child link="HL_shank"/><origin xyz="0 0 -0.34"/><axis xyz="0 1 0"/><limit lower="-2.79" upper="-0.25" effort="120.0" velocity="20.0"/></joint>
  <link name="HL_foot"/>
  <joint name="HL_foot_fixed" type="fixed"><parent link="HL_shank"/><child link="HL_foot"/><origin xyz="0 0 -0.34"/></joint>
  <link name="HR_hip"><inertial><origin xyz="0 -0.05 0"/><mass value="1.2"/><inertia ixx="0.0015" iyy="0.002" izz="0.0015" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="HR_hip_x" type="revolute"><parent link="trunk"/><child link="HR_hip"/><origin xyz="-0.4 -0.12 0"/><axis xyz="1 0 0"/><limit lower="-0.785" upper="0.785" effort="80.0" velocity="20.0"/></joint>
  <link name="HR_thigh"><inertial><origin xyz="0 0 -0.12"/><mass value="1.6"/><inertia ixx="0.016" iyy="0.016" izz="0.0012" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="HR_hip_y" type="revolute"><parent link="HR_hip"/><child link="HR_thigh"/><origin xyz="0 -0.1 0"/><axis xyz="0 1 0"/><limit lower="-0.9" upper="2.3" effort="80.0" velocity="20.0"/></joint>
  <link name="HR_shank"><inertial><origin xyz="0 0 -0.15"/><mass value="0.55"/><inertia ixx="0.0062" iyy="0.0062" izz="0.0003" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.34"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="HR_knee" type="revolute"><parent link="HR_thigh"/><child link="HR_shank"/><origin xyz="0 0 -0.34"/><axis xyz="0 1 0"/><limit lower="-2.79" upper="-0.25" effort="120.0" velocity="20.0"/></joint>
  <link name="HR_foot"/>
  <joint name="HR_foot_fixed" type="fixed"><parent link="HR_shank"/><child link="HR_foot"/><origin xyz="0 0 -0.34"/></joint>
</robot>
