# The Franka Panda (configs/robots/panda.urdf) with its collision capsules (14: 9 on the arm's links, 5 on the hand and fingers) and
# self-collision, moving between two shelf compartments past the shelf's 10 boards
# (configs/scenes/shelf.scene): the real-robot point of the fitness benchmarks
# (docs/performance.md). configs/panda_shelf.yaml is the same motion with the arm as the polyline
# through the joint frames.
name: panda_shelf_capsules

robot:
  urdf: robots/panda.urdf
  base_link: panda_link0
  tip_link: panda_link8
  self_collision:
    # Never in contact over 20,000 random poses within the joint limits
    # (`sextic robot pairs configs/panda_shelf_capsules.yaml --samples 20000`), and the flange
    # (link7) against the forearm (link5): joined through the wrist, their capsules overlap near
    # joint 6's lower limit where the real housings do not (docs/robots.md).
    allowed:
      - [panda_link0, panda_link2]
      - [panda_link0, panda_link3]
      - [panda_link0, panda_link4]
      - [panda_link1, panda_link3]
      - [panda_link1, panda_link4]
      - [panda_link2, panda_link4]
      - [panda_link2, panda_link6]
      - [panda_link3, panda_link6]
      - [panda_link3, panda_link7]
      - [panda_link4, panda_link6]
      - [panda_link4, panda_link7]
      - [panda_link4, panda_link8]
      - [panda_link5, panda_link7]

motion:
  start: [0.9, 0.5, 0, -1.6, 0, 2.1, 0.8]
  goal: [-0.9, 0.3, 0, -1.9, 0, 2.2, 0.8]
  duration: 10
  samples: 101

limits:
  # Velocities come from the URDF; Franka's published accelerations ("Limits for Panda").
  acceleration: [15, 7.5, 10, 12.5, 15, 20, 20]

scene: scenes/shelf.scene

bounds:
  lower: -12e-5
  upper: 12e-5

collision: superquadric
