# SCARA with the numbers of an Epson LS6-602 class arm: arms of 325 mm and 275 mm, a 200 mm quill
# that moves down, a spline that turns the tool about the vertical. Task: tool point and its
# heading about z (translation_axis_angle4d). Two solutions (elbow left/right): the slide by
# projection on the vertical, planar 2R for the arms, the spline takes up the heading.
name: scara_ls6
description: Epson LS6-602 class SCARA (RRPR), position and heading.
source: "Epson LS6-B series specifications: arm lengths 325 + 275 mm, J3 stroke 200 mm, J1 +-132 deg, J2 +-150 deg"
task: {type: translation_axis_angle4d, axis: z}
chain:
  - {name: j1, xyz: [0, 0, 0.4], axis: [0, 0, 1], limits: [-2.3038, 2.3038]}
  - {name: j2, xyz: [0.325, 0, 0], axis: [0, 0, 1], limits: [-2.618, 2.618]}
  - {name: j3, type: prismatic, xyz: [0.275, 0, 0], axis: [0, 0, -1], limits: [0, 0.2]}
  - {name: j4, xyz: [0, 0, 0], axis: [0, 0, 1], limits: [-6.2832, 6.2832]}
tool: {xyz: [0, 0, -0.05], rpy: [3.141592653589793, 0, 0]}
