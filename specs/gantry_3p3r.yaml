# 3P3R CNC gantry: x, y, z slides carrying a ZYZ spherical wrist; the tool points down, 0.1 m
# below the wrist centre. Two solutions (q5 = ±); the family q5 = 0 is singular (q4 + q6 fixed).
name: gantry_3p3r
description: Cartesian gantry with a ZYZ wrist, full pose.
task: transform6d
hp:
  H: [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 1], [0, 1, 0], [0, 0, 1]]
  P: [[0, 0, 0.5], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, -0.1]]
  R_tool: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
joints:
  - {name: x, type: prismatic, limits: [0, 1.0]}
  - {name: y, type: prismatic, limits: [0, 0.8]}
  - {name: z, type: prismatic, limits: [-0.4, 0.2]}
  - {name: a, type: revolute, limits: [-3.1416, 3.1416]}
  - {name: b, type: revolute, limits: [-3.1416, 3.1416]}
  - {name: c, type: revolute, limits: [-3.1416, 3.1416]}
