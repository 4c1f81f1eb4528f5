<?xml version="1.0"?>
<!-- RITA, the Reliable Interactive Table Assistant (thesis 3.1, figure 3.1): a moving table
     with a differential drive (two driven wheels, two casters), a table top that moves up and
     down on a prismatic joint, a top RGBD camera on the screen looking ahead at entrance
     height, a lower RGBD camera under the table top and a laser scanner at the front.
     base_link lies on the floor between the driven wheels, x forward, y left, z up (REP 103);
     the optical frames follow REP 103 too (z forward, x right, y down).
     Dimensions are a plausible reading of figure 3.1, not the manufacturer's drawings. -->
<robot name="rita">
  <material name="body"><color rgba="0.80 0.80 0.82 1"/></material>
  <material name="dark"><color rgba="0.12 0.12 0.14 1"/></material>
  <material name="wood"><color rgba="0.72 0.55 0.38 1"/></material>
  <material name="screen"><color rgba="0.05 0.05 0.08 1"/></material>
  <material name="accent"><color rgba="0.95 0.45 0.10 1"/></material>

  <!-- Chassis and the fixed column the table top slides on. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.18"/>
      <mass value="30.0"/>
      <inertia ixx="0.593" ixy="0" ixz="0" iyy="0.848" iyz="0" izz="1.313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.16"/>
      <geometry><box size="0.56 0.46 0.16"/></geometry>
      <material name="body"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.43"/>
      <geometry><box size="0.10 0.10 0.38"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.16"/>
      <geometry><box size="0.56 0.46 0.16"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.43"/>
      <geometry><box size="0.10 0.10 0.38"/></geometry>
    </collision>
  </link>

  <!-- Driven wheels: radius 0.08 m, 0.50 m apart. -->
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel_link"/>
    <origin xyz="0 0.25 0.08"/>
    <axis xyz="0 1 0"/>
    <limit effort="5" velocity="20"/>
  </joint>
  <link name="left_wheel_link">
    <contact><lateral_friction value="1.0"/><rolling_friction value="0.0"/></contact>
    <inertial>
      <mass value="1.5"/>
      <inertia ixx="0.0026" ixy="0" ixz="0" iyy="0.0048" iyz="0" izz="0.0026"/>
    </inertial>
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel_link"/>
    <origin xyz="0 -0.25 0.08"/>
    <axis xyz="0 1 0"/>
    <limit effort="5" velocity="20"/>
  </joint>
  <link name="right_wheel_link">
    <contact><lateral_friction value="1.0"/><rolling_friction value="0.0"/></contact>
    <inertial>
      <mass value="1.5"/>
      <inertia ixx="0.0026" ixy="0" ixz="0" iyy="0.0048" iyz="0" izz="0.0026"/>
    </inertial>
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
    </collision>
  </link>

  <!-- Casters: frictionless spheres, so they slide in every direction like a swivel caster. -->
  <joint name="front_caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="front_caster_link"/>
    <origin xyz="0.22 0 0.04"/>
  </joint>
  <link name="front_caster_link">
    <contact><lateral_friction value="0.0"/><rolling_friction value="0.0"/><spinning_friction value="0.0"/></contact>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual><geometry><sphere radius="0.04"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="rear_caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="rear_caster_link"/>
    <origin xyz="-0.22 0 0.04"/>
  </joint>
  <link name="rear_caster_link">
    <contact><lateral_friction value="0.0"/><rolling_friction value="0.0"/><spinning_friction value="0.0"/></contact>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual><geometry><sphere radius="0.04"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.04"/></geometry></collision>
  </link>

  <!-- The table top on its linear actuator: 0.75 m high at position 0, +-0.15 m of travel.
       It carries the inner column, the screen and both cameras. -->
  <joint name="lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="table_top_link"/>
    <origin xyz="0 0 0.75"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.15" upper="0.15" effort="500" velocity="0.05"/>
  </joint>
  <link name="table_top_link">
    <inertial>
      <mass value="6.0"/>
      <inertia ixx="0.125" ixy="0" ixz="0" iyy="0.18" iyz="0" izz="0.305"/>
    </inertial>
    <visual>
      <geometry><box size="0.60 0.50 0.03"/></geometry>
      <material name="wood"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.18"/>
      <geometry><box size="0.08 0.08 0.33"/></geometry>
      <material name="body"/>
    </visual>
    <visual>
      <origin xyz="-0.20 0 0.24" rpy="0 -0.15 0"/>
      <geometry><box size="0.03 0.36 0.36"/></geometry>
      <material name="screen"/>
    </visual>
    <collision>
      <geometry><box size="0.60 0.50 0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.20 0 0.24" rpy="0 -0.15 0"/>
      <geometry><box size="0.03 0.36 0.36"/></geometry>
    </collision>
  </link>

  <!-- Top RGBD camera on top of the screen, 1.19 m above the floor, pitched 10 deg down. -->
  <joint name="top_camera_joint" type="fixed">
    <parent link="table_top_link"/>
    <child link="top_camera_link"/>
    <origin xyz="-0.17 0 0.44" rpy="0 0.1745 0"/>
  </joint>
  <link name="top_camera_link">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 0"/>
      <geometry><box size="0.04 0.18 0.03"/></geometry>
      <material name="accent"/>
    </visual>
  </link>
  <joint name="top_camera_optical_joint" type="fixed">
    <parent link="top_camera_link"/>
    <child link="top_camera_rgb_optical_frame"/>
    <origin rpy="-1.5708 0 -1.5708"/>
  </joint>
  <link name="top_camera_rgb_optical_frame">
    <inertial>
      <mass value="0.001"/>
      <inertia ixx="0.000001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.000001"/>
    </inertial>
  </link>

  <!-- Lower RGBD camera just under the front of the table top, pitched 30 deg down. -->
  <joint name="lower_camera_joint" type="fixed">
    <parent link="table_top_link"/>
    <child link="lower_camera_link"/>
    <origin xyz="0.27 0 -0.04" rpy="0 0.5236 0"/>
  </joint>
  <link name="lower_camera_link">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 0"/>
      <geometry><box size="0.04 0.18 0.03"/></geometry>
      <material name="accent"/>
    </visual>
  </link>
  <joint name="lower_camera_optical_joint" type="fixed">
    <parent link="lower_camera_link"/>
    <child link="lower_camera_rgb_optical_frame"/>
    <origin rpy="-1.5708 0 -1.5708"/>
  </joint>
  <link name="lower_camera_rgb_optical_frame">
    <inertial>
      <mass value="0.001"/>
      <inertia ixx="0.000001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.000001"/>
    </inertial>
  </link>

  <!-- Laser range finder at the front of the chassis, 0.28 m above the floor. -->
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser_link"/>
    <origin xyz="0.24 0 0.28"/>
  </joint>
  <link name="laser_link">
    <inertial>
      <mass value="0.16"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.025" length="0.07"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
</robot>
