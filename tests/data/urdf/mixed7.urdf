<?xml version="1.0"?>
<!--
  A made-up 7-joint arm for tests/robot: what the four shipped arms do not
  have. A prismatic first joint along a tilted, non-unit axis; axes other
  than z, one negative; a continuous joint; fixed joints between moving ones
  and after the last one; general rpy origins; a branch off the chain; every
  visual geometry type; inertials on some links only.
-->
<robot name="mixed7">
  <link name="base_link">
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.3 0.3 0.04"/></geometry></visual>
  </link>

  <joint name="rail" type="prismatic">
    <parent link="base_link"/>
    <child link="carriage"/>
    <origin xyz="0.1 -0.05 0.04" rpy="0.1 -0.2 0.3"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-0.4" upper="0.6" velocity="0.5" effort="200"/>
  </joint>
  <link name="carriage">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.2 0.15 0.1"/></geometry></visual>
    <inertial>
      <origin xyz="0.01 0 0.02" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/>
    </inertial>
  </link>

  <joint name="shoulder_yaw" type="revolute">
    <parent link="carriage"/>
    <child link="turret"/>
    <origin xyz="0 0 0.08" rpy="0 0 0.7"/>
    <axis xyz="0 0 2"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="100"/>
  </joint>
  <link name="turret">
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.1"/></geometry></visual>
  </link>

  <!-- A fixed adapter plate between two moving joints. -->
  <joint name="adapter" type="fixed">
    <parent link="turret"/>
    <child link="adapter_plate"/>
    <origin xyz="0.02 0.01 0.1" rpy="1.2 0.1 -0.4"/>
  </joint>
  <link name="adapter_plate">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></visual>
    <inertial>
      <origin xyz="0 0.01 0" rpy="0.3 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0015"/>
    </inertial>
  </link>

  <joint name="shoulder_pitch" type="revolute">
    <parent link="adapter_plate"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.03" rpy="0 0.5 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2" upper="1.5" velocity="2" effort="100"/>
  </joint>
  <link name="upper_arm">
    <visual><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.04" length="0.4"/></geometry></visual>
  </link>

  <!-- A branch off the chain: not part of it. -->
  <joint name="cable_guide_joint" type="fixed">
    <parent link="upper_arm"/>
    <child link="cable_guide"/>
    <origin xyz="0.1 0 0.05" rpy="0 0 0"/>
  </joint>
  <link name="cable_guide">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.05 0.05 0.05"/></geometry></visual>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="1 1 0"/>
    <limit lower="-2.8" upper="2.8" velocity="2.5" effort="50"/>
  </joint>
  <link name="forearm">
    <visual><origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.035" length="0.3"/></geometry></visual>
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>

  <joint name="wrist_roll" type="continuous">
    <parent link="forearm"/>
    <child link="wrist1"/>
    <origin xyz="0.3 0 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit velocity="3" effort="10"/>
  </joint>
  <link name="wrist1">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://mixed7/wrist.stl" scale="0.001 0.001 0.001"/></geometry></visual>
  </link>

  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist1"/>
    <child link="wrist2"/>
    <origin xyz="0 0 0.05" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="3" effort="10"/>
  </joint>
  <link name="wrist2"/>

  <joint name="wrist_yaw" type="revolute">
    <parent link="wrist2"/>
    <child link="wrist3"/>
    <origin xyz="0 0.06 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0.2 -0.3 0.9"/>
    <limit lower="-3" upper="3" velocity="3" effort="10"/>
  </joint>
  <link name="wrist3"/>

  <joint name="flange_joint" type="fixed">
    <parent link="wrist3"/>
    <child link="flange"/>
    <origin xyz="0 0 0.04" rpy="0 0 0.25"/>
  </joint>
  <link name="flange">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>

  <joint name="camera_joint" type="fixed">
    <parent link="flange"/>
    <child link="camera_link"/>
    <origin xyz="0.01 -0.02 0.05" rpy="0.05 -0.1 1.5"/>
  </joint>
  <link name="camera_link">
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.05 0.04 0.04"/></geometry></visual>
  </link>
</robot>
