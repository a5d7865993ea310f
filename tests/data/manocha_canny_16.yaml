# A general 6R with 16 real solutions at one pose: the arm of Manocha and Canny, "Efficient inverse
# kinematics for general 6R manipulators", IEEE Trans. Robotics and Automation 10(5), 1994, Table I
# (problem 6 of Wampler and Morgan 1991, a slight variation of Manseur and Doty's arm, IJRR 8(5), 1989).
# Standard DH; the twists of 1 degree make every pair of neighbouring axes skew or meeting, so no
# special family fits. The pose and the 16 published solutions (Table III) are in test_general_6r.py.
name: manocha_canny_16
task: transform6d
description: Manocha and Canny's 6R with 16 real inverse-kinematics solutions (Table I, 1994).
dh:
  convention: standard
  alpha: [1.5707963267948966, 0.017453292519943295, 1.5707963267948966, 0.017453292519943295, 1.5707963267948966, 0.017453292519943295]
  a: [0.3, 1.0, 0.0, 1.5, 0.0, 0.0]
  d: [0.0, 0.0, 0.2, 0.0, 0.0, 0.0]
joints:
  - {name: j1, type: revolute}
  - {name: j2, type: revolute}
  - {name: j3, type: revolute}
  - {name: j4, type: revolute}
  - {name: j5, type: revolute}
  - {name: j6, type: revolute}
