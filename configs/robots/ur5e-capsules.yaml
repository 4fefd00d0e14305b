# The Universal Robots UR5e (robots/ur5e.urdf) with its collision capsules and self-collision on, no obstacles:
# the robot for `sextic robot pairs configs/robots/ur5e-capsules.yaml --samples 20000`
# (docs/robots.md, "Which pairs to allow"). The motion is a placeholder.
name: ur5e-capsules

robot:
  urdf: ur5e.urdf
  base_link: base_link
  tip_link: flange
  self_collision: true

motion: {start: [0, -1.57, 0, -1.57, 0, 0], goal: [0.5, -1.57, 0, -1.57, 0, 0], duration: 10, samples: 11}
limits: {acceleration: 5}  # an assumption: the manufacturer publishes no joint accelerations
obstacles: []
bounds: {lower: -1e-4, upper: 1e-4}
