<?xml version="1.0"?>
<!--
The reference rig of the seed paper (Table 1), written by the example
fit_reference_rig of crates/stewart-model (command in models/README.md).
Do not edit by hand: change the fit and rerun it. Figures and reasoning: models/README.md.
Layout: SymmetricLayout {
    base_radius: 0.5585194721890934,
    platform_radius: 0.6039665968858728,
    base_half_spacing: 0.11871195932279371,
    platform_half_spacing: 0.6400241379364755,
    pair_azimuth: 0.0,
    length_min: 0.5284335217785433,
    stroke: 0.22554767013305646,
    base_joint_range_axis1: 0.316479593931438,
    base_joint_range_axis2: 0.741519300838007,
    masses: LayoutMasses {
        base: 150.0,
        platform: 300.0,
        platform_size: [
            1.35,
            1.2,
            0.12,
        ],
        payload: 500.0,
        payload_size: [
            1.0,
            1.0,
            0.6,
        ],
        cylinder: 18.0,
        cylinder_radius: 0.045,
        rod: 7.0,
        rod_radius: 0.0175,
    },
}
-->
<robot name="stewart_reference_rig">
  <link name="base_link">
    <inertial>
      <origin xyz="0.000000000 0.000000000 -0.050000000" rpy="0 0 0"/>
      <mass value="150.000000"/>
      <inertia ixx="15.722200041" ixy="0.000000000" ixz="0.000000000" iyy="15.722200041" iyz="0.000000000" izz="31.194400081"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 -0.050000000" rpy="0 0 0"/>
      <geometry><box size="1.277038944 1.277038944 0.100000000"/></geometry>
    </visual>
  </link>
  <link name="platform">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.060000000" rpy="0 0 0"/>
      <mass value="300.000000"/>
      <inertia ixx="36.360000000" ixy="0.000000000" ixz="0.000000000" iyy="45.922500000" iyz="0.000000000" izz="81.562500000"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.060000000" rpy="0 0 0"/>
      <geometry><box size="1.350000000 1.200000000 0.120000000"/></geometry>
    </visual>
  </link>
  <link name="payload">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.420000000" rpy="0 0 0"/>
      <mass value="500.000000"/>
      <inertia ixx="56.666666667" ixy="0.000000000" ixz="0.000000000" iyy="56.666666667" iyz="0.000000000" izz="83.333333333"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.420000000" rpy="0 0 0"/>
      <geometry><box size="1.000000000 1.000000000 0.600000000"/></geometry>
    </visual>
  </link>
  <joint name="platform_float" type="floating">
    <origin xyz="0.000000000 0.000000000 0.616579491" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="base_link"/>
    <child link="platform"/>
  </joint>
  <joint name="payload_mount" type="fixed">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="platform"/>
    <child link="payload"/>
  </joint>
  <link name="leg1_cross">
  </link>
  <link name="leg1_cylinder">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <mass value="18.000000"/>
      <inertia ixx="0.220666579" ixy="0.000000000" ixz="0.000000000" iyy="0.220666579" iyz="0.000000000" izz="0.018225000"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045000" length="0.375548"/></geometry>
    </visual>
  </link>
  <link name="leg1_rod">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <mass value="7.000000"/>
      <inertia ixx="0.062358354" ixy="0.000000000" ixz="0.000000000" iyy="0.062358354" iyz="0.000000000" izz="0.001071875"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <geometry><cylinder radius="0.017500" length="0.325548"/></geometry>
    </visual>
  </link>
  <link name="leg1_rod_tip">
  </link>
  <link name="leg1_platform_anchor">
  </link>
  <joint name="leg1_u1" type="revolute">
    <origin xyz="0.554588616 -0.066147321 0.000000000" rpy="0.273595903784 0.000000000000 0.000000025239"/>
    <parent link="base_link"/>
    <child link="leg1_cross"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.316479594" upper="0.316479594" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg1_u2" type="revolute">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg1_cross"/>
    <child link="leg1_cylinder"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.741519301" upper="0.741519301" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg1_slide" type="prismatic">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg1_cylinder"/>
    <child link="leg1_rod"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.111965265" upper="0.113582405" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg1_tip" type="fixed">
    <origin xyz="0.000000000 0.000000000 0.640398787" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg1_rod"/>
    <child link="leg1_rod_tip"/>
  </joint>
  <joint name="leg1_platform_joint" type="fixed">
    <origin xyz="0.554588620 -0.239180084 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="platform"/>
    <child link="leg1_platform_anchor"/>
  </joint>
  <link name="leg2_cross">
  </link>
  <link name="leg2_cylinder">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <mass value="18.000000"/>
      <inertia ixx="0.220666579" ixy="0.000000000" ixz="0.000000000" iyy="0.220666579" iyz="0.000000000" izz="0.018225000"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045000" length="0.375548"/></geometry>
    </visual>
  </link>
  <link name="leg2_rod">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <mass value="7.000000"/>
      <inertia ixx="0.062358354" ixy="0.000000000" ixz="0.000000000" iyy="0.062358354" iyz="0.000000000" izz="0.001071875"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <geometry><cylinder radius="0.017500" length="0.325548"/></geometry>
    </visual>
  </link>
  <link name="leg2_rod_tip">
  </link>
  <link name="leg2_platform_anchor">
  </link>
  <joint name="leg2_u1" type="revolute">
    <origin xyz="0.554588616 0.066147321 0.000000000" rpy="0.273595903784 -0.000000000000 3.141592628351"/>
    <parent link="base_link"/>
    <child link="leg2_cross"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.316479594" upper="0.316479594" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg2_u2" type="revolute">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg2_cross"/>
    <child link="leg2_cylinder"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.741519301" upper="0.741519301" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg2_slide" type="prismatic">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg2_cylinder"/>
    <child link="leg2_rod"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.111965265" upper="0.113582405" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg2_tip" type="fixed">
    <origin xyz="0.000000000 0.000000000 0.640398787" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg2_rod"/>
    <child link="leg2_rod_tip"/>
  </joint>
  <joint name="leg2_platform_joint" type="fixed">
    <origin xyz="0.554588620 0.239180084 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="platform"/>
    <child link="leg2_platform_anchor"/>
  </joint>
  <link name="leg3_cross">
  </link>
  <link name="leg3_cylinder">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <mass value="18.000000"/>
      <inertia ixx="0.220666579" ixy="0.000000000" ixz="0.000000000" iyy="0.220666579" iyz="0.000000000" izz="0.018225000"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045000" length="0.375548"/></geometry>
    </visual>
  </link>
  <link name="leg3_rod">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <mass value="7.000000"/>
      <inertia ixx="0.062358354" ixy="0.000000000" ixz="0.000000000" iyy="0.062358354" iyz="0.000000000" izz="0.001071875"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <geometry><cylinder radius="0.017500" length="0.325548"/></geometry>
    </visual>
  </link>
  <link name="leg3_rod_tip">
  </link>
  <link name="leg3_platform_anchor">
  </link>
  <joint name="leg3_u1" type="revolute">
    <origin xyz="-0.220009047 0.513361490 0.000000000" rpy="0.273595903784 0.000000000000 2.094395127632"/>
    <parent link="base_link"/>
    <child link="leg3_cross"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.316479594" upper="0.316479594" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg3_u2" type="revolute">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg3_cross"/>
    <child link="leg3_cylinder"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.741519301" upper="0.741519301" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg3_slide" type="prismatic">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg3_cylinder"/>
    <child link="leg3_rod"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.111965265" upper="0.113582405" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg3_tip" type="fixed">
    <origin xyz="0.000000000 0.000000000 0.640398787" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg3_rod"/>
    <child link="leg3_rod_tip"/>
  </joint>
  <joint name="leg3_platform_joint" type="fixed">
    <origin xyz="-0.070158281 0.599877876 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="platform"/>
    <child link="leg3_platform_anchor"/>
  </joint>
  <link name="leg4_cross">
  </link>
  <link name="leg4_cylinder">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <mass value="18.000000"/>
      <inertia ixx="0.220666579" ixy="0.000000000" ixz="0.000000000" iyy="0.220666579" iyz="0.000000000" izz="0.018225000"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045000" length="0.375548"/></geometry>
    </visual>
  </link>
  <link name="leg4_rod">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <mass value="7.000000"/>
      <inertia ixx="0.062358354" ixy="0.000000000" ixz="0.000000000" iyy="0.062358354" iyz="0.000000000" izz="0.001071875"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <geometry><cylinder radius="0.017500" length="0.325548"/></geometry>
    </visual>
  </link>
  <link name="leg4_rod_tip">
  </link>
  <link name="leg4_platform_anchor">
  </link>
  <joint name="leg4_u1" type="revolute">
    <origin xyz="-0.334579568 0.447214169 0.000000000" rpy="0.273595903784 -0.000000000000 -1.047197576435"/>
    <parent link="base_link"/>
    <child link="leg4_cross"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.316479594" upper="0.316479594" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg4_u2" type="revolute">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg4_cross"/>
    <child link="leg4_cylinder"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.741519301" upper="0.741519301" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg4_slide" type="prismatic">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg4_cylinder"/>
    <child link="leg4_rod"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.111965265" upper="0.113582405" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg4_tip" type="fixed">
    <origin xyz="0.000000000 0.000000000 0.640398787" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg4_rod"/>
    <child link="leg4_rod_tip"/>
  </joint>
  <joint name="leg4_platform_joint" type="fixed">
    <origin xyz="-0.484430339 0.360697792 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="platform"/>
    <child link="leg4_platform_anchor"/>
  </joint>
  <link name="leg5_cross">
  </link>
  <link name="leg5_cylinder">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <mass value="18.000000"/>
      <inertia ixx="0.220666579" ixy="0.000000000" ixz="0.000000000" iyy="0.220666579" iyz="0.000000000" izz="0.018225000"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045000" length="0.375548"/></geometry>
    </visual>
  </link>
  <link name="leg5_rod">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <mass value="7.000000"/>
      <inertia ixx="0.062358354" ixy="0.000000000" ixz="0.000000000" iyy="0.062358354" iyz="0.000000000" izz="0.001071875"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <geometry><cylinder radius="0.017500" length="0.325548"/></geometry>
    </visual>
  </link>
  <link name="leg5_rod_tip">
  </link>
  <link name="leg5_platform_anchor">
  </link>
  <joint name="leg5_u1" type="revolute">
    <origin xyz="-0.334579568 -0.447214169 0.000000000" rpy="0.273595903784 0.000000000000 -2.094395077155"/>
    <parent link="base_link"/>
    <child link="leg5_cross"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.316479594" upper="0.316479594" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg5_u2" type="revolute">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg5_cross"/>
    <child link="leg5_cylinder"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.741519301" upper="0.741519301" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg5_slide" type="prismatic">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg5_cylinder"/>
    <child link="leg5_rod"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.111965265" upper="0.113582405" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg5_tip" type="fixed">
    <origin xyz="0.000000000 0.000000000 0.640398787" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg5_rod"/>
    <child link="leg5_rod_tip"/>
  </joint>
  <joint name="leg5_platform_joint" type="fixed">
    <origin xyz="-0.484430339 -0.360697792 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="platform"/>
    <child link="leg5_platform_anchor"/>
  </joint>
  <link name="leg6_cross">
  </link>
  <link name="leg6_cylinder">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <mass value="18.000000"/>
      <inertia ixx="0.220666579" ixy="0.000000000" ixz="0.000000000" iyy="0.220666579" iyz="0.000000000" izz="0.018225000"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.187773835" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045000" length="0.375548"/></geometry>
    </visual>
  </link>
  <link name="leg6_rod">
    <inertial>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <mass value="7.000000"/>
      <inertia ixx="0.062358354" ixy="0.000000000" ixz="0.000000000" iyy="0.062358354" iyz="0.000000000" izz="0.001071875"/>
    </inertial>
    <visual>
      <origin xyz="0.000000000 0.000000000 0.477624951" rpy="0 0 0"/>
      <geometry><cylinder radius="0.017500" length="0.325548"/></geometry>
    </visual>
  </link>
  <link name="leg6_rod_tip">
  </link>
  <link name="leg6_platform_anchor">
  </link>
  <joint name="leg6_u1" type="revolute">
    <origin xyz="-0.220009047 -0.513361490 0.000000000" rpy="0.273595903784 -0.000000000000 1.047197525958"/>
    <parent link="base_link"/>
    <child link="leg6_cross"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.316479594" upper="0.316479594" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg6_u2" type="revolute">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg6_cross"/>
    <child link="leg6_cylinder"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.741519301" upper="0.741519301" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg6_slide" type="prismatic">
    <origin xyz="0.000000000 0.000000000 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg6_cylinder"/>
    <child link="leg6_rod"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.111965265" upper="0.113582405" effort="100000" velocity="10"/>
  </joint>
  <joint name="leg6_tip" type="fixed">
    <origin xyz="0.000000000 0.000000000 0.640398787" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="leg6_rod"/>
    <child link="leg6_rod_tip"/>
  </joint>
  <joint name="leg6_platform_joint" type="fixed">
    <origin xyz="-0.070158281 -0.599877876 0.000000000" rpy="0.000000000000 -0.000000000000 0.000000000000"/>
    <parent link="platform"/>
    <child link="leg6_platform_anchor"/>
  </joint>
</robot>
