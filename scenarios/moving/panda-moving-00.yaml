# A dynamic benchmark scene for robots/panda.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm panda --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 2.22 s, and these obstacles
# meet it: obstacles[2] at t = 1.12 s
# goal configuration (rad; its end-point is the goal): [-2.3512109337360316, 1.101037398516532, -1.1760593987376684, -2.8132745541665853, -2.6987555403929799, 0.39817932686517404, -2.0984632820651159]
name: panda-moving-00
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
start: [-0.10629115782717058, -0.70818412347962867, -0.027131430579422355, -2.2722368581465062, 0.040542595553615279, 1.5722407214115557, 0.79384963561772581]
goal: [-0.39970750897691054, 0.12250428811046186, 0.34329455222913408]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [-0.18898372265903546, -0.22523484231890112, 0.21201649983420862], radius: 0.11484310209991781, path: [[0, -0.18898372265903546, -0.22523484231890112, 0.21201649983420862], [1.1211829867905412, -0.12977299378309537, -0.35683209292794166, 0.28222842741081178], [2.1355956981534758, -0.37701193967615321, -0.35433593027376697, 0.27979265613859444]]}}
  - {box: {center: [1.7429104460142837, -1.2032348859983784, 0.73386877713247456], size: [0.096152858248567202, 0.13838077240225932, 0.15982989860057628], rpy: [0, 0, 2.9451135232134869], velocity: [-0.50315090067082602, 0.56584864342661079, 0]}}
  - {sphere: {center: [-0.10591506256494515, 0.37926336465688321, 0.20278978191858346], radius: 0.097646416329479541, velocity: [-0.50821353195015928, -0.11035045073748388, 0]}}
limits:
  acceleration: [3.75, 1.875, 2.5, 3.125, 3.75, 5, 5]
simulation: {duration: 10}
