# ABB YuMi (IRB 14000), right arm: seven axes with offsets at the shoulder, elbow and wrist (no three
# axes meet), mounted on the body at a compound angle. With joint 7 or joint 1 held the other six
# are a general 6R: the solver is the general 6R eliminant at each value of the free joint.
name: abb_yumi_right
task: transform6d
description: ABB YuMi IRB 14000 right arm (URDF chain from the body frame, metres and radians), tool frame at the flange.
source: >-
  ros-industrial/abb_experimental, yumi_description/urdf/yumi.xacro: joint origins (xyz, rpy) and
  limits of yumi_joint_1_r, _2_r, _7_r, _3_r, _4_r, _5_r, _6_r in the order of the chain (the
  URDF numbers the third axis 7), axes z; limits in degrees there: +-168.5, -143.5..43.5, +-168.5,
  -123.5..80, +-290, -88..138, +-229. The tool frame is link_7_r (the flange).
chain:
  - {name: joint_1, xyz: [0.05355, -0.0725, 0.41492], rpy: [-0.9795, -0.5682, -2.3155], axis: [0, 0, 1], limits: [-2.940880, 2.940880]}
  - {name: joint_2, xyz: [0.03, 0.0, 0.1], rpy: [1.5707963267948966, 0, 0], axis: [0, 0, 1], limits: [-2.504547, 0.759218]}
  - {name: joint_7, xyz: [-0.03, 0.17283, 0.0], rpy: [-1.5707963267948966, 0, 0], axis: [0, 0, 1], limits: [-2.940880, 2.940880]}
  - {name: joint_3, xyz: [-0.04188, 0.0, 0.07873], rpy: [1.5707963267948966, -1.5707963267948966, 0], axis: [0, 0, 1], limits: [-2.155482, 1.396263]}
  - {name: joint_4, xyz: [0.0405, 0.16461, 0.0], rpy: [-1.5707963267948966, 0, 0], axis: [0, 0, 1], limits: [-5.061455, 5.061455]}
  - {name: joint_5, xyz: [-0.027, 0.0, 0.10039], rpy: [1.5707963267948966, 0, 0], axis: [0, 0, 1], limits: [-1.535890, 2.408554]}
  - {name: joint_6, xyz: [0.027, 0.029, 0.0], rpy: [-1.5707963267948966, 0, 0], axis: [0, 0, 1], limits: [-3.996804, 3.996804]}
