# A 3D benchmark scene (window) for robots/panda.urdf, written by
#   varm bench-scenes scenarios/bench3d --arm panda --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1
# The start and the goal configuration keep more than 2 cm from the obstacles and from
# the arm itself; the straight joint-space line between them collides.
# goal configuration (rad; its end-point is the goal): [2.0340957661028729, -1.278320864704239, -2.1316881236817826, -0.62488388018615337, 2.0460638062469907, 1.3471864967059277, -0.27081659279827042]
name: panda-window-01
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
start: [-0.01615465150724571, -0.69546964044606008, 0.10263607929166854, -2.3243541566376011, 0.14786658204999772, 1.6685019536606269, 0.86916809888002844]
goal: [0.55022982186141411, -0.52302978492208763, 0.62473813383957411]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [0.070480017733418443, -0.78071915251654134, 0.52068936309909319], size: [0.054012055945294568, 0.52922241747658649, 1.0413787261981864], rpy: [0, 0, -0.79066501160454583]}}
  - {box: {center: [0.73506422569187624, -0.12309885935661374, 0.52068936309909319], size: [0.054012055945294568, 0.60151777984309907, 1.0413787261981864], rpy: [0, 0, -0.79066501160454583]}}
  - {box: {center: [0.38992485300510665, -0.46462165320171595, 0.10218953091444104], size: [0.054012055945294568, 0.36958263781592149, 0.20437906182888207], rpy: [0, 0, -0.79066501160454583]}}
  - {box: {center: [0.38992485300510665, -0.46462165320171595, 0.7924766663405074], size: [0.054012055945294568, 0.36958263781592149, 0.49780411971535798], rpy: [0, 0, -0.79066501160454583]}}
