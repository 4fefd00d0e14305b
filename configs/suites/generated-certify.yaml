# docs/comparison.md's certification rows: the chain of the pagmo suite beside chains whose SLSQP
# polish keeps a clearance margin at the samples (the penalty form's `margin`, mm), so that fewer
# final trajectories graze obstacles between samples, and a chain whose polish is a tenth of the
# budget (issue #29's fast configuration). The paper scenario and the 24 generated ones, 30 seeds
# each, 1000 evaluations per run.
name: generated-certify
seed: 2024
seeds: 30
scenarios:
  - ../paper.yaml
  - ../generated/gen*.yaml
solvers:
  - {label: chain-cmaes-slsqp, optimizer: chain, options: {stages: [{optimizer: cmaes, share: 0.7}, {optimizer: nlopt, algorithm: LD_SLSQP}]}}
  - {label: chain-sade-slsqp-m3, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.7}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 3}]}}
  - {label: chain-sade-slsqp-m5, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.5}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 5}]}}
  - {label: chain-sade0.9-slsqp-m3, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.9}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 3}]}}
budgets:
  - {max_evaluations: 1000}
checkpoints: [100, 1000]
targets: [0.1, 0.01, 0.001]
