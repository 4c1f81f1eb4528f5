<?xml version="1.0"?>
<!-- A 0.5 m cube, too heavy for RITA to push (mass and friction are set from simulator.yaml).
     Origin on the floor under its centre. Links in white take the concept's colour. -->
<robot name="box">
  <link name="box">
    <inertial>
      <origin xyz="0 0 0.25"/>
      <mass value="80.0"/>
      <inertia ixx="3.33" ixy="0" ixz="0" iyy="3.33" iyz="0" izz="3.33"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25"/>
      <geometry><box size="0.5 0.5 0.5"/></geometry>
      <material name="paint"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.25"/>
      <geometry><box size="0.5 0.5 0.5"/></geometry>
    </collision>
  </link>
</robot>
