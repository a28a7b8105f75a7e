<?xml version="1.0"?>
<!--
  The example of CONTRIBUTING.md's "Add a robot" recipe: a toy eye-in-hand
  arm written from the recipe alone, as a contributor's file would be, so
  that the suite fails when the recipe goes stale. A base yaw, a shoulder
  and an elbow (links of 0.4 m and 0.35 m), a spherical wrist (three axes
  through one point), a camera 0.05 m beyond the flange along its z axis
  (docs/robots.md's conventions). Checked against KDL with the other arms
  (tests/robot/test_urdf_kdl.cpp) and servoed in closed loop
  (tests/data/recipes/toy_arm_point.ini, tests/experiment/test_recipes.cpp).
  Round numbers, SI units; the inertials are uniform cylinders and spheres
  of the visuals' sizes, for servo = dynamic.
-->
<robot name="toy_arm">
  <link name="base_link">
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.1" length="0.1"/></geometry></visual>
  </link>

  <joint name="base_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="100"/>
  </joint>
  <link name="turret">
    <visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.2"/></geometry></visual>
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.017" iyz="0" izz="0.0072"/>
    </inertial>
  </link>

  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="100"/>
  </joint>
  <link name="upper_arm">
    <visual><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></visual>
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.042" ixy="0" ixz="0" iyy="0.042" iyz="0" izz="0.00375"/>
    </inertial>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="60"/>
  </joint>
  <link name="forearm">
    <visual><origin xyz="0 0 0.175" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.35"/></geometry></visual>
    <inertial>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.021" ixy="0" ixz="0" iyy="0.021" iyz="0" izz="0.0016"/>
    </inertial>
  </link>

  <!-- The spherical wrist: roll, pitch, roll about axes through the forearm's end. -->
  <joint name="wrist_roll" type="revolute">
    <parent link="forearm"/>
    <child link="wrist1"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="3" effort="10"/>
  </joint>
  <link name="wrist1">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00032" ixy="0" ixz="0" iyy="0.00032" iyz="0" izz="0.00032"/>
    </inertial>
  </link>

  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist1"/>
    <child link="wrist2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="3" effort="10"/>
  </joint>
  <link name="wrist2">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.035"/></geometry></visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00025" ixy="0" ixz="0" iyy="0.00025" iyz="0" izz="0.00025"/>
    </inertial>
  </link>

  <joint name="wrist_yaw" type="revolute">
    <parent link="wrist2"/>
    <child link="wrist3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="3" effort="10"/>
  </joint>
  <link name="wrist3">
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.05"/></geometry></visual>
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00013" ixy="0" ixz="0" iyy="0.00013" iyz="0" izz="0.000135"/>
    </inertial>
  </link>

  <joint name="flange_joint" type="fixed">
    <parent link="wrist3"/>
    <child link="flange"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <link name="flange">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00002"/>
    </inertial>
  </link>

  <!-- The camera mount: the flange's axes, 0.05 m out along its z axis. -->
  <joint name="camera_joint" type="fixed">
    <parent link="flange"/>
    <child link="camera_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <link name="camera_link">
    <visual><origin xyz="0 0 -0.025" rpy="0 0 0"/><geometry><box size="0.06 0.04 0.05"/></geometry></visual>
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.000034" ixy="0" ixz="0" iyy="0.000051" iyz="0" izz="0.000043"/>
    </inertial>
  </link>
</robot>
