<?xml version="1.0"?>
<robot name="bad_base_mass">
  <link name="world"/>
  <joint name="root" type="floating">
    <parent link="world"/>
    <child link="base"/>
  </joint>
  <link name="base">
    <inertial><origin xyz="0 0 0"/><mass value="-2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="l1">
    <inertial><origin xyz="0 0 0.1"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
  </joint>
</robot>
