# A 3D benchmark scene (window) for robots/panda.urdf, written by
#   varm bench-scenes scenarios/bench3d --arm panda --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1
# The start and the goal configuration keep more than 2 cm from the obstacles and from
# the arm itself; the straight joint-space line between them collides.
# goal configuration (rad; its end-point is the goal): [0.028685963050291807, -0.50897332542856288, -2.3639424141392062, -1.355128312694643, -2.3548855170366787, 1.444451190739422, 0.72398912328826803]
name: panda-window-03
description: "varm bench-scenes: family window, arm panda, seed 1"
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
start: [-0.0839588371430256, -0.89273753053954574, 0.087709643207200066, -2.4028193834626119, 0.0041096077677129639, 1.6486504482981508, 0.78108743772699818]
goal: [-0.69241772481707153, -0.23608315545983291, 0.67979955239167533]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [-0.63567562878554673, 0.02024201796641395, 0.57429011705879551], size: [0.050623310235169972, 0.50876693340570278, 1.148580234117591], rpy: [0, 0, -2.7825118633530512]}}
  - {box: {center: [-0.32883789949531017, -0.79722073954938477, 0.57429011705879551], size: [0.050623310235169972, 0.6801632902786845, 1.148580234117591], rpy: [0, 0, -2.7825118633530512]}}
  - {box: {center: [-0.49731452536939003, -0.34837317610743623, 0.22606889180600809], size: [0.050623310235169972, 0.27868708110089346, 0.45213778361201618], rpy: [0, 0, -2.7825118633530512]}}
  - {box: {center: [-0.49731452536939003, -0.34837317610743623, 0.96574893840632892], size: [0.050623310235169972, 0.27868708110089346, 0.36566259142252422], rpy: [0, 0, -2.7825118633530512]}}
