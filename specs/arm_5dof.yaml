# Five-axis arm: a Puma-type waist, shoulder and elbow, then a roll-pitch wrist (roll along the
# forearm, pitch across it) whose axes meet at the wrist centre; the tool points along the forearm
# 0.1 m beyond it. Task: the tool point and its pointing direction (translation_direction5d), as
# for a torch or a drill. Up to 8 solutions: 4 arm postures times 2 wrists.
name: arm_5dof
description: Five-axis arm (RRR + roll-pitch wrist), tool point and direction.
task: {type: translation_direction5d, local_direction: [0, 0, 1]}
hp:
  H: [[0, 0, 1], [0, 1, 0], [0, 1, 0], [1, 0, 0], [0, 1, 0]]
  P: [[0, 0, 0.35], [0.05, 0, 0], [0, 0, 0.3], [0.3, 0, 0.035], [0, 0, 0], [0.1, 0, 0]]
  R_tool: [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]
joints:
  - {name: waist, limits: [-3.1416, 3.1416]}
  - {name: shoulder, limits: [-2.0, 2.0]}
  - {name: elbow, limits: [-2.5, 2.5]}
  - {name: roll, limits: [-3.1416, 3.1416]}
  - {name: pitch, limits: [-2.0, 2.0]}
