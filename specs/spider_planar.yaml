# Planar three-legged spider: a body free to move in the plane (x, y slides and a yaw, virtual
# joints for its pose) with three 2R legs at 0, 120 and 240 degrees, hips 0.1 m from the centre,
# thighs 0.15 m and shins 0.12 m. Task: the three feet on three given points (translation_xy2d on
# each shin, stacked: m = 6 of 9 joints). The legs branch from the body (parent: yaw); no closed
# form covers a branching chain, so the numeric solver places the feet and the body settles
# nearest the seed. solve() reads three poses, one per foot (only their x and y are used).
name: spider_planar
description: Planar three-legged spider with a free body, three feet placed.
task:
  - {type: translation_xy2d, link: knee_a, local_point: [0.12, 0, 0]}
  - {type: translation_xy2d, link: knee_b, local_point: [0.12, 0, 0]}
  - {type: translation_xy2d, link: knee_c, local_point: [0.12, 0, 0]}
chain:
  - {name: body_x, type: prismatic, axis: [1, 0, 0], limits: [-0.5, 0.5]}
  - {name: body_y, type: prismatic, axis: [0, 1, 0], limits: [-0.5, 0.5]}
  - {name: yaw, axis: [0, 0, 1], limits: [-3.1416, 3.1416]}
  - {name: hip_a, parent: yaw, xyz: [0.1, 0, 0], rpy: [0, 0, 0], axis: [0, 0, 1], limits: [-1.3, 1.3]}
  - {name: knee_a, xyz: [0.15, 0, 0], axis: [0, 0, 1], limits: [-2.5, 2.5]}
  - {name: hip_b, parent: yaw, xyz: [-0.05, 0.0866025403784439, 0], rpy: [0, 0, 2.0943951023931953], axis: [0, 0, 1], limits: [-1.3, 1.3]}
  - {name: knee_b, xyz: [0.15, 0, 0], axis: [0, 0, 1], limits: [-2.5, 2.5]}
  - {name: hip_c, parent: yaw, xyz: [-0.05, -0.0866025403784439, 0], rpy: [0, 0, -2.0943951023931953], axis: [0, 0, 1], limits: [-1.3, 1.3]}
  - {name: knee_c, xyz: [0.15, 0, 0], axis: [0, 0, 1], limits: [-2.5, 2.5]}
