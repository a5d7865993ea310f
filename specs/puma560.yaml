# PUMA 560: standard (distal) DH table, shoulder offset d3 and forearm offset a3, spherical wrist.
# Up to 8 solutions at generic poses: wrist-centre split, 3R position (4: left/right, elbow up/down),
# ZYZ-type wrist (2: flip/no flip).
name: puma560
task: transform6d
description: Unimation PUMA 560 six-axis arm (standard DH, metres and radians), tool frame at the wrist centre.
source: >-
  Standard DH parameters of P. I. Corke, "Robotics, Vision and Control" and the Robotics Toolbox
  model mdl_puma560 (after Armstrong, Khatib and Burdick 1986): alpha = [pi/2, 0, -pi/2, pi/2, -pi/2, 0],
  a = [0, 0.4318, 0.0203, 0, 0, 0] m, d = [0, 0, 0.15005, 0.4318, 0, 0] m. Joint limits from the
  Unimation datasheet as used by Corke (degrees): [-160, 160], [-225, 45], [-45, 225], [-110, 170],
  [-100, 100], [-266, 266], converted to radians and applied to the DH joint angles.
dh:
  convention: standard
  alpha: [1.5707963267948966, 0, -1.5707963267948966, 1.5707963267948966, -1.5707963267948966, 0]
  a: [0, 0.4318, 0.0203, 0, 0, 0]
  d: [0, 0, 0.15005, 0.4318, 0, 0]
joints:
  - {name: waist, type: revolute, limits: [-2.792526803190927, 2.792526803190927]}
  - {name: shoulder, type: revolute, limits: [-3.9269908169872414, 0.7853981633974483]}
  - {name: elbow, type: revolute, limits: [-0.7853981633974483, 3.9269908169872414]}
  - {name: wrist_roll, type: revolute, limits: [-1.9198621771937625, 2.9670597283903604]}
  - {name: wrist_bend, type: revolute, limits: [-1.7453292519943295, 1.7453292519943295]}
  - {name: wrist_swivel, type: revolute, limits: [-4.642575810304916, 4.642575810304916]}
