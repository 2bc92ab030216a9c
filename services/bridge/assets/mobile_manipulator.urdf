<?xml version="1.0"?>
<!-- safeplan's simulated robot: a wheeled base with a lift, a telescoping arm, a wrist
     roll joint and a two-finger parallel gripper (the layout of a Hello Robot Stretch).
     The base frame is the base's centre, 0.16 m above the floor; +x is forward. The mast stands at the
     base's front edge and the arm reaches forward from it; the lift takes the gripper from
     the floor to 1.55 m. Links of the robot do not collide with each other; the wrist roll tilts a held container to pour.
     Masses in kg, lengths in m. -->
<robot name="safeplan_mobile_manipulator">
  <material name="body"><color rgba="0.85 0.85 0.88 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.18 1"/></material>
  <material name="accent"><color rgba="0.95 0.55 0.1 1"/></material>

  <link name="base_link">
    <inertial><mass value="25.0"/>
      <inertia ixx="0.65" ixy="0" ixz="0" iyy="0.65" iyz="0" izz="1.04"/></inertial>
    <visual><geometry><box size="0.5 0.5 0.22"/></geometry><material name="body"/></visual>
    <collision><geometry><box size="0.5 0.5 0.22"/></geometry></collision>
  </link>

  <!-- drive wheels and a caster: visual only; the base is driven by a velocity-limited
       pose controller (the wheels' rolling is not simulated) -->
  <link name="left_wheel">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="left_wheel_mount" type="fixed"><parent link="base_link"/><child link="left_wheel"/><origin xyz="0.1 0.22 -0.11"/></joint>
  <link name="right_wheel">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="right_wheel_mount" type="fixed"><parent link="base_link"/><child link="right_wheel"/><origin xyz="0.1 -0.22 -0.11"/></joint>
  <link name="caster">
    <inertial><mass value="0.2"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <visual><geometry><sphere radius="0.04"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="caster_mount" type="fixed"><parent link="base_link"/><child link="caster"/><origin xyz="-0.18 0 -0.12"/></joint>

  <link name="mast">
    <inertial><origin xyz="0 0 0.8"/><mass value="3.0"/>
      <inertia ixx="0.64" ixy="0" ixz="0" iyy="0.64" iyz="0" izz="0.003"/></inertial>
    <visual><origin xyz="0 0 0.8"/><geometry><box size="0.06 0.06 1.6"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.8"/><geometry><box size="0.06 0.06 1.6"/></geometry></collision>
  </link>
  <joint name="mast_mount" type="fixed"><parent link="base_link"/><child link="mast"/><origin xyz="0.1 0 -0.16"/></joint>

  <!-- lift: the carriage's height above the mast's foot -->
  <link name="carriage">
    <inertial><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
    <visual><geometry><box size="0.1 0.1 0.08"/></geometry><material name="accent"/></visual>
    <collision><geometry><box size="0.1 0.1 0.08"/></geometry></collision>
  </link>
  <joint name="lift" type="prismatic"><parent link="mast"/><child link="carriage"/>
    <origin xyz="0 0 0.0"/><axis xyz="0 0 1"/><limit lower="0.02" upper="1.55" effort="400" velocity="0.4"/></joint>

  <!-- telescoping arm reaching forward, 0..0.85 m out -->
  <link name="arm">
    <inertial><origin xyz="0.08 0 0"/><mass value="0.8"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0.08 0 0"/><geometry><box size="0.16 0.04 0.04"/></geometry><material name="body"/></visual>
    <collision><origin xyz="0.08 0 0"/><geometry><box size="0.16 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="arm_extension" type="prismatic"><parent link="carriage"/><child link="arm"/>
    <origin xyz="0.02 0 0"/><axis xyz="1 0 0"/><limit lower="0.0" upper="0.85" effort="200" velocity="0.3"/></joint>

  <!-- wrist roll about the arm's axis: tilts a held container -->
  <link name="wrist">
    <inertial><mass value="0.3"/><inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/></inertial>
    <visual><geometry><box size="0.04 0.06 0.06"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="wrist_roll" type="revolute"><parent link="arm"/><child link="wrist"/>
    <origin xyz="0.14 0 0"/><axis xyz="1 0 0"/><limit lower="-2.0" upper="2.0" effort="30" velocity="1.5"/></joint>

  <link name="palm">
    <inertial><mass value="0.3"/><inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/></inertial>
    <visual><origin xyz="0.01 0 0"/><geometry><box size="0.02 0.2 0.04"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.01 0 0"/><geometry><box size="0.02 0.2 0.04"/></geometry></collision>
  </link>
  <joint name="palm_mount" type="fixed"><parent link="wrist"/><child link="palm"/><origin xyz="0.03 0 0"/></joint>

  <!-- two fingers, each 0..0.08 m from the centre line: closed at 0 -->
  <link name="left_finger">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.1"/><inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00005"/></inertial>
    <visual><origin xyz="0.05 0.006 0"/><geometry><box size="0.08 0.012 0.05"/></geometry><material name="accent"/></visual>
    <collision><origin xyz="0.05 0.006 0"/><geometry><box size="0.08 0.012 0.05"/></geometry></collision>
  </link>
  <joint name="left_finger_joint" type="prismatic"><parent link="palm"/><child link="left_finger"/>
    <origin xyz="0.02 0 0"/><axis xyz="0 1 0"/><limit lower="0.0" upper="0.08" effort="60" velocity="0.2"/></joint>
  <link name="right_finger">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.1"/><inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00005"/></inertial>
    <visual><origin xyz="0.05 -0.006 0"/><geometry><box size="0.08 0.012 0.05"/></geometry><material name="accent"/></visual>
    <collision><origin xyz="0.05 -0.006 0"/><geometry><box size="0.08 0.012 0.05"/></geometry></collision>
  </link>
  <joint name="right_finger_joint" type="prismatic"><parent link="palm"/><child link="right_finger"/>
    <origin xyz="0.02 0 0"/><axis xyz="0 -1 0"/><limit lower="0.0" upper="0.08" effort="60" velocity="0.2"/></joint>
</robot>
