# The runs docs/performance.md compares before and after a speed change ("Capsules and
# self-collision"): 9 scenarios x 4 solvers x 2 seeds, 300 evaluations each; compare two builds'
# runs.jsonl with scripts/compare_bench_runs.py.
name: speed-change-check
seed: 11
seeds: 2
scenarios:
  - ../paper.yaml
  - ../generated/gen01.yaml
  - ../generated/gen02.yaml
  - ../panda_shelf.yaml
  - ../panda_shelf_capsules.yaml
  - ../iiwa7.yaml
  - ../robot-scenes/iiwa7-shelf.yaml
  - ../robot-scenes/ur5e-bin.yaml
  - ../robot-scenes/panda-cage.yaml
solvers:
  - {label: ga, optimizer: ga}
  - {label: cobyla, optimizer: nlopt, options: {algorithm: LN_COBYLA, start: random}}
  - {label: slsqp, optimizer: nlopt, options: {algorithm: LD_SLSQP, start: random}}
  - {label: ipopt, optimizer: ipopt, options: {start: random}}
budgets:
  - {max_evaluations: 300}
