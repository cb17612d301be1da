# A dynamic benchmark scene for robots/panda.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm panda --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 2.12 s, and these obstacles
# meet it: obstacles[2] at t = 1.18 s
# goal configuration (rad; its end-point is the goal): [1.1600753871594027, -0.050857967759664557, -2.2435545796147629, -2.6519359903474848, -1.7387904507513519, 2.337554869986493, 0.619223967004908]
name: panda-moving-03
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
start: [-0.13900195036841739, -0.78323441759833501, 0.061378360281285682, -2.4977335808111296, 0.0028244393212173147, 1.6324820849096338, 0.88278371072821116]
goal: [0.1342999754441167, -0.42941838370970359, 0.15376702883828947]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [0.31262310512100872, -0.66077280137511563, 0.19222921527317541], radius: 0.077947995622633715, velocity: [-0.032276777892384666, 0.31536773782866756, 0]}}
  - {sphere: {center: [-0.45255308533596061, 0.47863098345603028, 0.9807988473396142], radius: 0.10580377254055344, path: [[0, -0.45255308533596061, 0.47863098345603028, 0.9807988473396142], [1.8177006812182901, -0.42781158227789939, 0.18648271600378932, 0.89558686394970943], [2.8155362475148009, -0.86116295130755594, 0.78223771769832229, 0.53662851269495682]]}}
  - {sphere: {center: [-0.88794978171165806, 0.56197942216850616, 0.21620922120715741], radius: 0.10338389713389726, velocity: [0.37309989048923853, -0.056959890389923384, 0]}}
limits:
  acceleration: [3.75, 1.875, 2.5, 3.125, 3.75, 5, 5]
simulation: {duration: 10}
