<?xml version="1.0"?>
<!-- A small three-joint arm: a base yaw joint and two pitch joints, with a
     massless tool frame. Each link is a 0.5 m rod (mass 2 kg, 1 kg) with its
     centre of mass at its middle. -->
<robot name="arm">
  <link name="base_link"/>
  <link name="turret">
    <inertial><origin xyz="0 0 0.05"/><mass value="3.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="upper">
    <inertial><origin xyz="0.25 0 0"/><mass value="2.0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0417" iyz="0" izz="0.0417"/></inertial>
  </link>
  <link name="lower">
    <inertial><origin xyz="0.25 0 0"/><mass value="1.0"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0208" iyz="0" izz="0.0208"/></inertial>
  </link>
  <link name="tool0"/>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/><child link="turret"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="50" velocity="2"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 -1 0"/>
    <limit lower="-1.57" upper="1.57" effort="50" velocity="2"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 -1 0"/>
    <limit effort="20" velocity="3"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="lower"/><child link="tool0"/>
    <origin xyz="0.5 0 0"/>
  </joint>
</robot>
