<?xml version="1.0"?>
<!-- A test robot written for this project (tests/robots): a serial arm of six movable joints,
     three of them mimic joints ON the path to the tip `tool`, so the chain has three coordinates
     (wrist, shoulder, elbow) for six joints. `swivel`, the first joint, mimics `wrist`, the last
     one, with the default multiplier and offset (1, 0): a follower before its leader. `elbow2`
     mimics `elbow` with multiplier -0.5 and offset 0.3 (its own limits, mapped back through the
     negative multiplier, narrow the elbow's range to [-1.4, 1.8]). The prismatic `slide` mimics
     the revolute `shoulder` (multiplier 0.05 m/rad, offset 0.01 m; its limits narrow the
     shoulder's range to [-0.2, 1.2]). A fixed root mount and a fixed bracket carry
     roll-pitch-yaw turns, and `elbow2` and `slide` have tilted, non-unit axes. -->
<robot name="mimic-arm">
  <link name="world"/>
  <link name="base"/>
  <link name="swivel_link"/>
  <link name="upper_arm"/>
  <link name="forearm"/>
  <link name="forearm2"/>
  <link name="bracket"/>
  <link name="slider"/>
  <link name="wrist_link"/>
  <link name="tool"/>
  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0.1 0.05 0.2" rpy="0.2 -0.1 0.5"/>
  </joint>
  <joint name="swivel" type="revolute">
    <parent link="base"/>
    <child link="swivel_link"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.2" effort="10" velocity="1"/>
    <mimic joint="wrist"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="swivel_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.2" rpy="0 0 0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.35 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="2.2" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow2" type="revolute">
    <parent link="forearm"/>
    <child link="forearm2"/>
    <origin xyz="0.25 0 0.02" rpy="0.4 0 0"/>
    <axis xyz="0 1 1"/>
    <limit lower="-0.6" upper="1.0" effort="10" velocity="1"/>
    <mimic joint="elbow" multiplier="-0.5" offset="0.3"/>
  </joint>
  <joint name="forearm_to_bracket" type="fixed">
    <parent link="forearm2"/>
    <child link="bracket"/>
    <origin xyz="0.1 0 0" rpy="0.3 0.9 -1.2"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="bracket"/>
    <child link="slider"/>
    <origin xyz="0.02 0 0.01"/>
    <axis xyz="2 0 1"/>
    <limit lower="0" upper="0.07" effort="50" velocity="0.3"/>
    <mimic joint="shoulder" multiplier="0.05" offset="0.01"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="slider"/>
    <child link="wrist_link"/>
    <origin xyz="0.04 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="5" velocity="1"/>
  </joint>
  <joint name="wrist_to_tool" type="fixed">
    <parent link="wrist_link"/>
    <child link="tool"/>
    <origin xyz="0.08 0 0.02" rpy="0 1.2 0"/>
  </joint>
</robot>
