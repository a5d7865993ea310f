# The cup example, problem 3 of 3 (placing): the cup upright with its bottom (0.06 m below the cup
# frame, on its axis) on the table top z = 0: direction3d + plane, stacked (m = 3 of 6 joints),
# both on the cup-bottom frame, so solve() reads one pose (its rotation; the height is the table's).
name: cup_place
task:
  - {type: direction3d, local_direction: [0, 0, 1], local_point: [0, 0, -0.06]}
  - {type: plane, normal: [0, 0, 1], height: 0.0, local_point: [0, 0, -0.06]}
description: Cup example 3/3 on a UR5e, put the cup down upright on the table (z = 0).
source: UR5e geometry as in specs/ur5e.yaml (Universal Robots' published DH table).
dh:
  convention: standard
  alpha: [1.5707963267948966, 0, 0, 1.5707963267948966, -1.5707963267948966, 0]
  a: [0, -0.425, -0.3922, 0, 0, 0]
  d: [0.1625, 0, 0, 0.1333, 0.0997, 0.0996]
joints:
  - {name: shoulder_pan, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
  - {name: shoulder_lift, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
  - {name: elbow, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
  - {name: wrist_1, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
  - {name: wrist_2, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
  - {name: wrist_3, type: revolute, limits: [-6.283185307179586, 6.283185307179586]}
tool: {xyz: [0, 0, 0.15], rpy: [-1.5707963267948966, 0, 0]}
