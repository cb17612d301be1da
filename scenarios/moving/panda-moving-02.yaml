# A dynamic benchmark scene for robots/panda.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm panda --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 1.84 s, and these obstacles
# meet it: obstacles[2] at t = 0.968 s, obstacles[3] at t = 1.36 s
# goal configuration (rad; its end-point is the goal): [-1.7604514534388092, 1.186564091298179, -2.1226513912747995, -2.21725747269508, -2.3189671522850062, 2.6335522742099542, 1.2160160871386534]
name: panda-moving-02
description: "varm bench-scenes --moving: arm panda, seed 1"
arm:
  urdf: ../../robots/panda.urdf
  base_link: panda_link0
  tip_link: panda_hand_tcp
  link_radius: 0.040000000000000001
  ignore_self_pairs: [[2, 4], [4, 7], [5, 7]]
points:
  - {link: 2, at: 0.5}
  - {joint: 3}
  - {link: 3, at: 0.5}
  - {joint: 4}
  - {link: 4, at: 0.5}
  - {joint: 5}
  - {link: 6, at: 0.5}
  - {joint: 7}
  - {link: 7, at: 0.5}
task: [x, y, z]
start: [0.12802226999116531, -0.70966767378036666, -0.12397528021427216, -2.4610559984641593, -0.023657814194141452, 1.6960674411849868, 0.70173614542798612]
goal: [-0.4976963388961545, 0.20138753037439383, 0.6644097641546185]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [-0.73465415099014464, -0.61074058424032318, 0.33803054456930398], radius: 0.051411094702386244, velocity: [0.58434060953815126, 0.15703244015232409, 0]}}
  - {box: {center: [-0.66859695805864949, 0.40928142292408964, 0.40283026551801199], size: [0.18231418412349709, 0.11823128829803305, 0.23070940986851279], rpy: [0, 0, 2.0829889376832806], velocity: [0.19443948576137723, -0.45472776061103826, 0]}}
  - {sphere: {center: [-0.62080552868158878, 0.9109163976683875, 0.70151617794584831], radius: 0.077976281244238096, velocity: [0.85731738140191016, -0.42270575619822365, 0]}}
limits:
  acceleration: [3.75, 1.875, 2.5, 3.125, 3.75, 5, 5]
simulation: {duration: 10}
