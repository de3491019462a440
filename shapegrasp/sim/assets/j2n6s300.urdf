<?xml version="1.0"?>
<!-- Kinova Jaco 2 j2n6s300, written by shapegrasp/sim/jaco_urdf.py from Kinova's published DH parameters (see that module's docstring for sources, joint conventions, limits and masses). Regenerate: python -m shapegrasp.sim.jaco_urdf -->
<robot name="j2n6s300">
  <material name="carbon"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="finger"><color rgba="0.35 0.35 0.38 1"/></material>
  <link name="j2n6s300_link_base">
    <inertial><origin xyz="0 0 0.075" rpy="0 0 0"/><mass value="0.46784"/><inertia ixx="0.00126707" iyy="0.00126707" izz="0.000779733" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.15"/></geometry><material name="carbon"/></visual>
    <collision><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.15"/></geometry></collision>
  </link>
  <link name="j2n6s300_link_1">
    <inertial><origin xyz="0 0 0.13775" rpy="0 0 0"/><mass value="0.7477"/><inertia ixx="0.00882848" iyy="0.00882848" izz="0.00100939" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.13775" rpy="0 0 0"/><geometry><capsule radius="0.045" length="0.2755"/></geometry><material name="carbon"/></visual>
    <collision><origin xyz="0 0 0.13775" rpy="0 0 0"/><geometry><capsule radius="0.045" length="0.2755"/></geometry></collision>
  </link>
  <joint name="j2n6s300_joint_1" type="revolute">
    <parent link="j2n6s300_link_base"/><child link="j2n6s300_link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="40" velocity="0.63"/>
  </joint>
  <link name="j2n6s300_link_2">
    <inertial><origin xyz="0.205 0 0" rpy="0 0 0"/><mass value="0.99"/><inertia ixx="0.001056" iyy="0.0203362" izz="0.0203362" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry><material name="carbon"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <visual><origin xyz="0.205 0 0" rpy="0 1.5708 0"/><geometry><capsule radius="0.04" length="0.41"/></geometry><material name="carbon"/></visual>
    <collision><origin xyz="0.205 0 0" rpy="0 1.5708 0"/><geometry><capsule radius="0.04" length="0.41"/></geometry></collision>
  </link>
  <joint name="j2n6s300_joint_2" type="revolute">
    <parent link="j2n6s300_link_1"/><child link="j2n6s300_link_2"/>
    <origin xyz="0 0 0.2755" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.750492" upper="3.89208" effort="80" velocity="0.63"/>
  </joint>
  <link name="j2n6s300_link_3">
    <inertial><origin xyz="0 0 -0.0049" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="0.000241067" iyy="0.000241067" izz="0.000213333" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0049" rpy="0 0 0"/><geometry><capsule radius="0.04" length="0.0098"/></geometry><material name="carbon"/></visual>
    <collision><origin xyz="0 0 -0.0049" rpy="0 0 0"/><geometry><capsule radius="0.04" length="0.0098"/></geometry></collision>
  </link>
  <joint name="j2n6s300_joint_3" type="revolute">
    <parent link="j2n6s300_link_2"/><child link="j2n6s300_link_3"/>
    <origin xyz="0.41 0 0" rpy="3.14159 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.38078" upper="1.23918" effort="40" velocity="0.63"/>
  </joint>
  <link name="j2n6s300_link_4">
    <inertial><origin xyz="0 0 -0.125041" rpy="0 0 0"/><mass value="0.6763"/><inertia ixx="0.00605019" iyy="0.00605019" izz="0.000552312" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.125041" rpy="0 0 0"/><geometry><capsule radius="0.035" length="0.250082"/></geometry><material name="carbon"/></visual>
    <collision><origin xyz="0 0 -0.125041" rpy="0 0 0"/><geometry><capsule radius="0.035" length="0.250082"/></geometry></collision>
  </link>
  <joint name="j2n6s300_joint_4" type="revolute">
    <parent link="j2n6s300_link_3"/><child link="j2n6s300_link_4"/>
    <origin xyz="0 0 -0.0098" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="20" velocity="0.84"/>
  </joint>
  <link name="j2n6s300_link_5">
    <inertial><origin xyz="0 0 -0.0427817" rpy="0 0 0"/><mass value="0.426"/><inertia ixx="0.000970124" iyy="0.000970124" izz="0.000309276" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0427817" rpy="0 0 0"/><geometry><capsule radius="0.033" length="0.0855633"/></geometry><material name="carbon"/></visual>
    <collision><origin xyz="0 0 -0.0427817" rpy="0 0 0"/><geometry><capsule radius="0.033" length="0.0855633"/></geometry></collision>
  </link>
  <joint name="j2n6s300_joint_5" type="revolute">
    <parent link="j2n6s300_link_4"/><child link="j2n6s300_link_5"/>
    <origin xyz="0 0 -0.250082" rpy="1.0472 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="20" velocity="0.84"/>
  </joint>
  <link name="j2n6s300_link_6">
    <inertial><origin xyz="0 0 -0.0848908" rpy="0 0 0"/><mass value="0.426"/><inertia ixx="0.00212819" iyy="0.00212819" izz="0.000309276" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0213908" rpy="0 0 0"/><geometry><capsule radius="0.033" length="0.0427817"/></geometry><material name="carbon"/></visual>
    <collision><origin xyz="0 0 -0.0213908" rpy="0 0 0"/><geometry><capsule radius="0.033" length="0.0427817"/></geometry></collision>
  </link>
  <joint name="j2n6s300_joint_6" type="revolute">
    <parent link="j2n6s300_link_5"/><child link="j2n6s300_link_6"/>
    <origin xyz="0 0 -0.0855633" rpy="1.0472 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="20" velocity="0.84"/>
  </joint>
  <link name="j2n6s300_end_effector">
    <inertial><origin xyz="0 0 -0.11" rpy="0 0 0"/><mass value="0.66"/><inertia ixx="0.000902" iyy="0.000902" izz="0.000704" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.1"/></geometry><material name="carbon"/></visual>
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.1"/></geometry></collision>
  </link>
  <joint name="j2n6s300_joint_end_effector" type="fixed">
    <parent link="j2n6s300_link_6"/><child link="j2n6s300_end_effector"/>
    <origin xyz="0 0 -0.202782" rpy="3.14159 0 0"/>
  </joint>
  <link name="j2n6s300_pinch"/>
  <joint name="j2n6s300_joint_pinch" type="fixed">
    <parent link="j2n6s300_end_effector"/><child link="j2n6s300_pinch"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <link name="j2n6s300_thumb_proximal">
    <inertial><origin xyz="0 0 0.025" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="4.83333e-06" iyy="4.59333e-06" izz="1.09333e-06" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.05"/></geometry><material name="finger"/></visual>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.05"/></geometry></collision>
  </link>
  <link name="j2n6s300_thumb_distal">
    <inertial><origin xyz="0 0 0.02" rpy="0 0 0"/><mass value="0.015"/><inertia ixx="2.5e-06" iyy="2.32e-06" izz="8.2e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.04"/></geometry><material name="finger"/></visual>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.04"/></geometry></collision>
  </link>
  <joint name="j2n6s300_joint_thumb" type="revolute">
    <parent link="j2n6s300_end_effector"/><child link="j2n6s300_thumb_proximal"/>
    <origin xyz="0.03 0 -0.045" rpy="0 0.436332 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.3" effort="2" velocity="1"/>
  </joint>
  <joint name="j2n6s300_joint_thumb_tip" type="revolute">
    <parent link="j2n6s300_thumb_proximal"/><child link="j2n6s300_thumb_distal"/>
    <origin xyz="0 0 0.05" rpy="0 -0.436332 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="j2n6s300_finger_1_proximal">
    <inertial><origin xyz="0 0 0.025" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="4.83333e-06" iyy="4.59333e-06" izz="1.09333e-06" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.05"/></geometry><material name="finger"/></visual>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.05"/></geometry></collision>
  </link>
  <link name="j2n6s300_finger_1_distal">
    <inertial><origin xyz="0 0 0.02" rpy="0 0 0"/><mass value="0.015"/><inertia ixx="2.5e-06" iyy="2.32e-06" izz="8.2e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.04"/></geometry><material name="finger"/></visual>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.04"/></geometry></collision>
  </link>
  <joint name="j2n6s300_joint_finger_1" type="revolute">
    <parent link="j2n6s300_end_effector"/><child link="j2n6s300_finger_1_proximal"/>
    <origin xyz="-0.03 0.025 -0.045" rpy="0 0.436332 3.14159"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.3" effort="2" velocity="1"/>
  </joint>
  <joint name="j2n6s300_joint_finger_1_tip" type="revolute">
    <parent link="j2n6s300_finger_1_proximal"/><child link="j2n6s300_finger_1_distal"/>
    <origin xyz="0 0 0.05" rpy="0 -0.436332 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="j2n6s300_finger_2_proximal">
    <inertial><origin xyz="0 0 0.025" rpy="0 0 0"/><mass value="0.02"/><inertia ixx="4.83333e-06" iyy="4.59333e-06" izz="1.09333e-06" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.05"/></geometry><material name="finger"/></visual>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.05"/></geometry></collision>
  </link>
  <link name="j2n6s300_finger_2_distal">
    <inertial><origin xyz="0 0 0.02" rpy="0 0 0"/><mass value="0.015"/><inertia ixx="2.5e-06" iyy="2.32e-06" izz="8.2e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.04"/></geometry><material name="finger"/></visual>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.016 0.02 0.04"/></geometry></collision>
  </link>
  <joint name="j2n6s300_joint_finger_2" type="revolute">
    <parent link="j2n6s300_end_effector"/><child link="j2n6s300_finger_2_proximal"/>
    <origin xyz="-0.03 -0.025 -0.045" rpy="0 0.436332 3.14159"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.3" effort="2" velocity="1"/>
  </joint>
  <joint name="j2n6s300_joint_finger_2_tip" type="revolute">
    <parent link="j2n6s300_finger_2_proximal"/><child link="j2n6s300_finger_2_distal"/>
    <origin xyz="0 0 0.05" rpy="0 -0.436332 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
