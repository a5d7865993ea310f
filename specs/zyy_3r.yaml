# 3R ZYY arm, position only (modified DH, Craig): base yaw, shoulder and elbow pitch.
# Up to 4 solutions: reaching forwards or backwards (q1 or q1 + π), elbow up or down.
name: zyy_3r
description: 3R yaw-pitch-pitch arm (shoulder at 0.4 m, links 0.5 and 0.4 m), tool point position.
task: translation3d
dh:
  convention: modified
  alpha: [0, -1.5707963267948966, 0]
  a: [0, 0, 0.5]
  d: [0.4, 0, 0]
tool: {xyz: [0.4, 0, 0], rpy: [0, 0, 0]}
joints:
  - {name: yaw, type: revolute, limits: [-3.1416, 3.1416]}
  - {name: shoulder, type: revolute, limits: [-3.1416, 3.1416]}
  - {name: elbow, type: revolute, limits: [-3.1416, 3.1416]}
