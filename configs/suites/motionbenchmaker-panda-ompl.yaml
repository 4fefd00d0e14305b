# OMPL's RRTConnect on every valid MotionBenchMaker Panda problem (349 of 350, the spherized Panda;
# docs/ompl.md, docs/motionbenchmaker.md): the planner's path fitted to each scenario's B-spline and
# judged by the same exact evaluation as every solver's, one seed, 3,000 evaluations per run (pose
# checks at 101 to one evaluation). Under a minute, where the optimizers' full suite takes half an hour.
name: motionbenchmaker-panda-ompl
seed: 2024
seeds: 1
scenarios:
  - ../motionbenchmaker/panda/bookshelf_small_panda/bookshelf_small_panda-*.yaml
  - ../motionbenchmaker/panda/bookshelf_tall_panda/bookshelf_tall_panda-*.yaml
  - ../motionbenchmaker/panda/bookshelf_thin_panda/bookshelf_thin_panda-*.yaml
  - ../motionbenchmaker/panda/box_panda/box_panda-*.yaml
  - ../motionbenchmaker/panda/cage_panda/cage_panda-*.yaml
  - ../motionbenchmaker/panda/table_pick_panda/table_pick_panda-*.yaml
  - ../motionbenchmaker/panda/table_under_pick_panda/table_under_pick_panda-*.yaml
solvers:
  # Extensions of at most 0.5 rad: OMPL's default range, a fifth of the joint space's extent (2.7 rad
  # for the Panda), left 8 of the 349 unsolved within the budget (docs/ompl.md, "Range").
  - {label: ompl-rrtconnect, optimizer: ompl, options: {planner: RRTConnect, planner.range: 0.5}}
budgets:
  - {max_evaluations: 3000}
checkpoints: [300, 3000]
