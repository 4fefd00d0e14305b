# Imported by `sextic scenarios import motionbenchmaker` from table_under_pick_panda/scene0014.yaml and table_under_pick_panda/request0014.yaml
# (MotionBenchMaker, Chamzas et al., RA-L 2022, BSD-3-Clause). Lengths mm, angles rad, time s;
# the duration and the limits follow docs/motionbenchmaker.md, "Import".
name: table_under_pick_panda-0014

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
  start: [0.577555874821976, 1.618474650612017, 0.1803268469364511, -0.814188888030361, -2.896126299012758, 2.228712238577243, 0.4506098935185774]
  goal: [0.5141702565786798, 1.181659937842992, 0.23741478762155, -0.5744615044572426, -2.352910331849101, 2.821638701341903, -0.2034245444576787]
  duration: {min: 0.6000000000000001, max: 4.7}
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

scene: table_under_pick_panda-0014.scene

collision: fcl
collision_time: continuous
