<?xml version="1.0"?>
<!-- Test data: a base joint of type continuous (limit-free) and a limited elbow. -->
<robot name="two_link_continuous">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.1 0.02 0.25" rpy="0.1 0 0.2"/>
      <mass value="2.0"/>
      <inertia ixx="0.03" ixy="0.001" ixz="-0.002" iyy="0.04" iyz="0.0015" izz="0.02"/>
    </inertial>
  </link>
  <link name="fore">
    <inertial>
      <origin xyz="0.2 0 0.01" rpy="0 0.3 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.015"/>
    </inertial>
  </link>
  <joint name="spin" type="continuous">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.1 0 0.5" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="30" velocity="3"/>
  </joint>
</robot>
