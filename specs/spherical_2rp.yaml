# 2RP spherical arm (Stanford-arm shoulder without offsets): yaw, pitch, then a radial slide.
# The slide length is the distance to the shoulder; singular at the shoulder and on the z axis.
name: spherical_2rp
description: Spherical RRP arm, shoulder 0.3 m above the base, slide 0 to 1.2 m.
task: translation3d
chain:
  - {name: yaw, type: revolute, xyz: [0, 0, 0.3], rpy: [0, 0, 0], axis: [0, 0, 1], limits: [-3.1416, 3.1416]}
  - {name: pitch, type: revolute, xyz: [0, 0, 0], rpy: [0, 0, 0], axis: [0, 1, 0], limits: [-3.1416, 3.1416]}
  - {name: reach, type: prismatic, xyz: [0, 0, 0], rpy: [0, 0, 0], axis: [1, 0, 0], limits: [0, 1.2]}
