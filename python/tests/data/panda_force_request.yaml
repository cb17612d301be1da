# The Panda (robots/panda.urdf) in its ready pose: joint 4 holds, the TCP moves 1 cm
# forward and down, and a 20 N load hangs at the TCP (the answer's tau, eq. 4).
arm:
  urdf: ../../../robots/panda.urdf
  base_link: panda_link0
  tip_link: panda_hand_tcp
points:
  - {joint: 4}
task: [x, y, z]
q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
dx: [0, 0, 0, 0.01, 0, -0.01]
u: [0.1, 0, 0, 0, 0, 0, -0.1]
force: [0, 0, 0, 0, 0, -20]
