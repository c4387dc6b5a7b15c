<?xml version="1.0"?>
<!-- The Panda of robots/panda.toml (Franka's modified D-H kinematics,
     illustrative inertias) written as a ROS URDF: link frames the D-H
     frames (origin xyz = (a, -d sin alpha, d cos alpha), rpy = (alpha, 0, 0)),
     right angles as the decimals ROS files use (-1.570796327, 1.570796325,
     1.57079632679), the hand turned by -pi/4 (kept: not a right angle).
     Angle-snapping test data (tests/snap_angles.rs). -->
<robot name="panda">
  <link name="panda_link0"/>
  <link name="panda_link1"><inertial><origin rpy="0 0 0" xyz="0.0039 0.0021 -0.0476"/><mass value="4.97"/><inertia ixx="0.70337" ixy="-0.000139" ixz="0.006772" iyy="0.70661" iyz="0.019169" izz="0.009117"/></inertial></link>
  <link name="panda_link2"><inertial><origin rpy="0 0 0" xyz="-0.0031 -0.0287 0.0034"/><mass value="0.646"/><inertia ixx="0.007962" ixy="-0.003925" ixz="0.010254" iyy="0.02811" iyz="0.000704" izz="0.025995"/></inertial></link>
  <link name="panda_link3"><inertial><origin rpy="0 0 0" xyz="0.0275 0.0393 -0.0664"/><mass value="3.2286"/><inertia ixx="0.037242" ixy="-0.004761" ixz="-0.011396" iyy="0.036155" iyz="-0.012805" izz="0.01083"/></inertial></link>
  <link name="panda_link4"><inertial><origin rpy="0 0 0" xyz="-0.0532 0.1044 0.0275"/><mass value="3.5879"/><inertia ixx="0.025853" ixy="0.007796" ixz="-0.001332" iyy="0.019552" iyz="0.008641" izz="0.028323"/></inertial></link>
  <link name="panda_link5"><inertial><origin rpy="0 0 0" xyz="-0.0118 0.0425 -0.1097"/><mass value="1.2259"/><inertia ixx="0.035549" ixy="-0.002117" ixz="-0.004037" iyy="0.029474" iyz="0.000229" izz="0.008627"/></inertial></link>
  <link name="panda_link6"><inertial><origin rpy="0 0 0" xyz="0.0601 -0.0141 -0.0105"/><mass value="1.6666"/><inertia ixx="0.001964" ixy="0.000109" ixz="-0.001158" iyy="0.004354" iyz="0.000341" izz="0.005433"/></inertial></link>
  <link name="panda_link7"><inertial><origin rpy="0 0 0" xyz="0.0104 0.0043 0.0617"/><mass value="0.7355"/><inertia ixx="0.012516" ixy="-0.000428" ixz="-0.001196" iyy="0.010027" iyz="-0.000741" izz="0.004815"/></inertial></link>
  <link name="panda_link8"/>
  <link name="panda_hand"/>
  <joint name="panda_joint1" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.333"/>
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.175"/>
  </joint>
  <joint name="panda_joint2" type="revolute">
    <origin rpy="-1.570796327 0 0" xyz="0 0 0"/>
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-1.7628" upper="1.7628" velocity="2.175"/>
  </joint>
  <joint name="panda_joint3" type="revolute">
    <origin rpy="1.570796325 0 0" xyz="0 -0.316 0"/>
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.175"/>
  </joint>
  <joint name="panda_joint4" type="revolute">
    <origin rpy="1.57079632679 0 0" xyz="0.0825 0 0"/>
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-3.0718" upper="-0.0698" velocity="2.175"/>
  </joint>
  <joint name="panda_joint5" type="revolute">
    <origin rpy="-1.570796327 0 0" xyz="-0.0825 0.384 0"/>
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" lower="-2.8973" upper="2.8973" velocity="2.61"/>
  </joint>
  <joint name="panda_joint6" type="revolute">
    <origin rpy="1.57079632679 0 0" xyz="0 0 0"/>
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" lower="-0.0175" upper="3.7525" velocity="2.61"/>
  </joint>
  <joint name="panda_joint7" type="revolute">
    <origin rpy="1.570796325 0 0" xyz="0.088 0 0"/>
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" lower="-2.8973" upper="2.8973" velocity="2.61"/>
  </joint>
  <joint name="panda_joint8" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.107"/>
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
  </joint>
  <joint name="panda_hand_joint" type="fixed">
    <origin rpy="0 0 -0.785398163397" xyz="0 0 0"/>
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
  </joint>
</robot>
