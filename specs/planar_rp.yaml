# Planar RP arm: a base turntable (z) carrying a slide along its x axis, offset 0.1 m sideways;
# the tip sits 0.3 m beyond the slide's zero. Two solutions: d = −0.3 ± √(x² + y² − 0.1²).
name: planar_rp
description: Planar revolute-prismatic arm with a lateral slide offset.
task: translation_xy2d
chain:
  - {name: turn, type: revolute, xyz: [0, 0, 0], rpy: [0, 0, 0], axis: [0, 0, 1], limits: [-3.1416, 3.1416]}
  - {name: slide, type: prismatic, xyz: [0, 0.1, 0], rpy: [0, 0, 0], axis: [1, 0, 0], limits: [-0.8, 0.8]}
tool: {xyz: [0.3, 0, 0], rpy: [0, 0, 0]}
