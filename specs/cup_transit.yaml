# The cup example, problem 2 of 3 (transit): carry the cup upright. Only the cup's axis is
# constrained, to the target's (direction3d, local z; m = 2 of 6 joints): four joints stay free, so
# the numeric solver returns one solution a call, nearest the seed (the current posture) first.
name: cup_transit
task: {type: direction3d, local_direction: [0, 0, 1]}
description: Cup example 2/3 on a UR5e, carry the cup upright (its axis along the target's).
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
