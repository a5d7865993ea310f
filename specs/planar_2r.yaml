# Planar 2R arm: two parallel revolute axes along z, links of 1.0 m and 0.6 m.
# Textbook closed form: q2 = ±acos((x² + y² − L1² − L2²)/(2·L1·L2)), then q1 by subproblem 1.
name: planar_2r
description: Planar two-link arm (L1 = 1.0 m, L2 = 0.6 m), position of the tip in the xy plane.
task: translation_xy2d
hp:
  H: [[0, 0, 1], [0, 0, 1]]
  P: [[0, 0, 0], [1.0, 0, 0], [0.6, 0, 0]]
joints:
  - {name: shoulder, type: revolute}
  - {name: elbow, type: revolute}
