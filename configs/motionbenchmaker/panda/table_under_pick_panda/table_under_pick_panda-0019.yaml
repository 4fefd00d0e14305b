# Imported by `sextic scenarios import motionbenchmaker` from table_under_pick_panda/scene0019.yaml and table_under_pick_panda/request0019.yaml
# (MotionBenchMaker, Chamzas et al., RA-L 2022, BSD-3-Clause). Lengths mm, angles rad, time s;
# the duration and the limits follow docs/motionbenchmaker.md, "Import".
name: table_under_pick_panda-0019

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
  start: [0.753848226903771, 1.7628, -0.7264737385353404, -1.050152920278182, -2.320924962951603, 2.268519037975376, 1.090186613493809]
  goal: [1.002520783801871, 1.069117168355634, -1.068849300360168, -1.427858024976397, -2.852595018518868, 2.699080696377276, 1.410965009721028]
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

scene: table_under_pick_panda-0019.scene

collision: fcl
collision_time: continuous
