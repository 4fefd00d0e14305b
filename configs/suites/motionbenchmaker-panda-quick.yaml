# A quick look at the MotionBenchMaker Panda problems (docs/motionbenchmaker.md): the first problem
# of each of the 7 sets, one seed, on the imported scenarios' graded fitness, 3,000 evaluations per
# run (about 3 min on 2 cores).
name: motionbenchmaker-panda-quick
seed: 2024
seeds: 1
scenarios:
  - ../motionbenchmaker/panda/bookshelf_small_panda/bookshelf_small_panda-0001.yaml
  - ../motionbenchmaker/panda/bookshelf_tall_panda/bookshelf_tall_panda-0001.yaml
  - ../motionbenchmaker/panda/bookshelf_thin_panda/bookshelf_thin_panda-0001.yaml
  - ../motionbenchmaker/panda/box_panda/box_panda-0001.yaml
  - ../motionbenchmaker/panda/cage_panda/cage_panda-0001.yaml
  - ../motionbenchmaker/panda/table_pick_panda/table_pick_panda-0001.yaml
  - ../motionbenchmaker/panda/table_under_pick_panda/table_under_pick_panda-0001.yaml
solvers:
  # The recommended configuration first: OMPL's RRTConnect in joint space (edges certified in
  # continuous time), its path shortcut, fitted to the B-spline and timed within the limits, refitted
  # where the fit touches (docs/ompl.md); its pose checks count as evaluations, 101 to one.
  # Extensions of at most 0.5 rad: OMPL's default range, a fifth of the joint space's extent (2.7 rad
  # for the Panda), left 8 of the 349 unsolved within the budget (docs/ompl.md, "Range").
  - {label: ompl-rrtconnect, optimizer: ompl, options: {planner: RRTConnect, planner.range: 0.5}}
  # CMA-ES from the straight joint-space line (x = 0, the B-spline's S-curve from start to goal; its
  # population's first member).
  - {label: cmaes, optimizer: cmaes, options: {start: quintic}}
  # SADE from the same line for 70 % of the budget, then SLSQP from its best point.
  - label: sade-slsqp
    optimizer: chain
    options:
      stages:
        - {optimizer: sade, share: 0.7, start: quintic}
        - {optimizer: nlopt, algorithm: LD_SLSQP}
  # The paper's GA with the line in its initial population, and 62 generations of 47 children after
  # the 50 of generation 0: 2,964 evaluations, the budget's whole generations (its default of 20 would
  # stop it at 990).
  - {label: ga, optimizer: ga, options: {generations: 62, start: quintic}}
  - {label: sade, optimizer: sade, options: {start: quintic}}
  # CRS2 has no start point: its population is random in the bounds.
  - {label: crs2, optimizer: crs2}
budgets:
  - {max_evaluations: 3000}
checkpoints: [300, 3000]
