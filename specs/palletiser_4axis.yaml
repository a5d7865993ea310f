# Four-axis palletiser (an M-410 class layout, own round numbers): base yaw, shoulder and elbow
# about horizontal axes, and a wrist yaw. Two parallelograms keep the wrist housing level; in the
# model that is a passive joint on the forearm's end whose angle is -(shoulder + elbow) (a mimic
# joint), so the flange only ever turns about the vertical. Task: the flange point and its turn
# about z (translation_axis_angle4d). Up to four solutions (shoulder front/back x elbow up/down);
# the solution vectors list the passive joint too, at its coupled value.
name: palletiser_4axis
description: Four-axis palletiser with a level-keeping parallelogram (passive joint), point and yaw.
task: {type: translation_axis_angle4d, axis: z}
hp:
  H: [[0, 0, 1], [0, 1, 0], [0, 1, 0], [0, 1, 0], [0, 0, 1]]
  P: [[0, 0, 0.7], [0.3, 0, 0], [0, 0, 1.2], [1.3, 0, 0], [0.25, 0, 0], [0, 0, -0.2]]
  R_tool: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
joints:
  - {name: j1, limits: [-3.14, 3.14]}
  - {name: j2, limits: [-0.7, 1.4]}
  - {name: j3, limits: [-1.2, 1.0]}
  - {name: level, mimic: {joints: [j2, j3], multipliers: [-1, -1]}}
  - {name: j4, limits: [-6.28, 6.28]}
