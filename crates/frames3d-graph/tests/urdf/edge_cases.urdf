<?xml version="1.0"?>
<!-- Hand-written edge cases: a tree (two arms on one torso), every joint type the graph takes,
     axes of non-unit length and a zero axis, origins with all three of roll, pitch and yaw,
     joints listed before their parents, and no mimic joints. -->
<robot name="edge_cases">
  <link name="torso"/>
  <link name="left_shoulder"/>
  <link name="left_elbow"/>
  <link name="left_hand"/>
  <link name="right_shoulder"/>
  <link name="right_slide"/>
  <link name="right_hand"/>
  <link name="head"/>
  <link name="head_camera"/>
  <link name="stuck"/>
  <joint name="left_elbow_joint" type="revolute">
    <parent link="left_shoulder"/>
    <child link="left_elbow"/>
    <origin xyz="0.3 0 -0.1" rpy="0.3 -0.4 1.2"/>
    <axis xyz="0 3 4"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="left_shoulder_joint" type="continuous">
    <parent link="torso"/>
    <child link="left_shoulder"/>
    <origin xyz="0 0.25 0.5" rpy="1.5707963267948966 0 0"/>
    <axis xyz="1 1 1"/>
  </joint>
  <joint name="left_wrist" type="fixed">
    <parent link="left_elbow"/>
    <child link="left_hand"/>
    <origin xyz="0.2 0.01 0" rpy="-3.0 0.2 2.9"/>
  </joint>
  <joint name="right_shoulder_joint" type="revolute">
    <parent link="torso"/>
    <child link="right_shoulder"/>
    <origin xyz="0 -0.25 0.5" rpy="-1.5707963267948966 0.1 0"/>
    <axis xyz="0 0 -0.001"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="right_slide_joint" type="prismatic">
    <parent link="right_shoulder"/>
    <child link="right_slide"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.5 0.6 0.7"/>
    <axis xyz="2 0 -2"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="right_wrist" type="continuous">
    <parent link="right_slide"/>
    <child link="right_hand"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <joint name="neck" type="continuous">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0.8"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="head"/>
    <child link="head_camera"/>
    <origin xyz="0.05 0 0.1" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <joint name="zero_axis" type="revolute">
    <parent link="head"/>
    <child link="stuck"/>
    <origin xyz="0 0.1 0"/>
    <axis xyz="0 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
