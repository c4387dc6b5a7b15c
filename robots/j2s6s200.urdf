<?xml version="1.0"?>
<!-- Kinova JACO2 j2s6s200 (6 dof, spherical wrist, 2 fingers) without its
     fingers: Kinova's xacro expansion in Kinovarobotics/kinova-ros,
     kinova_description/urdf/j2s6s200_standalone_no_fingers.urdf (commit
     3c3a956b). Joints, origins (with their rounded 1.57079632679 and
     3.14159265359), axes, limits, dynamics and inertials exactly as there;
     visuals, collisions, transmissions and Gazebo elements dropped. The tip
     is j2s6s200_end_effector. -->
<robot name="j2s6s200">
  <link name="root"/>
  <link name="j2s6s200_link_base">
    <inertial>
      <mass value="0.46784"/>
      <origin rpy="0 0 0" xyz="0 0 0.1255"/>
      <inertia ixx="0.000951270861568" ixy="0" ixz="0" iyy="0.000951270861568" iyz="0" izz="0.000374272"/>
    </inertial>
  </link>
  <joint name="j2s6s200_joint_base" type="fixed">
    <parent link="root"/>
    <child link="j2s6s200_link_base"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <link name="j2s6s200_link_1">
    <inertial>
      <mass value="0.7477"/>
      <origin xyz="0 -0.002 -0.0605"/>
      <inertia ixx="0.00152031725204" ixy="0" ixz="0" iyy="0.00152031725204" iyz="0" izz="0.00059816"/>
    </inertial>
  </link>
  <joint name="j2s6s200_joint_1" type="continuous">
    <parent link="j2s6s200_link_base"/>
    <child link="j2s6s200_link_1"/>
    <axis xyz="0 0 1"/>
    <limit effort="30.5" lower="-6.28318530718" upper="6.28318530718" velocity="0.984365697"/>
    <origin rpy="0 3.14159265359 0" xyz="0 0 0.15675"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="j2s6s200_link_2">
    <inertial>
      <mass value="0.99"/>
      <origin xyz="0 -0.2065 -0.01"/>
      <inertia ixx="0.010502207991" ixy="0" ixz="0" iyy="0.000792" iyz="0" izz="0.010502207991"/>
    </inertial>
  </link>
  <joint name="j2s6s200_joint_2" type="revolute">
    <parent link="j2s6s200_link_1"/>
    <child link="j2s6s200_link_2"/>
    <axis xyz="0 0 1"/>
    <limit effort="30.5" lower="0.820304748437" upper="5.46288055874" velocity="0.984365697"/>
    <origin rpy="-1.57079632679 0 3.14159265359" xyz="0 0.0016 -0.11875"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="j2s6s200_link_3">
    <inertial>
      <mass value="0.6763"/>
      <origin xyz="0 0.081 -0.0086"/>
      <inertia ixx="0.00142022431908" ixy="0" ixz="0" iyy="0.000304335" iyz="0" izz="0.00142022431908"/>
    </inertial>
  </link>
  <joint name="j2s6s200_joint_3" type="revolute">
    <parent link="j2s6s200_link_2"/>
    <child link="j2s6s200_link_3"/>
    <axis xyz="0 0 1"/>
    <limit effort="30.5" lower="0.331612557879" upper="5.9515727493" velocity="0.984365697"/>
    <origin rpy="0 3.14159265359 0" xyz="0 -0.410 0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="j2s6s200_link_4">
    <inertial>
      <mass value="0.463"/>
      <origin xyz="0 0.0028848942 -0.0541932613"/>
      <inertia ixx="0.0004321316048" ixy="0" ixz="0" iyy="0.0004321316048" iyz="0" izz="9.26e-05"/>
    </inertial>
  </link>
  <joint name="j2s6s200_joint_4" type="continuous">
    <parent link="j2s6s200_link_3"/>
    <child link="j2s6s200_link_4"/>
    <axis xyz="0 0 1"/>
    <limit effort="6.8" lower="-6.28318530718" upper="6.28318530718" velocity="1.570796326"/>
    <origin rpy="-1.57079632679 0 3.14159265359" xyz="0 0.2073 -0.0114"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="j2s6s200_link_5">
    <inertial>
      <mass value="0.463"/>
      <origin xyz="0 0.0497208855 -0.0028562765"/>
      <inertia ixx="0.0004321316048" ixy="0" ixz="0" iyy="9.26e-05" iyz="0" izz="0.0004321316048"/>
    </inertial>
  </link>
  <joint name="j2s6s200_joint_5" type="revolute">
    <parent link="j2s6s200_link_4"/>
    <child link="j2s6s200_link_5"/>
    <axis xyz="0 0 1"/>
    <limit effort="6.8" lower="0.523598775598" upper="5.75958653158" velocity="1.570796326"/>
    <origin rpy="1.57079632679 0 3.14159265359" xyz="0 0 -0.10375"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="j2s6s200_link_6">
    <inertial>
      <mass value="0.78"/>
      <origin xyz="0 0 -0.06"/>
      <inertia ixx="0.000370498518" ixy="0" ixz="0" iyy="0.000370498518" iyz="0" izz="0.000624"/>
    </inertial>
  </link>
  <joint name="j2s6s200_joint_6" type="continuous">
    <parent link="j2s6s200_link_5"/>
    <child link="j2s6s200_link_6"/>
    <axis xyz="0 0 1"/>
    <limit effort="6.8" lower="-6.28318530718" upper="6.28318530718" velocity="1.570796326"/>
    <origin rpy="-1.57079632679 0 3.14159265359" xyz="0 0.10375 0"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="j2s6s200_end_effector"/>
  <joint name="j2s6s200_joint_end_effector" type="fixed">
    <parent link="j2s6s200_link_6"/>
    <child link="j2s6s200_end_effector"/>
    <origin rpy="3.14159265359 0 1.57079632679" xyz="0 0 -0.1600"/>
  </joint>
</robot>
