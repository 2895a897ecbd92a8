<?xml version="1.0"?>
<!-- A 2-link arm for the URDF importer tests: base (box), upper (cylinder), fore (mesh via
     package://), tip (sphere, mimics the elbow), tool (fixed). -->
<robot name="two_link_arm">
  <link name="base">
    <visual><geometry><box size="0.2 0.1 0.05"/></geometry></visual>
  </link>
  <link name="upper">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.3"/></geometry>
    </collision>
  </link>
  <link name="fore">
    <collision>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://hand/data/meshes/wedge.obj" scale="2 1 0.5"/></geometry>
    </collision>
  </link>
  <link name="tip">
    <visual><geometry><sphere radius="0.01"/></geometry></visual>
  </link>
  <link name="tool"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0.5 0 0"/>
    <axis xyz="0 0 2"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/>
    <child link="fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="tip_joint" type="revolute">
    <parent link="fore"/>
    <child link="tip"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="1.0" effort="1" velocity="1"/>
    <mimic joint="elbow" multiplier="0.5" offset="0.1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="tip"/>
    <child link="tool"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
</robot>
