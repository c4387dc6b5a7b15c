<?xml version="1.0"?>
<!-- Angle-snapping test data (tests/snap_angles.rs): robots/z1.urdf with two
     ROS-style right angles added, the arm mounted turned by pi about z
     (base_static_joint rpy 0 0 3.14159265359) and a tool frame whose z
     points along the gripper (gripperTip_joint rpy 0 1.570796325 0).
     robots/z1.urdf says where the rest comes from: -->
<!-- The Unitree Z1 arm with its gripper: the xacro expansion of Unitree's
     z1_description (z1.urdf.xacro with const.xacro), as stored in
     ripl-lab/z1_ros2, z1_description/urdf/z1.urdf (commit 61f82dce),
     a fork of idra-lab/z1_ros2. Joints, origins, axes, limits, dynamics
     and inertials exactly as there; visuals, collisions, Gazebo and
     ros2_control elements dropped. The gripper (jointGripper) is a branch
     off the path to gripperTip: lock it for the arm alone (the command
     line's lock option, jointGripper=0, with the tip gripperTip). -->
<robot name="z1">
  <link name="world"/>
  <joint name="base_static_joint" type="fixed">
    <origin rpy="0 0 3.14159265359" xyz="0 0 0"/>
    <parent link="world"/>
    <child link="link00"/>
  </joint>
  <link name="link00">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00334984 -0.00013615 0.02495843"/>
      <mass value="0.47247481"/>
      <inertia ixx="0.00037937" ixy="-3.5e-07" ixz="-1.037e-05" iyy="0.00041521" iyz="-9.9e-07" izz="0.00053066"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.0585"/>
    <parent link="link00"/>
    <child link="link01"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="1.0" friction="1.0"/>
    <limit effort="30.0" lower="-2.6179938779914944" upper="2.6179938779914944" velocity="3.1415"/>
  </joint>
  <link name="link01">
    <inertial>
      <origin rpy="0 0 0" xyz="2.47e-06 -0.00025198 0.02317169"/>
      <mass value="0.67332551"/>
      <inertia ixx="0.00128328" ixy="-6e-08" ixz="-4e-07" iyy="0.00071931" iyz="5e-07" izz="0.00083936"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.045"/>
    <parent link="link01"/>
    <child link="link02"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="2.0" friction="2.0"/>
    <limit effort="60.0" lower="-0.01" upper="2.9670597283903604" velocity="3.1415"/>
  </joint>
  <link name="link02">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.11012601 0.00240029 0.00158266"/>
      <mass value="1.19132258"/>
      <inertia ixx="0.00102138" ixy="0.00062358" ixz="5.13e-06" iyy="0.02429457" iyz="-2.1e-06" izz="0.02466114"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <origin rpy="0 0 0" xyz="-0.35 0 0"/>
    <parent link="link02"/>
    <child link="link03"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="1.0" friction="1.0"/>
    <limit effort="30.0" lower="-2.8797932657906435" upper="0.1" velocity="3.1415"/>
  </joint>
  <link name="link03">
    <inertial>
      <origin rpy="0 0 0" xyz="0.10609208 -0.00541815 0.03476383"/>
      <mass value="0.83940874"/>
      <inertia ixx="0.00108061" ixy="-8.669e-05" ixz="-0.00208102" iyy="0.00954238" iyz="-1.332e-05" izz="0.00886621"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <origin rpy="0 0 0" xyz="0.218 0 0.057"/>
    <parent link="link03"/>
    <child link="link04"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="1.0" friction="1.0"/>
    <limit effort="30.0" lower="-1.5184364492350666" upper="1.5184364492350666" velocity="3.1415"/>
  </joint>
  <link name="link04">
    <inertial>
      <origin rpy="0 0 0" xyz="0.04366681 0.00364738 -0.00170192"/>
      <mass value="0.56404563"/>
      <inertia ixx="0.00031576" ixy="8.13e-05" ixz="4.091e-05" iyy="0.00092996" iyz="-5.96e-06" izz="0.00097912"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <origin rpy="0 0 0" xyz="0.07 0.0 0.0"/>
    <parent link="link04"/>
    <child link="link05"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="1.0" friction="1.0"/>
    <limit effort="30.0" lower="-1.3439035240356338" upper="1.3439035240356338" velocity="3.1415"/>
  </joint>
  <link name="link05">
    <inertial>
      <origin rpy="0 0 0" xyz="0.03121533 0.0 0.00646316"/>
      <mass value="0.38938492"/>
      <inertia ixx="0.00017605" ixy="4e-07" ixz="5.689e-05" iyy="0.00055896" iyz="-1.3e-07" izz="0.0005386"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <origin rpy="0 0 0" xyz="0.0492 0.0 0.0"/>
    <parent link="link05"/>
    <child link="link06"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="1.0" friction="1.0"/>
    <limit effort="30.0" lower="-2.792526803190927" upper="2.792526803190927" velocity="3.1415"/>
  </joint>
  <link name="link06">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0241569 -0.00017355 -0.00143876"/>
      <mass value="0.28875807"/>
      <inertia ixx="0.00018328" ixy="1.22e-06" ixz="5.4e-07" iyy="0.0001475" iyz="8e-08" izz="0.0001468"/>
    </inertial>
  </link>
  <joint name="gripperStatorLink" type="fixed">
    <origin rpy="0 0 0" xyz="0.051 0.0 0.0"/>
    <parent link="link06"/>
    <child link="gripperStator"/>
  </joint>
  <link name="gripperStator">
    <inertial>
      <origin rpy="0 0 0" xyz="0.04764427 -0.00035819 -0.00249162"/>
      <mass value="0.52603655"/>
      <inertia ixx="0.00038683" ixy="-3.59e-06" ixz="7.662e-05" iyy="0.00068614" iyz="2.09e-06" izz="0.00066293"/>
    </inertial>
  </link>
  <joint name="jointGripper" type="revolute">
    <origin rpy="0 0 0" xyz="0.049 0.0 0"/>
    <parent link="gripperStator"/>
    <child link="gripperMover"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="1.0" friction="1.0"/>
    <limit effort="30.0" lower="-1.5707963267948966" upper="0.0" velocity="3.1415"/>
  </joint>
  <link name="gripperMover">
    <inertial>
      <origin rpy="0 0 0" xyz="0.01320633 0.00476708 0.00380534"/>
      <mass value="0.27621302"/>
      <inertia ixx="0.00017716" ixy="1.683e-05" ixz="-1.786e-05" iyy="0.00026787" iyz="2.62e-06" izz="0.00035728"/>
    </inertial>
  </link>
  <joint name="gripperTip_joint" type="fixed">
    <origin rpy="0 1.570796325 0" xyz="0.099 0.0 0.0"/>
    <parent link="gripperStator"/>
    <child link="gripperTip"/>
  </joint>
  <link name="gripperTip"/>
</robot>
