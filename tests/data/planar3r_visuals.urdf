<?xml version="1.0"?>
<!-- The built-in planar 3R arm (Tinós & Terra's appendix: links 0.203 m, 0.85/0.85/0.625 kg as
     uniform rods, joints about z) as a URDF with visual shapes: a box at the base, a cylinder
     along each link, a sphere on the flange (a fixed link merged into the last one). The report
     tests draw it. -->
<robot name="planar3r_visuals">
  <link name="base">
    <visual><geometry><box size="0.08 0.08 0.02"/></geometry></visual>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0.1015 0 0"/>
      <mass value="0.85"/>
      <inertia ixx="1e-6" iyy="0.0029190" izz="0.0029190" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0.1015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.012" length="0.203"/></geometry>
    </visual>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.1015 0 0"/>
      <mass value="0.85"/>
      <inertia ixx="1e-6" iyy="0.0029190" izz="0.0029190" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0.1015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.012" length="0.203"/></geometry>
    </visual>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0.1015 0 0"/>
      <mass value="0.625"/>
      <inertia ixx="1e-6" iyy="0.0021463" izz="0.0021463" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0.1015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.012" length="0.203"/></geometry>
    </visual>
  </link>
  <link name="flange">
    <visual><geometry><sphere radius="0.02"/></geometry></visual>
    <visual><geometry><mesh filename="package://nowhere/gripper.stl"/></geometry></visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="20" velocity="3"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.203 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="20" velocity="3"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.203 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="20" velocity="3"/>
  </joint>
  <joint name="flange_mount" type="fixed">
    <parent link="link3"/><child link="flange"/>
    <origin xyz="0.203 0 0"/>
  </joint>
</robot>
