<?xml version="1.0"?>
<!-- Kinova Gen3 7-DoF (vision module) with a Robotiq 2F-85 gripper, manigpt-bt robot description.
     Kinematic and inertial numbers from Kinova ros_kortex (BSD-3-Clause), see README.md and LICENSE.
     Collision and visual geometry are simple primitives written for this project. -->
<robot name="kinova_gen3_2f85">
  <material name="grey"><color rgba="0.55 0.57 0.6 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="black"><color rgba="0.05 0.05 0.05 1"/></material>
  <!-- Pybullet gives a link without <inertial> 1 kg, so frame-only links carry 1 g. -->
  <link name="base_link">
    <inertial><origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0"/><mass value="1.697"/><inertia ixx="0.004622" ixy="9e-06" ixz="6e-05" iyy="0.004495" iyz="9e-06" izz="0.002079"/></inertial>
    <visual><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.14000"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.14000"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <inertial><origin xyz="-2.3e-05 -0.010364 -0.07336" rpy="0 0 0"/><mass value="1.3773"/><inertia ixx="0.00457" ixy="1e-06" ixz="2e-06" iyy="0.004831" iyz="0.000448" izz="0.001409"/></inertial>
    <visual><origin xyz="0 0.0026875 -0.06419" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.10849"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0.0026875 -0.06419" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.10849"/></geometry></collision>
  </link>
  <link name="half_arm_1_link">
    <inertial><origin xyz="-4.4e-05 -0.09958 -0.013278" rpy="0 0 0"/><mass value="1.1636"/><inertia ixx="0.011088" ixy="5e-06" ixz="0.0" iyy="0.001072" iyz="-0.000691" izz="0.011255"/></inertial>
    <visual><origin xyz="0 -0.10519 -0.0031875" rpy="1.5708 0 0"/><geometry><cylinder radius="0.045" length="0.19048"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 -0.10519 -0.0031875" rpy="1.5708 0 0"/><geometry><cylinder radius="0.045" length="0.19048"/></geometry></collision>
  </link>
  <link name="half_arm_2_link">
    <inertial><origin xyz="-4.4e-05 -0.006641 -0.117892" rpy="0 0 0"/><mass value="1.1636"/><inertia ixx="0.010932" ixy="0.0" ixz="-7e-06" iyy="0.011127" iyz="0.000606" izz="0.001043"/></inertial>
    <visual><origin xyz="0 0.0031875 -0.10519" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.19048"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0.0031875 -0.10519" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.19048"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <inertial><origin xyz="-1.8e-05 -0.075478 -0.015006" rpy="0 0 0"/><mass value="0.9302"/><inertia ixx="0.008147" ixy="-1e-06" ixz="0.0" iyy="0.000631" iyz="-0.0005" izz="0.008316"/></inertial>
    <visual><origin xyz="0 -0.104215 -0.0031875" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04" length="0.18853"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 -0.104215 -0.0031875" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04" length="0.18853"/></geometry></collision>
  </link>
  <link name="spherical_wrist_1_link">
    <inertial><origin xyz="1e-06 -0.009432 -0.063883" rpy="0 0 0"/><mass value="0.6781"/><inertia ixx="0.001596" ixy="0.0" ixz="0.0" iyy="0.001607" iyz="0.000256" izz="0.000399"/></inertial>
    <visual><origin xyz="0 8.7525e-05 -0.052965" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.08593"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 8.7525e-05 -0.052965" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.08593"/></geometry></collision>
  </link>
  <link name="spherical_wrist_2_link">
    <inertial><origin xyz="1e-06 -0.045483 -0.00965" rpy="0 0 0"/><mass value="0.6781"/><inertia ixx="0.001641" ixy="0.0" ixz="0.0" iyy="0.00041" iyz="-0.000278" izz="0.001641"/></inertial>
    <visual><origin xyz="0 -0.052965 -8.7525e-05" rpy="1.5708 0 0"/><geometry><cylinder radius="0.035" length="0.08593"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 -0.052965 -8.7525e-05" rpy="1.5708 0 0"/><geometry><cylinder radius="0.035" length="0.08593"/></geometry></collision>
  </link>
  <link name="bracelet_link">
    <inertial><origin xyz="-0.000281 -0.011402 -0.029798" rpy="0 0 0"/><mass value="0.5006"/><inertia ixx="0.000587" ixy="3e-06" ixz="3e-06" iyy="0.000369" iyz="0.000118" izz="0.000609"/></inertial>
    <visual><origin xyz="0 0 -0.0307625" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.04153"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.0307625" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.04153"/></geometry></collision>
  </link>
    <!-- continuous on the robot; revolute with +-2 pi limits so that nq = 7 -->
  <joint name="joint_1" type="revolute"><parent link="base_link"/><child link="shoulder_link"/><origin xyz="0 0 0.15643" rpy="3.1416 2.7629e-18 -4.9305e-36"/><axis xyz="0 0 1"/><limit lower="-6.283185" upper="6.283185" effort="39.0" velocity="1.3963"/></joint>
  <joint name="joint_2" type="revolute"><parent link="shoulder_link"/><child link="half_arm_1_link"/><origin xyz="0 0.005375 -0.12838" rpy="1.5708 2.1343e-17 -1.1102e-16"/><axis xyz="0 0 1"/><limit lower="-2.24" upper="2.24" effort="39.0" velocity="1.3963"/></joint>
    <!-- continuous on the robot; revolute with +-2 pi limits so that nq = 7 -->
  <joint name="joint_3" type="revolute"><parent link="half_arm_1_link"/><child link="half_arm_2_link"/><origin xyz="0 -0.21038 -0.006375" rpy="-1.5708 1.2326e-32 -2.9122e-16"/><axis xyz="0 0 1"/><limit lower="-6.283185" upper="6.283185" effort="39.0" velocity="1.3963"/></joint>
  <joint name="joint_4" type="revolute"><parent link="half_arm_2_link"/><child link="forearm_link"/><origin xyz="0 0.006375 -0.21038" rpy="1.5708 -6.6954e-17 -1.6653e-16"/><axis xyz="0 0 1"/><limit lower="-2.57" upper="2.57" effort="39.0" velocity="1.3963"/></joint>
    <!-- continuous on the robot; revolute with +-2 pi limits so that nq = 7 -->
  <joint name="joint_5" type="revolute"><parent link="forearm_link"/><child link="spherical_wrist_1_link"/><origin xyz="0 -0.20843 -0.006375" rpy="-1.5708 2.2204e-16 -6.373e-17"/><axis xyz="0 0 1"/><limit lower="-6.283185" upper="6.283185" effort="9.0" velocity="1.2218"/></joint>
  <joint name="joint_6" type="revolute"><parent link="spherical_wrist_1_link"/><child link="spherical_wrist_2_link"/><origin xyz="0 0.00017505 -0.10593" rpy="1.5708 9.2076e-28 -8.2157e-15"/><axis xyz="0 0 1"/><limit lower="-2.09" upper="2.09" effort="9.0" velocity="1.2218"/></joint>
    <!-- continuous on the robot; revolute with +-2 pi limits so that nq = 7 -->
  <joint name="joint_7" type="revolute"><parent link="spherical_wrist_2_link"/><child link="bracelet_link"/><origin xyz="0 -0.10593 -0.00017505" rpy="-1.5708 -5.5511e-17 9.6396e-17"/><axis xyz="0 0 1"/><limit lower="-6.283185" upper="6.283185" effort="9.0" velocity="1.2218"/></joint>
  <link name="end_effector_link"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial></link>
  <joint name="end_effector" type="fixed"><parent link="bracelet_link"/><child link="end_effector_link"/><origin xyz="0 0 -0.061525" rpy="3.14159 1.09937e-32 0"/></joint>
  <link name="camera_link"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial></link>
  <joint name="camera_module" type="fixed"><parent link="end_effector_link"/><child link="camera_link"/><origin xyz="0 0.05639 -0.00305" rpy="3.14159 3.14159 0"/></joint>
  <link name="camera_depth_frame"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial></link>
  <joint name="depth_module" type="fixed"><parent link="end_effector_link"/><child link="camera_depth_frame"/><origin xyz="0.0275 0.066 -0.00305" rpy="3.14159 3.14159 0"/></joint>
  <link name="camera_color_frame"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial></link>
  <joint name="color_module" type="fixed"><parent link="end_effector_link"/><child link="camera_color_frame"/><origin xyz="0 0.05639 -0.00305" rpy="3.14159 3.14159 0"/></joint>  <!-- Vision module housing on the bracelet (the colour camera lens sits just below its lower face). -->
  <link name="vision_module_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="1.2e-05" ixy="0" ixz="0" iyy="2.3e-05" iyz="0" izz="1.9e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.06 0.03 0.045"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.06 0.03 0.045"/></geometry></collision>
  </link>
  <joint name="vision_module" type="fixed"><parent link="bracelet_link"/><child link="vision_module_link"/><origin xyz="0 -0.05 -0.035" rpy="0 0 0"/></joint>
  <!-- Robotiq 2F-85, simplified: a base block and two parallel prismatic fingers along x of
       end_effector_link. Each finger joint is the distance (m) from the grasp centre to that
       finger's pad, so the opening width is twice the joint value (0 to 0.085 m, the real stroke). -->
  <link name="gripper_base_link">
    <inertial><origin xyz="0 0 0.045" rpy="0 0 0"/><mass value="0.805"/><inertia ixx="0.0011" ixy="0" ixz="0" iyy="0.0009" iyz="0" izz="0.0008"/></inertial>
    <visual><origin xyz="0 0 0.0425" rpy="0 0 0"/><geometry><box size="0.09 0.06 0.085"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0.0425" rpy="0 0 0"/><geometry><box size="0.09 0.06 0.085"/></geometry></collision>
  </link>
  <joint name="gripper_base" type="fixed"><parent link="end_effector_link"/><child link="gripper_base_link"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>
  <link name="left_finger_link">
    <contact><lateral_friction value="1.2"/><spinning_friction value="0.003"/></contact>
    <inertial><origin xyz="0.006 0 -0.01" rpy="0 0 0"/><mass value="0.06"/><inertia ixx="1.8e-05" ixy="0" ixz="0" iyy="1.6e-05" iyz="0" izz="3.2e-06"/></inertial>
    <visual><origin xyz="0.006 0 -0.01" rpy="0 0 0"/><geometry><box size="0.012 0.022 0.055"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.006 0 -0.01" rpy="0 0 0"/><geometry><box size="0.012 0.022 0.055"/></geometry></collision>
  </link>
  <joint name="left_finger_joint" type="prismatic"><parent link="gripper_base_link"/><child link="left_finger_link"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.0425" effort="235" velocity="0.075"/></joint>
  <link name="right_finger_link">
    <contact><lateral_friction value="1.2"/><spinning_friction value="0.003"/></contact>
    <inertial><origin xyz="-0.006 0 -0.01" rpy="0 0 0"/><mass value="0.06"/><inertia ixx="1.8e-05" ixy="0" ixz="0" iyy="1.6e-05" iyz="0" izz="3.2e-06"/></inertial>
    <visual><origin xyz="-0.006 0 -0.01" rpy="0 0 0"/><geometry><box size="0.012 0.022 0.055"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="-0.006 0 -0.01" rpy="0 0 0"/><geometry><box size="0.012 0.022 0.055"/></geometry></collision>
  </link>
  <!-- Mimics the left finger in Pinocchio; pybullet ignores mimic tags, so the backend drives both. -->
  <joint name="right_finger_joint" type="prismatic"><parent link="gripper_base_link"/><child link="right_finger_link"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/><axis xyz="-1 0 0"/><limit lower="0" upper="0.0425" effort="235" velocity="0.075"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/></joint>
  <!-- Grasp centre between the pads, 0.120 m past end_effector_link along its z. -->
  <link name="tool_frame"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial></link>
  <joint name="tool_frame_joint" type="fixed"><parent link="end_effector_link"/><child link="tool_frame"/><origin xyz="0 0 0.12" rpy="0 0 0"/></joint>
</robot>
