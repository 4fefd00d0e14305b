# Imported by `sextic scenarios import motionbenchmaker` from table_under_pick_panda/scene0012.yaml and table_under_pick_panda/request0012.yaml
# (MotionBenchMaker, Chamzas et al., RA-L 2022, BSD-3-Clause). Lengths mm, angles rad, time s;
# the duration and the limits follow docs/motionbenchmaker.md, "Import".
name: table_under_pick_panda-0012

robot:
  urdf: ../../../../data/motionbenchmaker/panda/panda_spherized.urdf
  base_link: panda_link0
  tip_link: panda_link8
  self_collision:
    # Allowed: the SRDF's disabled pairs and the scene's allowed-collision matrix.
    allowed:
      - [panda_link0, panda_link1]
      - [panda_link0, panda_link2]
      - [panda_link0, panda_link3]
      - [panda_link0, panda_link4]
      - [panda_link1, panda_link2]
      - [panda_link1, panda_link3]
      - [panda_link1, panda_link4]
      - [panda_link2, panda_link3]
      - [panda_link2, panda_link4]
      - [panda_link2, panda_link6]
      - [panda_link3, panda_link4]
      - [panda_link3, panda_link5]
      - [panda_link3, panda_link6]
      - [panda_link3, panda_link7]
      - [panda_link3, panda_link8]
      - [panda_link4, panda_link5]
      - [panda_link4, panda_link6]
      - [panda_link4, panda_link7]
      - [panda_link4, panda_link8]
      - [panda_link5, panda_link6]
      - [panda_link6, panda_link7]
      - [panda_link6, panda_link8]
      - [panda_link7, panda_link8]

motion:
  start: [0.3135073305940722, 1.70416859644191, -0.3631149323160493, -0.7230014150166278, -2.512597608097201, 2.346660107962084, 0.7153993794260678]
  goal: [-0.1141324414776869, 1.324121752191375, 0.6013464287858004, -0.4363774940874957, -2.608345092573337, 2.881903054615163, -0.31709308841215]
  duration: {min: 0.8, max: 4.7}
  samples: 101

limits:
  # Velocities from the URDF; accelerations Franka's published values ("Limits for Panda").
  acceleration: [15, 7.5, 10, 12.5, 15, 20, 20]

trajectory:
  type: bspline
  control_points: 8

fitness:
  n1: 1
  n2: 0.005
  # Infeasible points ranked by how far they are from feasible (docs/problem.md).
  infeasible: graded

scene: table_under_pick_panda-0012.scene

collision: fcl
collision_time: continuous
