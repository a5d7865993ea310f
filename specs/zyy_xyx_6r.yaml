# 6R arm: ZYY shoulder and elbow, XYX spherical wrist 1.0 m out at q = 0, flange 0.1 m beyond.
# 8 solutions at generic poses: wrist-centre split, 3R position (4), XYX wrist (2).
name: zyy_xyx_6r
description: Six-axis elbow arm with a yaw-pitch-pitch arm and a roll-pitch-roll wrist.
task: transform6d
chain:
  - {name: j1, type: revolute, xyz: [0, 0, 0.4], axis: [0, 0, 1], limits: [-2.9, 2.9]}
  - {name: j2, type: revolute, xyz: [0, 0, 0], axis: [0, 1, 0], limits: [-2.2, 2.2]}
  - {name: j3, type: revolute, xyz: [0.5, 0, 0], axis: [0, 1, 0], limits: [-2.6, 2.6]}
  - {name: j4, type: revolute, xyz: [0.3, 0, 0], axis: [1, 0, 0], limits: [-3.1, 3.1]}
  - {name: j5, type: revolute, xyz: [0.2, 0, 0], axis: [0, 1, 0], limits: [-2.1, 2.1]}
  - {name: j6, type: revolute, xyz: [0, 0, 0], axis: [1, 0, 0], limits: [-6.3, 6.3]}
tool: {xyz: [0.1, 0, 0], rpy: [0, 0, 0]}
