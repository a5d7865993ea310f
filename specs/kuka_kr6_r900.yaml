# KUKA KR 6 R900 sixx (KR AGILUS): standard (distal) DH table, spherical wrist, flange 0.080 m past
# the wrist centre. Up to 8 solutions at generic poses: wrist-centre split, 3R position (4), wrist (2).
name: kuka_kr6_r900
task: transform6d
description: KUKA KR 6 R900 sixx six-axis arm (standard DH, metres and radians), tool frame at the flange.
source: >-
  Link lengths from the KUKA KR AGILUS sixx datasheet / specification (KR 6 R900 sixx dimensions:
  base to A2 0.400 m, A1-A2 offset 0.025 m, A2-A3 0.455 m, A3-A4 offset 0.035 m, A3 to wrist centre
  0.420 m, wrist centre to flange 0.080 m), written as the standard DH table in common use:
  a = [0.025, 0.455, 0.035, 0, 0, 0] m, d = [0.400, 0, 0, 0.420, 0, 0.080] m,
  alpha = [-pi/2, 0, -pi/2, pi/2, -pi/2, 0]. Joint ranges from the KUKA datasheet (degrees):
  A1 +-170, A2 -190..+45, A3 -120..+156, A4 +-185, A5 +-120, A6 +-350, converted to radians and
  applied to the DH joint angles as they stand (the DH zero and sense are not necessarily KUKA's
  mechanical zero and sense of A2, A3, so the limits are indicative, not the controller's).
dh:
  convention: standard
  alpha: [-1.5707963267948966, 0, -1.5707963267948966, 1.5707963267948966, -1.5707963267948966, 0]
  a: [0.025, 0.455, 0.035, 0, 0, 0]
  d: [0.400, 0, 0, 0.420, 0, 0.080]
joints:
  - {name: a1, type: revolute, limits: [-2.9670597283903604, 2.9670597283903604]}
  - {name: a2, type: revolute, limits: [-3.3161255787892263, 0.7853981633974483]}
  - {name: a3, type: revolute, limits: [-2.0943951023931953, 2.722713633111154]}
  - {name: a4, type: revolute, limits: [-3.2288591161895095, 3.2288591161895095]}
  - {name: a5, type: revolute, limits: [-2.0943951023931953, 2.0943951023931953]}
  - {name: a6, type: revolute, limits: [-6.1086523819801535, 6.1086523819801535]}
