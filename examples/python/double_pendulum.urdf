<?xml version="1.0"?>
<!-- A double pendulum for examples/python/ilqr_swingup.py: two rods of 0.5 m hanging from a
     pivot 2 m above the ground, both revolute joints about the y axis (parallel), the
     centre of mass of each rod at its middle, a fixed tool frame at the end of the lower
     rod. At theta = (0, 0) the pendulum hangs straight down (gravity is -z); at
     theta = (pi, 0) it stands upright. Inertias of solid rods of radius 3 cm about their
     centres of mass (m l^2/12 + m r^2/4 across, m r^2/2 along). -->
<robot name="double_pendulum">
  <link name="base"/>
  <link name="upper_rod">
    <inertial>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.021058" ixy="0" ixz="0" iyy="0.021058" iyz="0" izz="0.00045"/>
    </inertial>
  </link>
  <link name="lower_rod">
    <inertial>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.016847" ixy="0" ixz="0" iyy="0.016847" iyz="0" izz="0.00036"/>
    </inertial>
  </link>
  <link name="tool"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_rod"/>
    <origin xyz="0 0 2.0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.3" upper="6.3" effort="30" velocity="20"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_rod"/>
    <child link="lower_rod"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.3" upper="6.3" effort="30" velocity="20"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="lower_rod"/>
    <child link="tool"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
  </joint>
</robot>
