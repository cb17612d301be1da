# A 3D benchmark scene (window) for robots/panda.urdf, written by
#   varm bench-scenes scenarios/bench3d --arm panda --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1
# The start and the goal configuration keep more than 2 cm from the obstacles and from
# the arm itself; the straight joint-space line between them collides.
# goal configuration (rad; its end-point is the goal): [-1.4864886870686904, 0.95429125255128833, -0.7775554521374004, -1.0081286648714443, -1.7620063038956781, 0.72585037001651354, 2.4998615331980041]
name: panda-window-02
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
start: [0.069811370363614178, -0.80491041591359702, 0.12677081173715546, -2.2277428380233415, -0.13389822414113756, 1.7084394601657891, 0.79662784093328765]
goal: [-0.28282665146554958, -0.51621534887801679, 0.62808290477072237]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [-0.55876482831534746, -0.28035518451039221, 0.51136708305864953], size: [0.051818077222675285, 0.67952224799741701, 1.0227341661172991], rpy: [0, 0, -1.9620222163684256]}}
  - {box: {center: [0.30190784818552191, -0.63537290504809074, 0.51136708305864953], size: [0.051818077222675285, 0.62885826610450124, 1.0227341661172991], rpy: [0, 0, -1.9620222163684256]}}
  - {box: {center: [-0.11671950812875651, -0.46269386706858318, 0.12988762386252767], size: [0.051818077222675285, 0.27682802309769278, 0.25977524772505534], rpy: [0, 0, -1.9620222163684256]}}
  - {box: {center: [-0.11671950812875651, -0.46269386706858318, 0.82821982360308222], size: [0.051818077222675285, 0.27682802309769278, 0.38902868502843357], rpy: [0, 0, -1.9620222163684256]}}
