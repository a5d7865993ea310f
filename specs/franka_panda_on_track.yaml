# Franka Emika Panda on a linear track (an eighth axis): the track slides along the base x axis, the
# arm stands on its carriage 0.1 m above the track's frame. Redundant twice over (eight joints, a full
# pose, a two-dimensional self-motion): the track and joint 7 of the arm are the free joints, and at
# each pair of values the Panda's closed form with joint 7 held (a spherical shoulder, axes 1, 2, 3
# meeting) gives every solution.
name: franka_panda_on_track
task: transform6d
description: Franka Emika Panda on a 3 m linear track (eighth axis), tool frame at the flange.
source: >-
  The arm: the Franka Control Interface documentation, "Robot and interface specifications",
  Denavit-Hartenberg parameters (Craig's convention) as in specs/franka_panda.yaml (a = [0, 0, 0,
  0.0825, -0.0825, 0, 0.088] m, d = [0.333, 0, 0.316, 0, 0.384, 0, 0] m, alpha = [0, -pi/2, pi/2,
  pi/2, -pi/2, pi/2, pi/2], flange 0.107 m along the last z axis), written here as its axes and
  offsets at q = 0 (hp form, the same numbers) with its joint limits from the same page. The track:
  an illustrative 3 m linear axis (travel 0 to 3 m along x) with a 0.1 m carriage, not a particular
  product.
hp:
  H: [[1, 0, 0], [0, 0, 1], [0, 1, 0], [0, 0, 1], [0, -1, 0], [0, 0, 1], [0, -1, 0], [0, 0, -1]]
  P: [[0, 0, 0], [0, 0, 0.433], [0, 0, 0], [0, 0, 0.316], [0.0825, 0, 0], [-0.0825, 0, 0.384], [0, 0, 0], [0.088, 0, 0], [0, 0, -0.107]]
  R_tool: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
joints:
  - {name: track, type: prismatic, limits: [0.0, 3.0]}
  - {name: panda_joint1, limits: [-2.8973, 2.8973]}
  - {name: panda_joint2, limits: [-1.7628, 1.7628]}
  - {name: panda_joint3, limits: [-2.8973, 2.8973]}
  - {name: panda_joint4, limits: [-3.0718, -0.0698]}
  - {name: panda_joint5, limits: [-2.8973, 2.8973]}
  - {name: panda_joint6, limits: [-0.0175, 3.7525]}
  - {name: panda_joint7, limits: [-2.8973, 2.8973]}
