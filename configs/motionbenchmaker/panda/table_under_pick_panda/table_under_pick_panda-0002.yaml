# Imported by `sextic scenarios import motionbenchmaker` from table_under_pick_panda/scene0002.yaml and table_under_pick_panda/request0002.yaml
# (MotionBenchMaker, Chamzas et al., RA-L 2022, BSD-3-Clause). Lengths mm, angles rad, time s;
# the duration and the limits follow docs/motionbenchmaker.md, "Import".
name: table_under_pick_panda-0002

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
  start: [1.307107697677812, 1.565612844656995, -0.7274155799634001, -1.169922008703437, -2.270892258103147, 2.368675112320406, 0.9924072357751265]
  goal: [1.132305552402944, 1.223988040826208, -1.165396639539503, -0.6944558895270753, -2.09396970723537, 3.161979639912687, 0.7850940635250796]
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

scene: table_under_pick_panda-0002.scene

collision: fcl
collision_time: continuous
