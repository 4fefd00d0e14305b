# Imported by `sextic scenarios import motionbenchmaker` from table_under_pick_panda/scene0011.yaml and table_under_pick_panda/request0011.yaml
# (MotionBenchMaker, Chamzas et al., RA-L 2022, BSD-3-Clause). Lengths mm, angles rad, time s;
# the duration and the limits follow docs/motionbenchmaker.md, "Import".
name: table_under_pick_panda-0011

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
  start: [-0.3430427489091575, 1.7628, -1.145478207754498, -1.381674962134881, -2.032051852011221, 2.6177927818764, 1.30827352460826]
  goal: [-0.6198343069613653, 1.041621202795985, -1.15559333352975, -1.104495021059877, -2.897206616879473, 3.036965837074627, 1.455743073763694]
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

scene: table_under_pick_panda-0011.scene

collision: fcl
collision_time: continuous
