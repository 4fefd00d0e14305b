# The full comparison: the paper scenario and the 24 generated ones (configs/generated, from
# `sextic scenarios generate --count 24 --seed 7`), six solver configurations, 30 seeds each,
# 1000 evaluations per run.
name: generated
seed: 2024
seeds: 30
scenarios:
  - ../paper.yaml
  - ../generated/gen*.yaml
solvers:
  - {label: ga, optimizer: ga}
  - {label: ga-su, optimizer: ga, options: {selection: stochastic_uniform, population: 100, generations: 9}}
  - {label: crs2, optimizer: crs2}
  - {label: isres, optimizer: isres}
  - {label: cobyla, optimizer: nlopt, options: {algorithm: LN_COBYLA, start: random}}
  - {label: ipopt, optimizer: ipopt, options: {start: random}}
budgets:
  - {max_evaluations: 1000}
checkpoints: [100, 1000]
targets: [0.1, 0.01, 0.001]
