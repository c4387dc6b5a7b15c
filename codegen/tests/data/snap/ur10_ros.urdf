<?xml version="1.0"?>
<!-- The UR10 as ROS's ur_description writes it (the layout of the
     ur10_robot.urdf that example-robot-data ships): joint origins, axes and
     cylinder inertias of that file, its right angles written as the ROS
     decimals 1.57079632679 and -3.14159265359, one element a line; meshes,
     Gazebo and transmissions dropped. Angle-snapping test data (tests/snap_angles.rs). -->
<robot name="ur10">
  <link name="world"/>
  <link name="base_link"><inertial><mass value="4.0"/><origin rpy="0 0 0" xyz="0.0 0.0 0.0"/><inertia ixx="0.0061063308908" ixy="0.0" ixz="0.0" iyy="0.0061063308908" iyz="0.0" izz="0.01125"/></inertial></link>
  <link name="shoulder_link"><inertial><mass value="7.778"/><origin rpy="0 0 0" xyz="0.0 0.0 0.0"/><inertia ixx="0.0314743125769" ixy="0.0" ixz="0.0" iyy="0.0314743125769" iyz="0.0" izz="0.021875625"/></inertial></link>
  <link name="upper_arm_link"><inertial><mass value="12.93"/><origin rpy="0 0 0" xyz="0.0 0.0 0.306"/><inertia ixx="0.421753803798" ixy="0.0" ixz="0.0" iyy="0.421753803798" iyz="0.0" izz="0.036365625"/></inertial></link>
  <link name="forearm_link"><inertial><mass value="3.87"/><origin rpy="0 0 0" xyz="0.0 0.0 0.28615"/><inertia ixx="0.111069694097" ixy="0.0" ixz="0.0" iyy="0.111069694097" iyz="0.0" izz="0.010884375"/></inertial></link>
  <link name="wrist_1_link"><inertial><mass value="1.96"/><origin rpy="0 0 0" xyz="0.0 0.0 0.0"/><inertia ixx="0.0051082479567" ixy="0.0" ixz="0.0" iyy="0.0051082479567" iyz="0.0" izz="0.0055125"/></inertial></link>
  <link name="wrist_2_link"><inertial><mass value="1.96"/><origin rpy="0 0 0" xyz="0.0 0.0 0.0"/><inertia ixx="0.0051082479567" ixy="0.0" ixz="0.0" iyy="0.0051082479567" iyz="0.0" izz="0.0055125"/></inertial></link>
  <link name="wrist_3_link"><inertial><mass value="0.202"/><origin rpy="0 0 0" xyz="0.0 0.0 0.0"/><inertia ixx="0.000526462289415" ixy="0.0" ixz="0.0" iyy="0.000526462289415" iyz="0.0" izz="0.000568125"/></inertial></link>
  <link name="ee_link"/>
  <link name="base"/>
  <link name="tool0"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="base_link"/><origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.0"/></joint>
  <joint name="shoulder_pan_joint" type="revolute"><parent link="base_link"/><child link="shoulder_link"/><origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.1273"/><axis xyz="0 0 1"/><limit effort="330.0" lower="-6.28318530718" upper="6.28318530718" velocity="2.16"/></joint>
  <joint name="shoulder_lift_joint" type="revolute"><parent link="shoulder_link"/><child link="upper_arm_link"/><origin rpy="0.0 1.57079632679 0.0" xyz="0.0 0.220941 0.0"/><axis xyz="0 1 0"/><limit effort="330.0" lower="-6.28318530718" upper="6.28318530718" velocity="2.16"/></joint>
  <joint name="elbow_joint" type="revolute"><parent link="upper_arm_link"/><child link="forearm_link"/><origin rpy="0.0 0.0 0.0" xyz="0.0 -0.1719 0.612"/><axis xyz="0 1 0"/><limit effort="150.0" lower="-3.14159265359" upper="3.14159265359" velocity="3.15"/></joint>
  <joint name="wrist_1_joint" type="revolute"><parent link="forearm_link"/><child link="wrist_1_link"/><origin rpy="0.0 1.57079632679 0.0" xyz="0.0 0.0 0.5723"/><axis xyz="0 1 0"/><limit effort="54.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.2"/></joint>
  <joint name="wrist_2_joint" type="revolute"><parent link="wrist_1_link"/><child link="wrist_2_link"/><origin rpy="0.0 0.0 0.0" xyz="0.0 0.1149 0.0"/><axis xyz="0 0 1"/><limit effort="54.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.2"/></joint>
  <joint name="wrist_3_joint" type="revolute"><parent link="wrist_2_link"/><child link="wrist_3_link"/><origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.1157"/><axis xyz="0 1 0"/><limit effort="54.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.2"/></joint>
  <joint name="ee_fixed_joint" type="fixed"><parent link="wrist_3_link"/><child link="ee_link"/><origin rpy="0.0 0.0 1.57079632679" xyz="0.0 0.0922 0.0"/></joint>
  <joint name="base_link-base_fixed_joint" type="fixed"><origin rpy="0 0 -3.14159265359" xyz="0 0 0"/><parent link="base_link"/><child link="base"/></joint>
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed"><origin rpy="-1.57079632679 0 0" xyz="0 0.0922 0"/><parent link="wrist_3_link"/><child link="tool0"/></joint>
</robot>
