# A dynamic benchmark scene for robots/ur5.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm ur5 --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 1.79 s, and these obstacles
# meet it: obstacles[2] at t = 0.461 s, obstacles[3] at t = 0.558 s
# goal configuration (rad; its end-point is the goal): [-2.7440661539914575, -1.5124854802652226, -1.1738819534339282, -3.9475583848073867, -0.56940228766314682, 0.33110134105897604]
name: ur5-moving-06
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
start: [0.060487346855539026, -1.5381836188060587, 1.6309996073191586, -1.6070005285680098, -1.7092693463085542, -0.076954985283638824]
goal: [-0.37952045032218917, 0.034205117482410341, 0.58176220782236476]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [-0.22644269621146496, 0.43818012677503348, 0.91004454362215459], size: [0.16571315027359806, 0.083807323112553039, 0.13619630536557814], rpy: [0, 0, -0.56691578126689679], path: [[0, -0.22644269621146496, 0.43818012677503348, 0.91004454362215459], [0.46057548671693332, -0.35375534509324574, 0.13771985168714082, 0.83325484608730693], [1.5082492238311427, 0.3135755554841721, 0.26658225245848055, 0.89373211240438066]]}}
  - {sphere: {center: [0.17828007836520632, 0.28162291150324492, 0.78848454214558306], radius: 0.053924319954503565, velocity: [-0.8269106070748613, -0.25059819258557076, 0]}}
  - {sphere: {center: [1.2527895463388354, 0.2625036649922875, 0.82680561308390133], radius: 0.11597507989820491, velocity: [-0.58458907984180808, -0.23834629710446681, 0]}}
limits:
  acceleration: [3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001]
simulation: {duration: 10}
