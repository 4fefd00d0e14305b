<?xml version="1.0"?>
<!-- fuzz_urdf regression: the robot name unquoted (TinyXML 1, urdfdom's reader, takes it; tinyxml2 does not) and iiwa_joint_5 joining iiwa_link_5 to itself. -->
<!-- KUKA LBR iiwa 7 R800: kinematics, joint limits and collision capsules.
     Sources (every number):
     - Kinematics: KUKA, "LBR iiwa 7 R800, LBR iiwa 14 R820 Specifications"
       (https://www.kuka.com/-/media/kuka-downloads/imported/48ec812b1b2947898ac2598aff70abc0/spez_lbr_iiwa_en.pdf),
       the LBR iiwa 7 R800 dimension drawing: base to axis A2 0.340 m, A2 to A4 0.400 m, A4 to A6
       0.400 m, A6 to the flange 0.126 m; consecutive axes perpendicular and intersecting (standard
       DH with a = 0, d = 0.340, 0, 0.400, 0, 0.400, 0, 0.126 m,
       alpha = -pi/2, pi/2, pi/2, -pi/2, -pi/2, pi/2, 0). Joint i's origin (i >= 2) is
       TransZ(d_{i-1}) RotX(alpha_{i-1}).
     - Limits: the same document, "Axis data, LBR iiwa 7 R800": range of motion A1 +-170, A2 +-120,
       A3 +-170, A4 +-120, A5 +-170, A6 +-120, A7 +-175 deg; speed A1 98, A2 98, A3 100, A4 130,
       A5 140, A6 180, A7 180 deg/s (converted to rad and rad/s below). The efforts (176, 176, 110,
       110, 110, 40, 40 Nm) are the axes' maximum torques; Sextic does not read them. No joint
       accelerations are given: a scenario gives them under limits.acceleration.
     - Collision geometry: the manufacturer publishes none. Each link's <collision> cylinders (read
       by Sextic as capsules: the segment along the axis, inflated by the radius) and spheres are
       Sextic's own estimates enclosing the link's housing, sized from the published dimensions
       above and the data sheet's drawings; they are not the manufacturer's numbers (docs/robots.md). -->
<robot name=iiwa7>
  <link name="iiwa_link_0">
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.1"/></geometry></collision>
  </link>
  <link name="iiwa_link_1">
    <collision><origin xyz="0 0 0.16" rpy="0 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry></collision>
  </link>
  <link name="iiwa_link_2">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.085"/></geometry></collision>
  </link>
  <link name="iiwa_link_3">
    <collision><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.16"/></geometry></collision>
  </link>
  <link name="iiwa_link_4">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.075"/></geometry></collision>
  </link>
  <link name="iiwa_link_5">
    <collision><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><cylinder radius="0.065" length="0.16"/></geometry></collision>
  </link>
  <link name="iiwa_link_6">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <link name="iiwa_link_7">
    <collision><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.07"/></geometry></collision>
  </link>
  <link name="iiwa_link_ee"/>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/><child link="iiwa_link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.7104226669544429" effort="176"/>
  </joint>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/><child link="iiwa_link_2"/>
    <origin xyz="0 0 0.340" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.7104226669544429" effort="176"/>
  </joint>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/><child link="iiwa_link_3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.7453292519943295" effort="110"/>
  </joint>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/><child link="iiwa_link_4"/>
    <origin xyz="0 0 0.400" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="2.2689280275926285" effort="110"/>
  </joint>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_5"/><child link="iiwa_link_5"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="2.4434609527920612" effort="110"/>
  </joint>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/><child link="iiwa_link_6"/>
    <origin xyz="0 0 0.400" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="3.141592653589793" effort="40"/>
  </joint>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/><child link="iiwa_link_7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900767" upper="3.0543261909900767" velocity="3.141592653589793" effort="40"/>
  </joint>
  <joint name="iiwa_joint_ee" type="fixed">
    <parent link="iiwa_link_7"/><child link="iiwa_link_ee"/>
    <origin xyz="0 0 0.126" rpy="0 0 0"/>
  </joint>
</robot>
