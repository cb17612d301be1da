# A dynamic benchmark scene for robots/ur5.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm ur5 --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 1.64 s, and these obstacles
# meet it: obstacles[2] at t = 1.21 s, obstacles[3] at t = 1.21 s
# goal configuration (rad; its end-point is the goal): [2.6742775805964483, -2.9110230334055558, 1.0216410686525663, -3.0937192117197245, -1.3328419701723275, -1.747414103163839]
name: ur5-moving-00
description: "varm bench-scenes --moving: arm ur5, seed 1"
arm:
  urdf: ../../robots/ur5.urdf
  base_link: base_link
  tip_link: tool0
  link_radius: [0.059999999999999998, 0.059999999999999998, 0.050000000000000003, 0.044999999999999998, 0.044999999999999998, 0.044999999999999998]
  ignore_self_pairs: [[3, 5], [4, 6]]
points:
  - {link: 2, at: 0.5}
  - {joint: 3}
  - {link: 3, at: 0.5}
  - {joint: 4}
  - {link: 4, at: 0.5}
  - {joint: 5}
  - {link: 5, at: 0.5}
task: [x, y, z]
start: [0.097246448828016002, -1.7055411974940982, 1.5242194319062667, -1.5993122765609933, -1.5079525690682172, -0.078841254097646848]
goal: [-0.52168867101910288, 0.40722788257636466, 0.61055390557580747]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [0.59157696428736262, 0.6972551048152249, 0.72553372178237907], size: [0.15839770678334758, 0.15941061697895603, 0.14468731608980623], rpy: [0, 0, 0.21074355600202477], velocity: [-0.52662058785649546, -0.27587382235493146, 0]}}
  - {sphere: {center: [-0.21898625680859968, 1.016860280341934, 1.0971499797347524], radius: 0.079223661089117423, path: [[0, -0.21898625680859968, 1.016860280341934, 1.0971499797347524], [1.2073695718565436, -0.044336182471238522, 0.36439855646249042, 0.72544896869441422], [2.1169270355969085, -0.46435385260088891, 0.93375380613564207, 0.83321002306391789]]}}
  - {box: {center: [-0.53199555835897328, -0.23292970653882183, 0.77011729484917901], size: [0.10871724773876387, 0.087362278311345881, 0.083715626446121155], rpy: [0, 0, 2.9909059726636773], velocity: [0.71689062865635822, 0.68225260782873298, 0]}}
limits:
  acceleration: [3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001]
simulation: {duration: 10}
