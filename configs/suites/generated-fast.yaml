# issue #29's fast configuration alone: the SADE 0.9 + SLSQP (3 mm margin) row of
# generated-certify.yaml, the same label and seeds (so the same runs), for timing it on one thread:
#   taskset -c 1 build/bin/sextic bench configs/suites/generated-fast.yaml --threads 1 --out /tmp/fast
# (docs/performance.md, docs/comparison.md).
name: generated-fast
seed: 2024
seeds: 30
scenarios:
  - ../paper.yaml
  - ../generated/gen*.yaml
solvers:
  - {label: chain-sade0.9-slsqp-m3, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.9}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 3}]}}
budgets:
  - {max_evaluations: 1000}
