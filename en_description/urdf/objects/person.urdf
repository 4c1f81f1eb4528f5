<?xml version="1.0"?>
<!-- A standing person, 1.74 m tall, facing +x: legs, feet, torso, arms, neck and head made of
     primitives (the head and hands from sphere.obj, smoother than the renderer's spheres).
     Origin on the floor between the feet. Links whose visuals are white (the
     clothes) take the concept's colour; skin and shoes keep theirs. -->
<robot name="person">
  <material name="paint"><color rgba="1 1 1 1"/></material>
  <material name="skin"><color rgba="0.87 0.70 0.58 1"/></material>
  <material name="shoes"><color rgba="0.15 0.12 0.10 1"/></material>
  <!-- Clothes: legs, torso and arms; the body that carries mass and collision shapes. -->
  <link name="person">
    <inertial>
      <origin xyz="0 0 0.95"/>
      <mass value="70.0"/>
      <inertia ixx="12.0" ixy="0" ixz="0" iyy="12.0" iyz="0" izz="0.8"/>
    </inertial>
    <visual>
      <origin xyz="0 0.10 0.47"/>
      <geometry><cylinder radius="0.075" length="0.82"/></geometry>
      <material name="paint"/>
    </visual>
    <visual>
      <origin xyz="0 -0.10 0.47"/>
      <geometry><cylinder radius="0.075" length="0.82"/></geometry>
      <material name="paint"/>
    </visual>
    <visual>
      <origin xyz="0 0 1.16"/>
      <geometry><box size="0.24 0.42 0.60"/></geometry>
      <material name="paint"/>
    </visual>
    <visual>
      <origin xyz="0 0.27 1.12" rpy="-0.08 0 0"/>
      <geometry><cylinder radius="0.05" length="0.62"/></geometry>
      <material name="paint"/>
    </visual>
    <visual>
      <origin xyz="0 -0.27 1.12" rpy="0.08 0 0"/>
      <geometry><cylinder radius="0.05" length="0.62"/></geometry>
      <material name="paint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.44"/>
      <geometry><box size="0.26 0.36 0.88"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 1.16"/>
      <geometry><box size="0.24 0.62 0.60"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 1.63"/>
      <geometry><sphere radius="0.11"/></geometry>
    </collision>
  </link>
  <!-- Skin and shoes are links of their own so that painting the clothes leaves them be. -->
  <joint name="skin_joint" type="fixed">
    <parent link="person"/>
    <child link="skin"/>
  </joint>
  <link name="skin">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0.29 0.78"/>
      <geometry><mesh filename="sphere.obj" scale="0.05 0.05 0.05"/></geometry>
      <material name="skin"/>
    </visual>
    <visual>
      <origin xyz="0 -0.29 0.78"/>
      <geometry><mesh filename="sphere.obj" scale="0.05 0.05 0.05"/></geometry>
      <material name="skin"/>
    </visual>
    <visual>
      <origin xyz="0 0 1.50"/>
      <geometry><cylinder radius="0.05" length="0.10"/></geometry>
      <material name="skin"/>
    </visual>
    <visual>
      <origin xyz="0 0 1.63"/>
      <geometry><mesh filename="sphere.obj" scale="0.11 0.11 0.11"/></geometry>
      <material name="skin"/>
    </visual>
  </link>
  <joint name="shoes_joint" type="fixed">
    <parent link="person"/>
    <child link="shoes"/>
  </joint>
  <link name="shoes">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0.10 0.03"/>
      <geometry><box size="0.26 0.10 0.06"/></geometry>
      <material name="shoes"/>
    </visual>
    <visual>
      <origin xyz="0.05 -0.10 0.03"/>
      <geometry><box size="0.26 0.10 0.06"/></geometry>
      <material name="shoes"/>
    </visual>
  </link>
</robot>
