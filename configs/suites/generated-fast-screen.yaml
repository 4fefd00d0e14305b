# The screening behind docs/comparison.md's "How close the best comes": chains of a global stage
# (SADE or CMA-ES, its share of the budget) and an SLSQP polish (its clearance margin, mm) on the
# generated suite, 4 seeds each, 1000 evaluations:
#   build/bin/sextic bench configs/suites/generated-fast-screen.yaml --out /tmp/screen
#   scripts/overall_table.py /tmp/screen
name: generated-fast-screen
seed: 2024
seeds: 4
scenarios:
  - ../paper.yaml
  - ../generated/gen*.yaml
solvers:
  - {label: sade0.7-m3, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.7}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 3}]}}
  - {label: sade0.7-m4, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.7}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 4}]}}
  - {label: sade0.7-m5, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.7}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 5}]}}
  - {label: sade0.8-m3, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.8}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 3}]}}
  - {label: sade0.8-m4, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.8}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 4}]}}
  - {label: sade0.8-m5, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.8}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 5}]}}
  - {label: sade0.85-m3, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.85}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 3}]}}
  - {label: sade0.85-m4, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.85}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 4}]}}
  - {label: sade0.9-m2.5, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.9}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 2.5}]}}
  - {label: sade0.9-m3, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.9}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 3}]}}
  - {label: sade0.9-m3.5, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.9}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 3.5}]}}
  - {label: sade0.9-m4, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.9}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 4}]}}
  - {label: sade0.9-m5, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.9}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 5}]}}
  - {label: sade0.95-m3, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.95}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 3}]}}
  - {label: sade0.95-m4, optimizer: chain, options: {stages: [{optimizer: sade, share: 0.95}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 4}]}}
  - {label: cmaes0.8-m5, optimizer: chain, options: {stages: [{optimizer: cmaes, share: 0.8}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 5}]}}
  - {label: cmaes0.85-m4, optimizer: chain, options: {stages: [{optimizer: cmaes, share: 0.85}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 4}]}}
  - {label: cmaes0.85-m5, optimizer: chain, options: {stages: [{optimizer: cmaes, share: 0.85}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 5}]}}
  - {label: cmaes0.9-m3, optimizer: chain, options: {stages: [{optimizer: cmaes, share: 0.9}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 3}]}}
  - {label: cmaes0.9-m4, optimizer: chain, options: {stages: [{optimizer: cmaes, share: 0.9}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 4}]}}
  - {label: cmaes0.9-m5, optimizer: chain, options: {stages: [{optimizer: cmaes, share: 0.9}, {optimizer: nlopt, algorithm: LD_SLSQP, margin: 5}]}}
budgets:
  - {max_evaluations: 1000}
