# OMPL's RRTConnect as a chain's first stage on every valid MotionBenchMaker Panda problem (349 of
# 350, the spherized Panda; docs/ompl.md, "In a chain"): its fitted point handed to CMA-ES (a small
# step around it) or to the paper's GA (the point in its initial population), against RRTConnect
# alone. One seed, 3,000 evaluations per run; the planner may use 90 % of them and stops at its first
# path, the second stage takes the rest. About 20 minutes on 2 cores.
name: motionbenchmaker-panda-ompl-chains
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
  - {label: ompl-rrtconnect, optimizer: ompl, options: {planner: RRTConnect, planner.range: 0.5}}
  - label: ompl-cmaes
    optimizer: chain
    options:
      stages:
        - {optimizer: ompl, share: 0.9, planner: RRTConnect, planner.range: 0.5}
        # sigma0 is in the unit box: 0.02 of each control point's range around the fitted point.
        - {optimizer: cmaes, sigma0: 0.02}
  - label: ompl-ga
    optimizer: chain
    options:
      stages:
        - {optimizer: ompl, share: 0.9, planner: RRTConnect, planner.range: 0.5}
        - {optimizer: ga}
budgets:
  - {max_evaluations: 3000}
checkpoints: [300, 3000]
