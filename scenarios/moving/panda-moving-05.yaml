# A dynamic benchmark scene for robots/panda.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm panda --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 2.04 s, and these obstacles
# meet it: obstacles[2] at t = 1.53 s
# goal configuration (rad; its end-point is the goal): [2.3258759973390224, -0.60624118712051955, -1.8735932198585123, -3.0703557047244661, 2.5291497357386601, 0.82652131461086253, -0.27805996125166921]
name: panda-moving-05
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
start: [0.13481915861481905, -0.78190737839702262, -0.14476864610690479, -2.4377924792079453, -0.13225696066332951, 1.4211426320350526, 0.71013050243929621]
goal: [0.28384272136617816, 0.25557514482444638, 0.36237563001414486]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [-0.022263448567630739, 0.6586213270487653, 0.50129963579897974], radius: 0.098489907016374612, velocity: [0.16360332432229674, -0.27445212422189175, 0]}}
  - {sphere: {center: [0.24808867072687002, -0.10827854802648695, 0.89261806820621215], radius: 0.09280323717244264, velocity: [-0.16314476628906116, -0.27699300497562446, 0]}}
  - {sphere: {center: [-0.71654561354374458, 1.7694442955959835, 0.50184722588317066], radius: 0.073988849161013601, velocity: [0.12707404068162037, -0.55252585731526882, 0]}}
limits:
  acceleration: [3.75, 1.875, 2.5, 3.125, 3.75, 5, 5]
simulation: {duration: 10}
