# Three-axis Cartesian gantry: x, y, z slides (the z slide pointing down) carrying a tool 0.12 m
# below and 0.03 m beside the z carriage. Task: the tool point (translation3d). One solution:
# linear equations in the three slide travels.
name: gantry_xyz
description: Three-axis Cartesian gantry with an offset tool, tool point only.
task: translation3d
chain:
  - {name: x, type: prismatic, xyz: [0, 0, 1.2], axis: [1, 0, 0], limits: [0, 1.5]}
  - {name: y, type: prismatic, xyz: [0, 0, 0], axis: [0, 1, 0], limits: [0, 1.0]}
  - {name: z, type: prismatic, xyz: [0, 0, 0], axis: [0, 0, -1], limits: [0, 0.6]}
tool: {xyz: [0.03, 0, -0.12], rpy: [3.141592653589793, 0, 0]}
