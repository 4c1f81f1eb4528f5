<?xml version="1.0"?>
<!-- A light ball of 0.4 m diameter that rolls away when pushed (inertia of a thin shell).
     Origin on the floor under its centre. Links in white take the concept's colour. The
     visual is a finely tessellated sphere mesh (sphere.obj), the collision a true sphere. -->
<robot name="ball">
  <link name="ball">
    <inertial>
      <origin xyz="0 0 0.2"/>
      <mass value="0.45"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2"/>
      <geometry><mesh filename="sphere.obj" scale="0.2 0.2 0.2"/></geometry>
      <material name="paint"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.2"/>
      <geometry><sphere radius="0.2"/></geometry>
    </collision>
  </link>
</robot>
