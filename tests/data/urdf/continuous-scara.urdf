<?xml version="1.0"?>
<!-- A test robot written for this project (tests/robots): a SCARA-like arm whose shoulder,
     elbow and wrist are continuous joints (no limits), one with a skewed axis, one with no
     <axis> at all (URDF's default, the x-axis), and a prismatic quill between them. -->
<robot name="continuous-scara">
  <link name="base"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="quill"/>
  <link name="flange"/>
  <link name="tcp"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.4"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.35 0 0" rpy="0.05 -0.03 0"/>
    <axis xyz="0.1 0 1"/>
  </joint>
  <joint name="quill_slide" type="prismatic">
    <parent link="link2"/>
    <child link="quill"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.25" effort="100" velocity="0.5"/>
  </joint>
  <joint name="wrist" type="continuous">
    <parent link="quill"/>
    <child link="flange"/>
    <origin xyz="0 0 -0.05" rpy="0 1.5707963267948966 0"/>
  </joint>
  <joint name="flange_to_tcp" type="fixed">
    <parent link="flange"/>
    <child link="tcp"/>
    <origin xyz="0.02 0.01 0.08" rpy="3.141592653589793 0 0.25"/>
  </joint>
</robot>
