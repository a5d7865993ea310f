# KUKA youBot-class five-axis arm: base yaw, three pitch axes (shoulder, elbow, wrist pitch) and a
# roll about the tool axis, zero configuration straight up ("candle"). Task: the gripper tip and the
# direction of the tool axis (translation_direction5d along the roll axis). The roll turns about the
# very direction the task fixes, so it is free (status infinite, the representative at roll 0), and
# only directions in the arm's vertical plane are reachable. Up to 4 solutions (shoulder front/back
# x elbow up/down).
name: youbot_arm
description: KUKA youBot-class 5-axis arm (yaw + three pitches + roll), tool point and tool axis.
source: "link lengths as commonly cited for the youBot arm: a1 = 33 mm, d1 = 147 mm, a2 = 155 mm, a3 = 135 mm, d5 = 217.5 mm; joint ranges of the youBot manual, measured from the candle pose"
task: {type: translation_direction5d, local_direction: [0, 0, 1]}
hp:
  H: [[0, 0, 1], [0, 1, 0], [0, 1, 0], [0, 1, 0], [0, 0, 1]]
  P: [[0, 0, 0.147], [0.033, 0, 0], [0, 0, 0.155], [0, 0, 0.135], [0, 0, 0], [0, 0, 0.2175]]
joints:
  - {name: yaw, limits: [-2.9496, 2.9496]}
  - {name: shoulder, limits: [-1.1345, 1.5708]}
  - {name: elbow, limits: [-2.6354, 2.5482]}
  - {name: pitch, limits: [-1.789, 1.789]}
  - {name: roll, limits: [-2.9234, 2.9234]}
