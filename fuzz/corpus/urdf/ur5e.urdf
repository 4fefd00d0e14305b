<?xml version="1.0"?>
<!-- Universal Robots UR5e: kinematics, joint limits and collision capsules.
     Sources (every number):
     - Kinematics: Universal Robots support article "Parameters for calculations of kinematics and
       dynamics" (https://www.universal-robots.com/how-tos-and-faqs/faq/ur-faq/parameters-for-calculations-of-kinematics-and-dynamics-45257/),
       UR5e table (standard DH convention):
         d     = 0.1625, 0, 0, 0.1333, 0.0997, 0.0996   m
         a     = 0, -0.425, -0.3922, 0, 0, 0           m
         alpha = pi/2, 0, 0, pi/2, -pi/2, 0            rad
       With T_i = RotZ(q_i) TransZ(d_i) TransX(a_i) RotX(alpha_i), joint i's origin (i >= 2) is
       TransZ(d_{i-1}) TransX(a_{i-1}) RotX(alpha_{i-1}): xyz = (a_{i-1}, 0, d_{i-1}),
       rpy = (alpha_{i-1}, 0, 0); the flange is TransZ(d_6).
     - Limits: UR5e technical specifications (data sheet): working range +-360 deg on every joint
       (+-2 pi rad), maximum speed 180 deg/s on every joint (pi rad/s). The efforts (150 Nm base,
       shoulder, elbow; 28 Nm wrists) are the values of Universal Robots' ROS description, not
       checked against the data sheet; Sextic does not read them.
       The data sheet gives no joint accelerations: a scenario gives them under limits.acceleration.
     - Collision geometry: the manufacturer publishes none. Each link's <collision> cylinders (read
       by Sextic as capsules: the segment along the axis, inflated by the radius) and spheres are
       Sextic's own estimates enclosing the link's housing, sized from the published dimensions
       above and the data sheet's drawings; they are not the manufacturer's numbers (docs/robots.md). -->
<robot name="ur5e">
  <link name="base_link">
    <collision><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><cylinder radius="0.075" length="0.09"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <collision><origin xyz="0 0 0.155" rpy="0 0 0"/><geometry><cylinder radius="0.075" length="0.13"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <collision><origin xyz="-0.2125 0 0.138" rpy="0 1.570796327 3.141592654"/><geometry><cylinder radius="0.06" length="0.325"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <collision><origin xyz="-0.2 0 0.01" rpy="0 1.570796327 3.141592654"/><geometry><cylinder radius="0.05" length="0.32"/></geometry></collision>
  </link>
  <link name="wrist_1_link">
    <collision><origin xyz="0 0 0.065" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.09"/></geometry></collision>
  </link>
  <link name="wrist_2_link">
    <collision><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.09"/></geometry></collision>
  </link>
  <link name="wrist_3_link">
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.08"/></geometry></collision>
  </link>
  <link name="flange"/>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.1625" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0 0.1333" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.0997" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <joint name="flange_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="flange"/>
    <origin xyz="0 0 0.0996" rpy="0 0 0"/>
  </joint>
</robot>
