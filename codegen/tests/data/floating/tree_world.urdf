<?xml version="1.0"?>
<!-- A small floating tree for the floating-base tests: a base link with a
     fixed IMU (merged into the base body), two legs of two revolute joints
     (aligned and unaligned axes, rotated origins) and a prismatic slider.
     Loaded with the floating-base flag (kanegen) and with
     `buildModelFromUrdf(path, JointModelFreeFlyer())` (Pinocchio). -->
<robot name="floating_tree">
  <!-- The same tree with its floating base as a URDF `floating` joint from a world link. -->
  <link name="world"/>
  <joint name="root" type="floating">
    <parent link="world"/>
    <child link="base"/>
  </joint>
  <link name="base">
    <inertial>
      <origin xyz="0.02 -0.01 0.03" rpy="0.1 -0.2 0.3"/>
      <mass value="5.0"/>
      <inertia ixx="0.08" ixy="0.004" ixz="-0.002" iyy="0.12" iyz="0.003" izz="0.15"/>
    </inertial>
  </link>
  <link name="imu">
    <inertial>
      <origin xyz="0.01 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="imu_fixed" type="fixed">
    <parent link="base"/>
    <child link="imu"/>
    <origin xyz="0.1 0.05 0.02" rpy="0 0 0.5"/>
  </joint>
  <link name="thigh_a">
    <inertial>
      <origin xyz="0.0 0.0 -0.1" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0.0005" ixz="0.0" iyy="0.011" iyz="-0.0004" izz="0.002"/>
    </inertial>
  </link>
  <joint name="hip_a" type="revolute">
    <parent link="base"/>
    <child link="thigh_a"/>
    <origin xyz="0.2 0.1 -0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="30" velocity="10"/>
  </joint>
  <link name="shank_a">
    <inertial>
      <origin xyz="0.01 0.0 -0.12" rpy="0.2 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.005" ixy="0" ixz="0.0002" iyy="0.006" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="knee_a" type="revolute">
    <parent link="thigh_a"/>
    <child link="shank_a"/>
    <origin xyz="0.0 0.02 -0.22" rpy="0.3 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="10"/>
  </joint>
  <link name="thigh_b">
    <inertial>
      <origin xyz="0.0 0.01 -0.09" rpy="0 0.1 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.009" ixy="0" ixz="0.0003" iyy="0.01" iyz="0" izz="0.0025"/>
    </inertial>
  </link>
  <joint name="hip_b" type="revolute">
    <parent link="base"/>
    <child link="thigh_b"/>
    <origin xyz="-0.2 -0.1 -0.05" rpy="0.1 0.2 -0.4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="30" velocity="10"/>
  </joint>
  <link name="shank_b">
    <inertial>
      <origin xyz="0.0 -0.01 -0.1" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.004" ixy="0.0001" ixz="0" iyy="0.0045" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
  <joint name="knee_b" type="revolute">
    <parent link="thigh_b"/>
    <child link="shank_b"/>
    <origin xyz="0.01 0.0 -0.2" rpy="0 -0.3 0.2"/>
    <axis xyz="0.267261241912424 0.534522483824849 0.801783725737273"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="10"/>
  </joint>
  <link name="slider">
    <inertial>
      <origin xyz="0.0 0.0 0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0009" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="base"/>
    <child link="slider"/>
    <origin xyz="0.0 0.0 0.1" rpy="0 0.5 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="0.3" effort="100" velocity="1"/>
  </joint>
</robot>
