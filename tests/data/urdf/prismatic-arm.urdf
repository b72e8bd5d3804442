<?xml version="1.0"?>
<!-- A test robot written for this project (tests/robots): a revolute base, a prismatic joint
     along a tilted, non-unit axis, a fixed bracket with a roll-pitch-yaw turn folded into the
     next joint, and a wrist. The fixed joint at the root puts the whole arm on a raised mount. -->
<robot name="prismatic-arm">
  <link name="world"/>
  <link name="mount"/>
  <link name="turret"/>
  <link name="boom"/>
  <link name="bracket"/>
  <link name="wrist"/>
  <link name="tool"/>
  <joint name="world_to_mount" type="fixed">
    <parent link="world"/>
    <child link="mount"/>
    <origin xyz="0.2 -0.1 0.35" rpy="0 0 0.7"/>
  </joint>
  <joint name="turn" type="revolute">
    <parent link="mount"/>
    <child link="turret"/>
    <origin xyz="0 0 0.15"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <joint name="extend" type="prismatic">
    <parent link="turret"/>
    <child link="boom"/>
    <origin xyz="0.05 0 0.1" rpy="0 -0.4 0"/>
    <axis xyz="2 0 1"/>
    <limit lower="0.1" upper="0.6" effort="50" velocity="0.3"/>
  </joint>
  <joint name="boom_to_bracket" type="fixed">
    <parent link="boom"/>
    <child link="bracket"/>
    <origin xyz="0.3 0.02 0" rpy="0.3 0.9 -1.2"/>
  </joint>
  <joint name="tilt" type="revolute">
    <parent link="bracket"/>
    <child link="wrist"/>
    <origin xyz="0.05 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="1"/>
  </joint>
  <joint name="wrist_to_tool" type="fixed">
    <parent link="wrist"/>
    <child link="tool"/>
    <origin xyz="0.12 0 0.03" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
