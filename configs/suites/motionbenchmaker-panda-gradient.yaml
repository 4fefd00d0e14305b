# docs/performance.md's gradient row: Ipopt (penalty form) and NLopt's SLSQP on the first problem of
# each of the 7 MotionBenchMaker Panda sets (motionbenchmaker-panda-quick.yaml's scenarios), one seed,
# 3,000 evaluations per run; the row is the median `wall_seconds` per solver with `--threads 2`:
#   build/bin/sextic bench configs/suites/motionbenchmaker-panda-gradient.yaml --threads 2
name: motionbenchmaker-panda-gradient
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
  - {label: ipopt, optimizer: ipopt}
  - {label: slsqp, optimizer: nlopt, options: {algorithm: LD_SLSQP}}
budgets:
  - {max_evaluations: 3000}
