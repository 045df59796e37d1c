<?xml version="1.0"?>
<!-- carebook care robot, after RAMCIP (seed 001 §2.2).  Primitives only (no meshes).
     Differential base (2 wheels), prismatic elevation (0-0.5 m), turntable, 6-DoF arm
     (8-DoF redundant chain from base to hand), wrist force/torque sensor frame, three-
     fingered hand (9 DoF) with fingertip force-sensor frames, pan/tilt head with an
     RGB-D camera, 360-degree laser frame, speaker and screen (communication outputs).
     Generated once by a script; edit the numbers here directly. -->
<robot name="carebook_care_robot">
  <material name="grey"><color rgba="0.6 0.6 0.62 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="orange"><color rgba="0.95 0.55 0.1 1"/></material>
  <material name="black"><color rgba="0.05 0.05 0.05 1"/></material>
  <material name="blue"><color rgba="0.2 0.4 0.8 1"/></material>
  <material name="green"><color rgba="0.2 0.7 0.3 1"/></material>
  <!-- Mobile platform: differential drive, hosts the computers (seed 001 §2.2) -->
  <link name="base_link">
    <inertial><origin xyz="0 0 0.18" rpy="0 0 0"/><mass value="40"/><inertia ixx="1.029" ixy="0" ixz="0" iyy="1.029" iyz="0" izz="1.458"/></inertial>
    <visual><origin xyz="0 0 0.18" rpy="0 0 0"/><geometry><cylinder radius="0.27" length="0.3"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.18" rpy="0 0 0"/><geometry><cylinder radius="0.27" length="0.3"/></geometry></collision>
  </link>
  <link name="left_wheel">
    <inertial><origin xyz="0 0 0" rpy="1.5708 0 0"/><mass value="1"/><inertia ixx="0.00173333" ixy="0" ixz="0" iyy="0.00173333" iyz="0" izz="0.0032"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.04"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.04"/></geometry></collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="left_wheel"/>
    <origin xyz="0 0.22 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="20" velocity="12"/>
  </joint>
  <link name="right_wheel">
    <inertial><origin xyz="0 0 0" rpy="1.5708 0 0"/><mass value="1"/><inertia ixx="0.00173333" ixy="0" ixz="0" iyy="0.00173333" iyz="0" izz="0.0032"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.04"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.08" length="0.04"/></geometry></collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="right_wheel"/>
    <origin xyz="0 -0.22 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="20" velocity="12"/>
  </joint>
  <link name="front_caster">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="7.2e-05" ixy="0" ixz="0" iyy="7.2e-05" iyz="0" izz="7.2e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="front_caster_joint" type="fixed">
    <parent link="base_link"/><child link="front_caster"/>
    <origin xyz="0.2 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="rear_caster">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="7.2e-05" ixy="0" ixz="0" iyy="7.2e-05" iyz="0" izz="7.2e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="rear_caster_joint" type="fixed">
    <parent link="base_link"/><child link="rear_caster"/>
    <origin xyz="-0.2 0 0.03" rpy="0 0 0"/>
  </joint>
  <!-- 360-degree laser scanner frame (ray casts; seed 001 §2.2 perception system) -->
  <link name="laser_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.0001825" ixy="0" ixz="0" iyy="0.0001825" iyz="0" izz="0.00024"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/><child link="laser_link"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
  </joint>
  <link name="column">
    <inertial><origin xyz="0 0 0.3" rpy="0 0 0"/><mass value="8"/><inertia ixx="0.266667" ixy="0" ixz="0" iyy="0.257067" iyz="0" izz="0.0437333"/></inertial>
    <visual><origin xyz="0 0 0.3" rpy="0 0 0"/><geometry><box size="0.16 0.2 0.6"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.3" rpy="0 0 0"/><geometry><box size="0.16 0.2 0.6"/></geometry></collision>
  </link>
  <joint name="column_joint" type="fixed">
    <parent link="base_link"/><child link="column"/>
    <origin xyz="0 0 0.33" rpy="0 0 0"/>
  </joint>
  <!-- Tablet screen: communication output (seed 001 §2.2 HR-communication) -->
  <link name="screen">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.00416667" ixy="0" ixz="0" iyy="0.00136667" iyz="0" izz="0.00283333"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.02 0.26 0.18"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="screen_joint" type="fixed">
    <parent link="column"/><child link="screen"/>
    <origin xyz="0.09 0 0.3" rpy="0 -0.3 0"/>
  </joint>
  <link name="speaker">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="0.000208333" ixy="0" ixz="0" iyy="4.83333e-05" iyz="0" izz="0.000173333"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.02 0.1 0.05"/></geometry><material name="black"/></visual>
  </link>
  <joint name="speaker_joint" type="fixed">
    <parent link="column"/><child link="speaker"/>
    <origin xyz="0.09 0 0.12" rpy="0 0 0"/>
  </joint>
  <!-- Elevation mechanism: reaches ~1.75 m shelves and low tables (seed 001 §2.2) -->
  <link name="torso_lift">
    <inertial><origin xyz="0 0 -0.05" rpy="0 0 0"/><mass value="5"/><inertia ixx="0.0615" ixy="0" ixz="0" iyy="0.0541667" iyz="0" izz="0.0406667"/></inertial>
    <visual><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><box size="0.2 0.24 0.3"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><box size="0.2 0.24 0.3"/></geometry></collision>
  </link>
  <joint name="elevation_joint" type="prismatic">
    <parent link="column"/><child link="torso_lift"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.5" effort="800" velocity="0.1"/>
  </joint>
  <link name="turntable">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="2"/><inertia ixx="0.00761667" ixy="0" ixz="0" iyy="0.00761667" iyz="0" izz="0.0144"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.12" length="0.05"/></geometry><material name="orange"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.12" length="0.05"/></geometry></collision>
  </link>
  <joint name="turntable_joint" type="revolute">
    <parent link="torso_lift"/><child link="turntable"/>
    <origin xyz="0 0 0.125" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="1"/>
  </joint>
  <link name="arm_link_1">
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.00364583" ixy="0" ixz="0" iyy="0.00364583" iyz="0" izz="0.003125"/></inertial>
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>
  <joint name="arm_joint_1" type="revolute">
    <parent link="turntable"/><child link="arm_link_1"/>
    <origin xyz="0.12 0 0.025" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="52" velocity="1.2"/>
  </joint>
  <link name="arm_link_2">
    <inertial><origin xyz="0 0 0.175" rpy="0 0 0"/><mass value="2"/><inertia ixx="0.0214292" ixy="0" ixz="0" iyy="0.0214292" iyz="0" izz="0.002025"/></inertial>
    <visual><origin xyz="0 0 0.175" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.35"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.175" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.35"/></geometry></collision>
  </link>
  <joint name="arm_joint_2" type="revolute">
    <parent link="arm_link_1"/><child link="arm_link_2"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="44" velocity="1.2"/>
  </joint>
  <link name="arm_link_3">
    <inertial><origin xyz="0 0 0.15" rpy="0 0 0"/><mass value="1.5"/><inertia ixx="0.01185" ixy="0" ixz="0" iyy="0.01185" iyz="0" izz="0.0012"/></inertial>
    <visual><origin xyz="0 0 0.15" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.3"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.15" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
  </link>
  <joint name="arm_joint_3" type="revolute">
    <parent link="arm_link_2"/><child link="arm_link_3"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="36" velocity="1.2"/>
  </joint>
  <link name="arm_link_4">
    <inertial><origin xyz="0 0 0.04" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.000839583" ixy="0" ixz="0" iyy="0.000839583" iyz="0" izz="0.0006125"/></inertial>
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.08"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.08"/></geometry></collision>
  </link>
  <joint name="arm_joint_4" type="revolute">
    <parent link="arm_link_3"/><child link="arm_link_4"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="28" velocity="1.2"/>
  </joint>
  <link name="arm_link_5">
    <inertial><origin xyz="0 0 0.04" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.000419792" ixy="0" ixz="0" iyy="0.000419792" iyz="0" izz="0.00030625"/></inertial>
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.08"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.08"/></geometry></collision>
  </link>
  <joint name="arm_joint_5" type="revolute">
    <parent link="arm_link_4"/><child link="arm_link_5"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="20" velocity="1.2"/>
  </joint>
  <link name="arm_link_6">
    <inertial><origin xyz="0 0 0.015" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="9e-05" ixy="0" ixz="0" iyy="9e-05" iyz="0" izz="0.000135"/></inertial>
    <visual><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.03"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.03"/></geometry></collision>
  </link>
  <joint name="arm_joint_6" type="revolute">
    <parent link="arm_link_5"/><child link="arm_link_6"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="12" velocity="1.2"/>
  </joint>
  <!-- Force/torque sensor between wrist and hand (seed 001 §2.2) -->
  <link name="wrist_ft_sensor">
    <inertial><origin xyz="0 0 0.01" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="8.66667e-05" ixy="0" ixz="0" iyy="8.66667e-05" iyz="0" izz="0.00016"/></inertial>
    <visual><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry></collision>
  </link>
  <joint name="wrist_ft_joint" type="fixed">
    <parent link="arm_link_6"/><child link="wrist_ft_sensor"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <!-- Three-fingered hand, 9 DoF, fingertip force sensors (seed 001 §2.2) -->
  <link name="hand">
    <inertial><origin xyz="0 0 0.02" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.000483333" ixy="0" ixz="0" iyy="0.000333333" iyz="0" izz="0.000683333"/></inertial>
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.08 0.1 0.04"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.08 0.1 0.04"/></geometry></collision>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="wrist_ft_sensor"/><child link="hand"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="grasp_frame">
    <inertial><mass value="0.01"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
  <joint name="grasp_frame_joint" type="fixed">
    <parent link="hand"/><child link="grasp_frame"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="finger_a_link_1">
    <inertial><origin xyz="0 0 0.0225" rpy="0 0 0"/><mass value="0.03"/><inertia ixx="5.8125e-06" ixy="0" ixz="0" iyy="5.8125e-06" iyz="0" izz="1.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.045"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.045"/></geometry></collision>
  </link>
  <joint name="finger_a_joint_1" type="revolute">
    <parent link="hand"/><child link="finger_a_link_1"/>
    <origin xyz="0.03 0.035 0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="2" velocity="2"/>
  </joint>
  <link name="finger_a_link_2">
    <inertial><origin xyz="0 0 0.0175" rpy="0 0 0"/><mass value="0.03"/><inertia ixx="3.8125e-06" ixy="0" ixz="0" iyy="3.8125e-06" iyz="0" izz="1.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.0175" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.035"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.0175" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.035"/></geometry></collision>
  </link>
  <joint name="finger_a_joint_2" type="revolute">
    <parent link="finger_a_link_1"/><child link="finger_a_link_2"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.6" effort="2" velocity="2"/>
  </joint>
  <link name="finger_a_link_3">
    <inertial><origin xyz="0 0 0.015" rpy="0 0 0"/><mass value="0.03"/><inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="1.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.03"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.03"/></geometry></collision>
  </link>
  <joint name="finger_a_joint_3" type="revolute">
    <parent link="finger_a_link_2"/><child link="finger_a_link_3"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.6" effort="2" velocity="2"/>
  </joint>
  <!-- finger_a fingertip force-sensor frame -->
  <link name="finger_a_tip">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="4.84e-07" ixy="0" ixz="0" iyy="4.84e-07" iyz="0" izz="4.84e-07"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.011"/></geometry><material name="green"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.011"/></geometry></collision>
  </link>
  <joint name="finger_a_tip_joint" type="fixed">
    <parent link="finger_a_link_3"/><child link="finger_a_tip"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="finger_b_link_1">
    <inertial><origin xyz="0 0 0.0225" rpy="0 0 0"/><mass value="0.03"/><inertia ixx="5.8125e-06" ixy="0" ixz="0" iyy="5.8125e-06" iyz="0" izz="1.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.045"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.045"/></geometry></collision>
  </link>
  <joint name="finger_b_joint_1" type="revolute">
    <parent link="hand"/><child link="finger_b_link_1"/>
    <origin xyz="0.03 -0.035 0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="2" velocity="2"/>
  </joint>
  <link name="finger_b_link_2">
    <inertial><origin xyz="0 0 0.0175" rpy="0 0 0"/><mass value="0.03"/><inertia ixx="3.8125e-06" ixy="0" ixz="0" iyy="3.8125e-06" iyz="0" izz="1.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.0175" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.035"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.0175" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.035"/></geometry></collision>
  </link>
  <joint name="finger_b_joint_2" type="revolute">
    <parent link="finger_b_link_1"/><child link="finger_b_link_2"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.6" effort="2" velocity="2"/>
  </joint>
  <link name="finger_b_link_3">
    <inertial><origin xyz="0 0 0.015" rpy="0 0 0"/><mass value="0.03"/><inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="1.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.03"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.03"/></geometry></collision>
  </link>
  <joint name="finger_b_joint_3" type="revolute">
    <parent link="finger_b_link_2"/><child link="finger_b_link_3"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.6" effort="2" velocity="2"/>
  </joint>
  <!-- finger_b fingertip force-sensor frame -->
  <link name="finger_b_tip">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="4.84e-07" ixy="0" ixz="0" iyy="4.84e-07" iyz="0" izz="4.84e-07"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.011"/></geometry><material name="green"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.011"/></geometry></collision>
  </link>
  <joint name="finger_b_tip_joint" type="fixed">
    <parent link="finger_b_link_3"/><child link="finger_b_tip"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="finger_c_link_1">
    <inertial><origin xyz="0 0 0.0225" rpy="0 0 0"/><mass value="0.03"/><inertia ixx="5.8125e-06" ixy="0" ixz="0" iyy="5.8125e-06" iyz="0" izz="1.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.045"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.045"/></geometry></collision>
  </link>
  <joint name="finger_c_joint_1" type="revolute">
    <parent link="hand"/><child link="finger_c_link_1"/>
    <origin xyz="-0.03 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="0.2" effort="2" velocity="2"/>
  </joint>
  <link name="finger_c_link_2">
    <inertial><origin xyz="0 0 0.0175" rpy="0 0 0"/><mass value="0.03"/><inertia ixx="3.8125e-06" ixy="0" ixz="0" iyy="3.8125e-06" iyz="0" izz="1.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.0175" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.035"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.0175" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.035"/></geometry></collision>
  </link>
  <joint name="finger_c_joint_2" type="revolute">
    <parent link="finger_c_link_1"/><child link="finger_c_link_2"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.0" effort="2" velocity="2"/>
  </joint>
  <link name="finger_c_link_3">
    <inertial><origin xyz="0 0 0.015" rpy="0 0 0"/><mass value="0.03"/><inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="1.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.03"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.03"/></geometry></collision>
  </link>
  <joint name="finger_c_joint_3" type="revolute">
    <parent link="finger_c_link_2"/><child link="finger_c_link_3"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.0" effort="2" velocity="2"/>
  </joint>
  <!-- finger_c fingertip force-sensor frame -->
  <link name="finger_c_tip">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="4.84e-07" ixy="0" ixz="0" iyy="4.84e-07" iyz="0" izz="4.84e-07"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.011"/></geometry><material name="green"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.011"/></geometry></collision>
  </link>
  <joint name="finger_c_tip_joint" type="fixed">
    <parent link="finger_c_link_3"/><child link="finger_c_tip"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="head_mast">
    <inertial><origin xyz="0 0 0.6" rpy="0 0 0"/><mass value="2"/><inertia ixx="0.240417" ixy="0" ixz="0" iyy="0.240417" iyz="0" izz="0.000833333"/></inertial>
    <visual><origin xyz="0 0 0.6" rpy="0 0 0"/><geometry><box size="0.05 0.05 1.2"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.6" rpy="0 0 0"/><geometry><box size="0.05 0.05 1.2"/></geometry></collision>
  </link>
  <joint name="head_mast_joint" type="fixed">
    <parent link="base_link"/><child link="head_mast"/>
    <origin xyz="-0.17 0 0.33" rpy="0 0 0"/>
  </joint>
  <link name="head_pan_link">
    <inertial><origin xyz="0 0 0.025" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.0001825" ixy="0" ixz="0" iyy="0.0001825" iyz="0" izz="0.00024"/></inertial>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry></collision>
  </link>
  <!-- 2-DoF head (pan/tilt) carrying the RGB-D camera (seed 001 §2.2) -->
  <joint name="head_pan_joint" type="revolute">
    <parent link="head_mast"/><child link="head_pan_link"/>
    <origin xyz="0 0 1.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="1.5"/>
  </joint>
  <link name="head">
    <inertial><origin xyz="0.03 0 0.08" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.00616667" ixy="0" ixz="0" iyy="0.00376667" iyz="0" izz="0.00566667"/></inertial>
    <visual><origin xyz="0.03 0 0.08" rpy="0 0 0"/><geometry><box size="0.14 0.22 0.16"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.03 0 0.08" rpy="0 0 0"/><geometry><box size="0.14 0.22 0.16"/></geometry></collision>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/><child link="head"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1" effort="10" velocity="1.5"/>
  </joint>
  <link name="face_display">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="0.000176667" ixy="0" ixz="0" iyy="4.20833e-05" iyz="0" izz="0.000135417"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.01 0.18 0.1"/></geometry><material name="blue"/></visual>
  </link>
  <joint name="face_display_joint" type="fixed">
    <parent link="head"/><child link="face_display"/>
    <origin xyz="0.105 0 0.07" rpy="0 0 0"/>
  </joint>
  <!-- RGB-D camera: x forward (ROS body convention) -->
  <link name="rgbd_camera_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="0.000555" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="0.000555"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.03 0.18 0.03"/></geometry><material name="black"/></visual>
  </link>
  <joint name="rgbd_camera_joint" type="fixed">
    <parent link="head"/><child link="rgbd_camera_link"/>
    <origin xyz="0.09 0 0.17" rpy="0 0 0"/>
  </joint>
  <link name="rgbd_camera_optical_frame">
    <inertial><mass value="0.01"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
  <joint name="rgbd_camera_optical_joint" type="fixed">
    <parent link="rgbd_camera_link"/><child link="rgbd_camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
</robot>
