# The paper scenario with every registered solver (NLopt twice: two of its algorithm families).
name: paper
seed: 2024
seeds: 30
scenarios:
  - ../paper.yaml
solvers:
  - {label: ga, optimizer: ga}
  - {label: crs2, optimizer: crs2}
  - {label: isres, optimizer: isres}
  - {label: cobyla, optimizer: nlopt, options: {algorithm: LN_COBYLA, start: random}}
  - {label: slsqp, optimizer: nlopt, options: {algorithm: LD_SLSQP, start: random}}
  - {label: ipopt, optimizer: ipopt, options: {start: random}}
budgets:
  - {max_evaluations: 1000}
checkpoints: [100, 1000]
targets: [0.1, 0.01, 0.001]
