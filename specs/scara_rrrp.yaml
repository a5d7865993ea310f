# SCARA whose vertical slide comes last (RRRP: the quill moves the gripper after the wrist turn),
# with a gripper offset 30 mm from the quill axis. Task: position and heading about z. Two
# solutions: the heading fixes where the wrist axis must be, planar 2R places it, the slide by
# projection.
name: scara_rrrp
description: SCARA with the slide last (RRRP) and an offset gripper, position and heading.
task: {type: translation_axis_angle4d, axis: z}
chain:
  - {name: shoulder, xyz: [0, 0, 0.3], axis: [0, 0, 1], limits: [-2.5, 2.5]}
  - {name: elbow, xyz: [0.4, 0, 0], axis: [0, 0, 1], limits: [-2.6, 2.6]}
  - {name: wrist, xyz: [0.3, 0, 0], axis: [0, 0, 1], limits: [-3.1416, 3.1416]}
  - {name: quill, type: prismatic, xyz: [0, 0, 0], axis: [0, 0, -1], limits: [0, 0.25]}
tool: {xyz: [0.03, 0, -0.1], rpy: [3.141592653589793, 0, 0]}
