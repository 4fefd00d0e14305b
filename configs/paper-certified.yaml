# The paper's experiment judged exactly: the FCL checker and continuous-time certification
# instead of the superquadric at 101 samples. Everything else as configs/paper.yaml.
name: paper-certified

robot:
  convention: modified        # Table 1 is modified (Craig) DH: a(i-1), alpha(i-1), d(i), offset(i)
  dh:
    - {a: 0,    alpha: 0,     d: 144, offset: 0}
    - {a: 0,    alpha: pi/2,  d: 0,   offset: -pi/2}
    - {a: -264, alpha: 0,     d: 0,   offset: 0}
    - {a: -236, alpha: 0,     d: 106, offset: -pi/2}
    - {a: 0,    alpha: pi/2,  d: 114, offset: 0}
    - {a: 0,    alpha: -pi/2, d: 67,  offset: 0}
  link_radius: 0              # the paper's straight arm, no safety margin

motion:
  start: [2*pi/5, pi/4, pi/2, 0, 0, 0]
  goal: [-pi/5, pi/4, pi/4, 0, pi/4, 0]
  duration: 10
  samples: 101

limits:
  velocity: 0.5               # rad/s, every joint
  acceleration: 0.4           # rad/s^2, every joint

fitness:
  n1: 1                       # weight of f_theta (rad)
  n2: 0.005                   # weight of f_c (mm)

obstacles:
  - {type: box, center: [-400, -200, 0], size: [300, 200, 500]}

bounds:                       # of G, every joint
  lower: -12e-5
  upper: 12e-5

collision: fcl                 # exact capsule-box distances
collision_time: continuous    # certify the whole of [0, T], not just the samples
certify_tolerance: 0.5

optimizer:
  name: ga
  options:
    population: 50
    generations: 0    # the budget's: 20 (990 evaluations) without one or at 1000, as the paper; whole generations within a larger one
    elite_count: 3
    crossover_fraction: 0.8
    selection: roulette
