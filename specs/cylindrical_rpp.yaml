# Cylindrical robot (a three-axis positioner): a turntable, a vertical column slide and a radial arm
# slide, with a gripper offset 40 mm sideways and 60 mm down from the arm's end. Task: the gripper
# point (translation3d). Two solutions: the radial slide on either side of the column (one of them
# outside the slide's range for most targets); the vertical slide by projection on the axis.
name: cylindrical_rpp
description: Cylindrical RPP positioner with an offset gripper, gripper point.
task: translation3d
chain:
  - {name: turn, xyz: [0, 0, 0.2], axis: [0, 0, 1], limits: [-3.1416, 3.1416]}
  - {name: lift, type: prismatic, xyz: [0, 0, 0], axis: [0, 0, 1], limits: [0, 0.8]}
  - {name: reach, type: prismatic, xyz: [0.15, 0, 0], axis: [1, 0, 0], limits: [0, 0.6]}
tool: {xyz: [0, 0.04, -0.06]}
