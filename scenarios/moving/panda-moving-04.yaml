# A dynamic benchmark scene for robots/panda.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm panda --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 1.75 s, and these obstacles
# meet it: obstacles[2] at t = 0.584 s
# goal configuration (rad; its end-point is the goal): [1.1903281711842193, 0.58756299090892705, -0.22846729371170804, -0.35931423674745178, -0.6254380986578183, 0.35454739516393707, 1.9500315664477696]
name: panda-moving-04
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
start: [0.048576685802784542, -0.65386190825274659, 0.11427342748064526, -2.2647855463053799, -0.10451351996984458, 1.5240543701678271, 0.76622136682599906]
goal: [0.28187455119791727, 0.34406728010106757, 0.65609480744642268]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [0.051515458095965583, -0.19264684009821742, 0.80993603432043937], radius: 0.057435091261338778, velocity: [0.48436804196220923, 0.59181471684959241, 0]}}
  - {box: {center: [0.58684340754531228, -0.8158298390866543, 0.5661363497945695], size: [0.16573295561710855, 0.16121104794810651, 0.20060344241674832], rpy: [0, 0, 1.3336407488701356], velocity: [-0.13304882403281831, 0.65373162387982464, 0]}}
  - {sphere: {center: [-1.0253836732876374, -0.49713253108003341, 0.40951116775350926], radius: 0.05283680843152333, velocity: [0.53133813181553735, 0.59929670924446621, 0]}}
limits:
  acceleration: [3.75, 1.875, 2.5, 3.125, 3.75, 5, 5]
simulation: {duration: 10}
