# The shipped robots in the shipped scenes (configs/robot-scenes, from
# scripts/generate_robot_scenes.sh; docs/robots.md, "Robot and scene problems"): 15 problems, the
# GA, two NLopt methods (CRS2, ISRES) and Ipopt, 10 seeds each, 1000 evaluations per run (a few
# minutes of CPU in all).
name: robot-scenes
seed: 2024
seeds: 10
scenarios:
  - ../robot-scenes/*.yaml
solvers:
  - {label: ga, optimizer: ga}
  - {label: crs2, optimizer: crs2}
  - {label: isres, optimizer: isres}
  - {label: ipopt, optimizer: ipopt, options: {start: random}}
budgets:
  - {max_evaluations: 1000}
checkpoints: [100, 1000]
targets: [0.1, 0.01, 0.001]
