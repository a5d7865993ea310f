# Pan-tilt camera head: pan about z, tilt about y through the same point, and a camera 40 mm
# above and 30 mm ahead of the tilt axis whose optical axis (its z) looks along x at q = 0.
# Task: the optical axis passes through the target point (lookat3d). Up to two solutions (a
# target seen upright, or over the top with the pan turned by pi).
name: pan_tilt
description: Pan-tilt camera head with an offset camera, look-at task.
task: {type: lookat3d, local_direction: [0, 0, 1]}
chain:
  - {name: pan, xyz: [0, 0, 0.1], axis: [0, 0, 1], limits: [-2.93, 2.93]}
  - {name: tilt, xyz: [0, 0, 0.05], axis: [0, 1, 0], limits: [-1.5708, 0.5236]}
tool: {xyz: [0.03, 0, 0.04], rpy: [0, 1.5707963267948966, 0]}
