# The KUKA LBR iiwa 7 (robots/iiwa7.urdf) with its collision capsules and self-collision on, no obstacles:
# the robot for `sextic robot pairs configs/robots/iiwa7-capsules.yaml --samples 20000`
# (docs/robots.md, "Which pairs to allow"). The motion is a placeholder.
name: iiwa7-capsules

robot:
  urdf: iiwa7.urdf
  base_link: iiwa_link_0
  tip_link: iiwa_link_ee
  self_collision: true

motion: {start: [0, 0, 0, 0, 0, 0, 0], goal: [0.5, 0, 0, 0, 0, 0, 0], duration: 10, samples: 11}
limits: {acceleration: 5}  # an assumption: the manufacturer publishes no joint accelerations
obstacles: []
bounds: {lower: -1e-4, upper: 1e-4}
