# A dynamic benchmark scene for robots/panda.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm panda --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 2.39 s, and these obstacles
# meet it: obstacles[2] at t = 0.827 s
# goal configuration (rad; its end-point is the goal): [2.7334376524488841, 0.1450161322835648, 0.49982978344977491, -1.2159607610172309, 2.1254658909315141, 3.4313561924988756, 0.65695097697183336]
name: panda-moving-07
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
start: [0.13673651893338848, -0.9111663483860617, 0.12840036822373171, -2.466298631360456, -0.0079938548440129098, 1.6115260556303621, 0.88553416419419728]
goal: [-0.67738546323323789, 0.093993428928904749, 0.75899038336512359]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [-0.29694302856874044, 0.3581349405318921, 0.80183173916034733], radius: 0.10638340968075101, velocity: [0.46220553545742443, -0.015604697409466925, 0]}}
  - {sphere: {center: [0.085007391677341365, -0.48521672300634777, 0.31320861397688826], radius: 0.063694919676008349, velocity: [-0.14456935101535898, -0.14173660260975279, 0]}}
  - {sphere: {center: [-0.38787129794581549, -0.2463072373246083, 0.85009815393796984], radius: 0.072889719483204746, path: [[0, -0.38787129794581549, -0.2463072373246083, 0.85009815393796984], [0.84456917320971014, -0.36242298534702794, -0.33762176110366121, 0.8423779292140543], [1.8822609717417293, -0.61580973841472275, -0.18973165630626324, 0.86507862082521847]]}}
limits:
  acceleration: [3.75, 1.875, 2.5, 3.125, 3.75, 5, 5]
simulation: {duration: 10}
