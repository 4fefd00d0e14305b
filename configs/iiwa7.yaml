# A 7-DOF arm (KUKA LBR iiwa 14 proportions, standard DH, lengths in mm) moving past a box that
# blocks the quintic path: the joint-count point of the scaling benchmarks (docs/performance.md),
# and a scenario that plans like the paper's.
name: iiwa7

robot:
  convention: standard
  dh:
    - {a: 0, alpha: -pi/2, d: 360, offset: 0}
    - {a: 0, alpha: pi/2,  d: 0,   offset: 0}
    - {a: 0, alpha: pi/2,  d: 420, offset: 0}
    - {a: 0, alpha: -pi/2, d: 0,   offset: 0}
    - {a: 0, alpha: -pi/2, d: 400, offset: 0}
    - {a: 0, alpha: pi/2,  d: 0,   offset: 0}
    - {a: 0, alpha: 0,     d: 126, offset: 0}
  link_radius: 20

motion:
  start: [1.0, 0.7, 0, -1.2, 0, 0.9, 0]
  goal: [-1.0, 0.6, 0.3, -1.0, 0.3, 1.0, 0.5]
  duration: 10
  samples: 101

limits:
  velocity: 0.5
  acceleration: 0.4

fitness:
  n1: 1
  n2: 0.005

obstacles:
  - {type: box, center: [650, 0, 450], size: [150, 200, 300]}

bounds:
  lower: -12e-5
  upper: 12e-5

collision: superquadric
