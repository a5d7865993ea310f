# Planar 3R arm with position and heading: the heading fixes the wrist point, a 2R places it,
# the last joint takes up the heading.
name: planar_3r
description: Planar three-link arm (1.0, 0.8, 0.3 m), standard DH, task x, y and heading.
task: translation_xy_orientation3d
dh:
  convention: standard
  alpha: [0, 0, 0]
  a: [1.0, 0.8, 0.3]
  d: [0, 0, 0]
joints:
  - {name: j1, type: revolute, limits: [-3.1416, 3.1416]}
  - {name: j2, type: revolute, limits: [-2.8, 2.8]}
  - {name: j3, type: revolute, limits: [-3.1416, 3.1416]}
