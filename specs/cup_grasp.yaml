# The cup example, problem 1 of 3 (grasp): a UR5e whose gripper holds a cup from the side. The
# tool frame is the cup frame: 0.15 m out of the flange, its z (the cup's axis) along the flange's
# y. Grasping needs the full pose of the cup (transform6d): closed form, up to 8 solutions.
name: cup_grasp
task: transform6d
description: Cup example 1/3 on a UR5e, grasp the cup (full pose of the cup frame).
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
