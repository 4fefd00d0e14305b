<?xml version="1.0"?>
<!-- Franka Emika Panda: kinematics, joint limits and collision capsules.
     Sources (every number):
     - Kinematics: Franka Control Interface documentation, "Robot and interface specifications"
       (https://frankaemika.github.io/docs/control_parameters.html), section "Denavit-Hartenberg
       parameters" (Craig's modified convention):
         a    = 0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0 (flange)          m
         d    = 0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107 (flange)         m
         alpha= 0, -pi/2, pi/2, pi/2, -pi/2, pi/2, pi/2, 0              rad
       Each joint origin below is RotX(alpha_{i-1}) TransX(a_{i-1}) TransZ(d_i):
       xyz = (a_{i-1}, -d_i sin alpha_{i-1}, d_i cos alpha_{i-1}), rpy = (alpha_{i-1}, 0, 0).
     - Limits: the same page, section "Limits for Panda" (joint space):
         q_max     = 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973   rad
         q_min     = -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973 rad
         qdot_max  = 2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100   rad/s
         qddot_max = 15, 7.5, 10, 12.5, 15, 20, 20   rad/s^2 (URDF has no field for it: a scenario
                     gives it under limits.acceleration, as configs/panda_shelf.yaml does)
       The efforts (87 Nm joints 1-4, 12 Nm joints 5-7) are that section's tau_j_max; Sextic does
       not read them.
     Written for Sextic from those tables.
     - Collision geometry: the manufacturer publishes none. Each link's <collision> cylinders (read
       by Sextic as capsules: the segment along the axis, inflated by the radius) and spheres are
       Sextic's own estimates enclosing the link's housing, sized from the published dimensions
       above and the data sheet's drawings; they are not the manufacturer's numbers (docs/robots.md).
     - The hand and fingers (panda_hand, panda_leftfinger, panda_rightfinger, fixed beyond the flange
       panda_link8, which carries none): their joints' origins are those of MotionBenchMaker's Panda
       (data/motionbenchmaker/panda/panda_spherized.urdf, BSD-3-Clause, data/motionbenchmaker/README.md),
       the fingers fixed open as there; each capsule sweeps one row of that model's collision spheres
       (the hand's three rows of six, 28, 26 and 24 mm, at z = 10, 30, 50 mm, y from -75 to 75 mm; each
       finger's two 12 mm spheres), so it encloses them. -->
<robot name="panda">
  <link name="panda_link0">
    <collision><origin xyz="0 0 0.095" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.09"/></geometry></collision>
  </link>
  <link name="panda_link1">
    <collision><origin xyz="0 0 -0.095" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.19"/></geometry></collision>
  </link>
  <link name="panda_link2">
    <collision><origin xyz="0 -0.08 0" rpy="0 1.570796327 -1.570796327"/><geometry><cylinder radius="0.07" length="0.16"/></geometry></collision>
  </link>
  <link name="panda_link3">
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><cylinder radius="0.065" length="0.1"/></geometry></collision>
  </link>
  <link name="panda_link4">
    <collision><origin xyz="-0.04125 0 0" rpy="0 1.570796327 3.141592654"/><geometry><cylinder radius="0.065" length="0.0825"/></geometry></collision>
  </link>
  <link name="panda_link5">
    <collision><origin xyz="0 0 -0.16" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.2"/></geometry></collision>
    <collision><origin xyz="0 0.08 -0.145" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.17"/></geometry></collision>
  </link>
  <link name="panda_link6">
    <collision><origin xyz="0.044 0 0" rpy="0 1.570796327 0"/><geometry><cylinder radius="0.055" length="0.088"/></geometry></collision>
  </link>
  <link name="panda_link7">
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.11"/></geometry></collision>
  </link>
  <link name="panda_link8"/>
  <!-- The Franka Hand: three rows of capsules across its width (the hand frame's y), the fingers one
       capsule each, fixed open as in MotionBenchMaker's model (see the header). -->
  <link name="panda_hand">
    <collision><origin xyz="0 0 0.01" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.028" length="0.15"/></geometry></collision>
    <collision><origin xyz="0 0 0.03" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.026" length="0.15"/></geometry></collision>
    <collision><origin xyz="0 0 0.05" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.024" length="0.15"/></geometry></collision>
  </link>
  <link name="panda_leftfinger">
    <collision><origin xyz="0 0.0115 0.033" rpy="0.3080527810237764 0 0"/><geometry><cylinder radius="0.012" length="0.02308679276123039"/></geometry></collision>
  </link>
  <link name="panda_rightfinger">
    <collision><origin xyz="0 -0.0115 0.033" rpy="-0.3080527810237764 0 0"/><geometry><cylinder radius="0.012" length="0.02308679276123039"/></geometry></collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/><child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.1750" effort="87"/>
  </joint>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/><child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.1750" effort="87"/>
  </joint>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/><child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.1750" effort="87"/>
  </joint>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/><child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.1750" effort="87"/>
  </joint>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/><child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.6100" effort="12"/>
  </joint>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/><child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.6100" effort="12"/>
  </joint>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/><child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.6100" effort="12"/>
  </joint>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/><child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/><child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.785398163397"/>
  </joint>
  <joint name="panda_finger_joint1" type="fixed">
    <parent link="panda_hand"/><child link="panda_leftfinger"/>
    <origin xyz="0 0.065 0.0584" rpy="0 0 0"/>
  </joint>
  <joint name="panda_finger_joint2" type="fixed">
    <parent link="panda_hand"/><child link="panda_rightfinger"/>
    <origin xyz="0 -0.065 0.0584" rpy="0 0 0"/>
  </joint>
</robot>
