<?xml version="1.0"?>
<!-- A test robot written for this project (tests/robots): a tree, two legs from one pelvis,
     each with a hip (two revolute joints), a knee and a foot on fixed joints, and a fixed head
     link off the path. With tips="left_foot right_foot" it is a tree with two effectors. -->
<robot name="biped-tree">
  <link name="pelvis"/>
  <link name="torso"/>
  <link name="head"/>
  <link name="left_hip_yaw_link"/>
  <link name="left_thigh"/>
  <link name="left_shin"/>
  <link name="left_foot"/>
  <link name="right_hip_yaw_link"/>
  <link name="right_thigh"/>
  <link name="right_shin"/>
  <link name="right_foot"/>
  <joint name="waist" type="revolute">
    <parent link="pelvis"/>
    <child link="torso"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="neck" type="fixed">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0.5"/>
  </joint>
  <joint name="left_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="left_hip_yaw_link"/>
    <origin xyz="0 0.1 -0.05" rpy="0.1 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="1" velocity="1"/>
  </joint>
  <joint name="left_hip_pitch" type="revolute">
    <parent link="left_hip_yaw_link"/>
    <child link="left_thigh"/>
    <origin xyz="0 0 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="left_knee" type="revolute">
    <parent link="left_thigh"/>
    <child link="left_shin"/>
    <origin xyz="0 0 -0.4"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="1" velocity="1"/>
  </joint>
  <joint name="left_ankle" type="fixed">
    <parent link="left_shin"/>
    <child link="left_foot"/>
    <origin xyz="0.03 0 -0.42" rpy="0 -0.2 0.1"/>
  </joint>
  <joint name="right_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="right_hip_yaw_link"/>
    <origin xyz="0 -0.1 -0.05" rpy="-0.1 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="1" velocity="1"/>
  </joint>
  <joint name="right_hip_pitch" type="revolute">
    <parent link="right_hip_yaw_link"/>
    <child link="right_thigh"/>
    <origin xyz="0 0 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="right_knee" type="continuous">
    <parent link="right_thigh"/>
    <child link="right_shin"/>
    <origin xyz="0 0 -0.4"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="right_ankle" type="fixed">
    <parent link="right_shin"/>
    <child link="right_foot"/>
    <origin xyz="0.03 0 -0.42" rpy="0 -0.2 -0.1"/>
  </joint>
</robot>
