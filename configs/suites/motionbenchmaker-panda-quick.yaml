# A quick look at the MotionBenchMaker Panda problems (docs/motionbenchmaker.md, "Status"): the
# first problem of each of the 7 sets, one seed, four derivative-free solvers on the imported
# scenarios' graded fitness. 3,000 evaluations, and at most 60 s per run: certification of the
# near-misses an optimizer produces can take minutes today, and a run stopped by the clock says so
# (stop_reason max_seconds), which makes those runs depend on the machine.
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
  - {label: cmaes, optimizer: cmaes}
  # 62 generations of 47 children after the 50 of generation 0: 2,964 evaluations, the budget's whole
  # generations (its default of 20 would stop it at 990).
  - {label: ga, optimizer: ga, options: {generations: 62}}
  - {label: sade, optimizer: sade}
  - {label: crs2, optimizer: crs2}
budgets:
  - {max_evaluations: 3000, max_seconds: 60}
checkpoints: [300, 3000]
