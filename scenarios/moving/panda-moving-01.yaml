# A dynamic benchmark scene for robots/panda.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm panda --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 1.74 s, and these obstacles
# meet it: obstacles[2] at t = 0.542 s, obstacles[3] at t = 1.3 s
# goal configuration (rad; its end-point is the goal): [1.8519354177095244, 0.26676646911604074, -0.30208609355781046, -1.5706618915728248, -2.2785187855530009, 1.3472648143024473, -0.39570305350810675]
name: panda-moving-01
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
start: [0.12912436903961652, -0.83020424389657954, 0.0034532535687186727, -2.3742125828182132, -0.0052616608888538252, 1.6591676338240267, 0.80194815781667561]
goal: [0.14567573772531434, 0.62520601661707265, 0.74448502818270446]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [0.41791235366692669, 0.63222413772198061, 0.78257907393546011], radius: 0.065039735643161206, path: [[0, 0.41791235366692669, 0.63222413772198061, 0.78257907393546011], [0.54154282466788795, 0.34378846033657479, 0.20758841008091999, 0.7010155947759783], [1.5309097339052742, 0.088363304607299242, 0.26882606220937721, 0.74503232200099001]]}}
  - {box: {center: [0.5658585480746261, 0.84682594418731161, 0.6582687553523755], size: [0.24400934959098586, 0.18843779005768929, 0.13400698060933228], rpy: [0, 0, 0.051544016583834562], velocity: [-0.19609289411215258, -0.29613133854422852, 0]}}
  - {box: {center: [-0.299526478818474, -0.42865402278841541, 0.24701491549027815], size: [0.12527445133781695, 0.1820660563667591, 0.14054055167916624], rpy: [0, 0, 2.1412309992696335], velocity: [0.087661757758594028, -0.12482627911557079, 0]}}
limits:
  acceleration: [3.75, 1.875, 2.5, 3.125, 3.75, 5, 5]
simulation: {duration: 10}
