<?xml version="1.0"?>
<!-- A test robot written for this project (tests/robots): an arm of three revolute joints (the
     third continuous) and a two-finger gripper linked like a Robotiq 2F: one leader,
     `finger_joint` on the left finger, and every other finger joint a mimic of it. With tips
     `left_tip` and `right_tip` it is a tree whose four coordinates are a1, a2, a3, finger_joint.
     Left finger: `finger_joint`, then `left_inner_finger_joint` (multiplier -1) on the same path,
     and `left_inner_knuckle_joint` (multiplier 1) on a link off every path. Right finger (its
     path does NOT contain the leader, yet its joints move with the leader's coordinate):
     `right_outer_knuckle_joint` (multiplier 1), `right_inner_finger_joint` (multiplier -1) and
     `right_pad_joint`, a mimic of a mimic: it follows `right_inner_finger_joint` with multiplier
     0.5 and offset 0.1, so q = 0.5·(-q_finger) + 0.1 = -0.5·q_finger + 0.1, and its limits
     narrow finger_joint's range from [0, 0.8] to [0, 0.7]. -->
<robot name="mimic-gripper">
  <link name="world"/>
  <link name="base"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="palm"/>
  <link name="left_outer_knuckle"/>
  <link name="left_outer_finger"/>
  <link name="left_inner_finger"/>
  <link name="left_tip"/>
  <link name="left_inner_knuckle"/>
  <link name="right_outer_knuckle"/>
  <link name="right_outer_finger"/>
  <link name="right_inner_finger"/>
  <link name="right_pad"/>
  <link name="right_tip"/>
  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.4"/>
  </joint>
  <joint name="a1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.15"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="1"/>
  </joint>
  <joint name="a2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.3" rpy="0.1 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="1.8" effort="10" velocity="1"/>
  </joint>
  <joint name="a3" type="continuous">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.3 0 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="link3_to_palm" type="fixed">
    <parent link="link3"/>
    <child link="palm"/>
    <origin xyz="0 0 0.1" rpy="0.2 0.3 -0.4"/>
  </joint>
  <joint name="finger_joint" type="revolute">
    <parent link="palm"/>
    <child link="left_outer_knuckle"/>
    <origin xyz="0 0.03 0.06"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" effort="1" velocity="1"/>
  </joint>
  <joint name="left_outer_knuckle_to_finger" type="fixed">
    <parent link="left_outer_knuckle"/>
    <child link="left_outer_finger"/>
    <origin xyz="0 0.03 0.05"/>
  </joint>
  <joint name="left_inner_finger_joint" type="revolute">
    <parent link="left_outer_finger"/>
    <child link="left_inner_finger"/>
    <origin xyz="0 0.01 0.04"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0" effort="1" velocity="1"/>
    <mimic joint="finger_joint" multiplier="-1" offset="0"/>
  </joint>
  <joint name="left_inner_finger_to_tip" type="fixed">
    <parent link="left_inner_finger"/>
    <child link="left_tip"/>
    <origin xyz="0 -0.005 0.03"/>
  </joint>
  <joint name="left_inner_knuckle_joint" type="revolute">
    <parent link="palm"/>
    <child link="left_inner_knuckle"/>
    <origin xyz="0 0.015 0.07"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" effort="1" velocity="1"/>
    <mimic joint="finger_joint" multiplier="1" offset="0"/>
  </joint>
  <joint name="right_outer_knuckle_joint" type="revolute">
    <parent link="palm"/>
    <child link="right_outer_knuckle"/>
    <origin xyz="0 -0.03 0.06" rpy="0 0 3.141592653589793"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" effort="1" velocity="1"/>
    <mimic joint="finger_joint" multiplier="1"/>
  </joint>
  <joint name="right_outer_knuckle_to_finger" type="fixed">
    <parent link="right_outer_knuckle"/>
    <child link="right_outer_finger"/>
    <origin xyz="0 0.03 0.05"/>
  </joint>
  <joint name="right_inner_finger_joint" type="revolute">
    <parent link="right_outer_finger"/>
    <child link="right_inner_finger"/>
    <origin xyz="0 0.01 0.04"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0" effort="1" velocity="1"/>
    <mimic joint="finger_joint" multiplier="-1"/>
  </joint>
  <joint name="right_pad_joint" type="revolute">
    <parent link="right_inner_finger"/>
    <child link="right_pad"/>
    <origin xyz="0 -0.002 0.02" rpy="0.3 0 0"/>
    <axis xyz="0 1 1"/>
    <limit lower="-0.25" upper="0.15" effort="1" velocity="1"/>
    <mimic joint="right_inner_finger_joint" multiplier="0.5" offset="0.1"/>
  </joint>
  <joint name="right_pad_to_tip" type="fixed">
    <parent link="right_pad"/>
    <child link="right_tip"/>
    <origin xyz="0 -0.005 0.03"/>
  </joint>
</robot>
