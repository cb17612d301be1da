# A dynamic benchmark scene for robots/panda.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm panda --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 2.4 s, and these obstacles
# meet it: obstacles[2] at t = 1.03 s, obstacles[3] at t = 0.802 s
# goal configuration (rad; its end-point is the goal): [2.7211862287389548, 1.0525480600967638, -1.6832252275418702, -2.7651032257075094, -1.2158603523045517, 3.5988137263493574, -0.38681020776780395]
name: panda-moving-08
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
start: [0.1151871834934203, -0.71722401077105824, 0.13216771412421033, -2.344291240046088, 0.047313473819623447, 1.670285140154204, 0.64130452157936546]
goal: [0.2242484176948713, 0.36698248425197666, 0.17044053947306642]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [1.2813383716081423, 0.2735030011063308, 0.49143174460593564], radius: 0.07200601953143948, path: [[0, 1.2813383716081423, 0.2735030011063308, 0.49143174460593564], [1.0277423556018679, 0.3772757640753851, 0.25278461119350171, 0.26016109585768776], [2.3845494456372105, 0.8402538669381282, -0.16773747620184065, 0.61833720026479577]]}}
  - {box: {center: [-0.40588947898719868, 0.26877545339210174, 0.39702224229259342], size: [0.12267308035867101, 0.10384152940835471, 0.1454016950376992], rpy: [0, 0, 2.1244171082649759], path: [[0, -0.40588947898719868, 0.26877545339210174, 0.39702224229259342], [0.80226413588891943, 0.3588988996826657, 0.20921885956994796, 0.43356099863014602], [1.6725849009566796, 0.73509082632550937, 0.41267435603193275, 0.3561568336207751]]}}
  - {sphere: {center: [1.1565586836810169, -0.2657433370311621, 0.29987537807460368], radius: 0.070448274146207995, velocity: [-0.81138663726137428, 0.016447863096209152, 0]}}
limits:
  acceleration: [3.75, 1.875, 2.5, 3.125, 3.75, 5, 5]
simulation: {duration: 10}
