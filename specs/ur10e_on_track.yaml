# Universal Robots UR10e on a linear track (a seventh axis): the track slides along the base x
# axis, the arm stands on its carriage 0.25 m above the track's frame. Redundant (seven joints, a
# full pose): the track is the free joint, and at each track position the UR10e's own closed form
# (three parallel axes 2 ∥ 3 ∥ 4, axes 5 and 6 meeting) gives every solution.
name: ur10e_on_track
task: transform6d
description: UR10e on a 4 m linear track (seventh axis), tool frame at the flange.
source: >-
  The arm: Universal Robots' UR10e DH table (specs/ur10e.yaml: alpha = [pi/2, 0, 0, pi/2, -pi/2, 0],
  a = [0, -0.6127, -0.57155, 0, 0, 0] m, d = [0.1807, 0, 0, 0.17415, 0.11985, 0.11655] m), written
  here as its axes and offsets at q = 0 (hp form, the same numbers). The track: an illustrative 4 m
  seventh-axis track (travel 0 to 4 m along x) with a 0.25 m carriage, not a particular product.
  Joint ranges of the arm: +-2 pi (the UR manual).
hp:
  H: [[1, 0, 0], [0, 0, 1], [0, -1, 0], [0, -1, 0], [0, -1, 0], [0, 0, -1], [0, -1, 0]]
  P: [[0, 0, 0], [0, 0, 0.25], [0, 0, 0.1807], [-0.6127, 0, 0], [-0.57155, 0, 0], [0, -0.17415, 0], [0, 0, -0.11985], [0, -0.11655, 0]]
  R_tool: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
joints:
  - {name: track, type: prismatic, limits: [0.0, 4.0]}
  - {name: shoulder_pan, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
  - {name: shoulder_lift, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
  - {name: elbow, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
  - {name: wrist_1, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
  - {name: wrist_2, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
  - {name: wrist_3, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
