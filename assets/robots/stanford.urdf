<?xml version="1.0"?>
<!-- rbot preset "stanford": an RRPRRR Stanford-type arm. Waist about z; shoulder about x at 0.4 m;
     a boom sliding along y (0 to 0.4 m; the wrist centre is 0.5 m from the shoulder at zero); a
     spherical wrist with axes z, x, y through the wrist centre (0, 0.5, 0.4); the tool 0.1 m beyond
     it along y. Joint frames keep the base orientation. -->
<robot name="Stanford arm">
  <link name="base">
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.04"/></geometry>
    </visual>
  </link>

  <joint name="waist" type="revolute">
    <parent link="base"/>
    <child link="column"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="2"/>
  </joint>
  <link name="column">
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.4"/></geometry>
    </visual>
  </link>

  <joint name="shoulder" type="revolute">
    <parent link="column"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="100" velocity="2"/>
  </joint>
  <link name="shoulder_link">
    <visual>
      <geometry><box size="0.16 0.2 0.16"/></geometry>
    </visual>
  </link>

  <joint name="boom" type="prismatic">
    <parent link="shoulder_link"/>
    <child link="boom_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.4" effort="200" velocity="0.5"/>
  </joint>
  <link name="boom_link">
    <visual>
      <origin xyz="0 0.2 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.6 0.06"/></geometry>
    </visual>
  </link>

  <joint name="wrist1" type="revolute">
    <parent link="boom_link"/>
    <child link="wrist_a"/>
    <origin xyz="0 0.5 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="3"/>
  </joint>
  <link name="wrist_a">
    <visual>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </visual>
  </link>

  <joint name="wrist2" type="revolute">
    <parent link="wrist_a"/>
    <child link="wrist_b"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="3"/>
  </joint>
  <link name="wrist_b">
    <visual>
      <geometry><sphere radius="0.04"/></geometry>
    </visual>
  </link>

  <joint name="wrist3" type="revolute">
    <parent link="wrist_b"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="3"/>
  </joint>
  <link name="flange">
    <visual>
      <origin xyz="0 0.05 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.1"/></geometry>
    </visual>
  </link>

  <joint name="tool_joint" type="fixed">
    <parent link="flange"/>
    <child link="tool"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
