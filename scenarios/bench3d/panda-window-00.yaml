# A 3D benchmark scene (window) for robots/panda.urdf, written by
#   varm bench-scenes scenarios/bench3d --arm panda --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1
# The start and the goal configuration keep more than 2 cm from the obstacles and from
# the arm itself; the straight joint-space line between them collides.
# goal configuration (rad; its end-point is the goal): [2.7174005727523523, 0.91294922346617424, -2.0313891884555462, -2.2006210286382983, 2.0145118004228562, 3.0868010134797284, 0.045056380939669349]
name: panda-window-00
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
start: [0.0086343690923754712, -0.84012495467729498, 0.007926183583260471, -2.465252609901067, -0.10251763462576305, 1.4587309719275632, 0.78020798480865272]
goal: [0.38655176823586535, 0.37739496633455211, 0.59352142017894183]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [0.49580257825168639, 0.069563185763485552, 0.54920579405074077], size: [0.038598752099312572, 0.40353124072383711, 1.0984115881014815], rpy: [0, 0, 0.82089732069619381]}}
  - {box: {center: [-0.14536947170678838, 0.6667558560453819, 0.54920579405074077], size: [0.038598752099312572, 0.65169819137183427, 1.0984115881014815], rpy: [0, 0, 0.82089732069619381]}}
  - {box: {center: [0.22061607293125746, 0.32587405263376418, 0.23488148518914453], size: [0.038598752099312572, 0.34859341167432534, 0.46976297037828907], rpy: [0, 0, 0.82089732069619381]}}
  - {box: {center: [0.22061607293125746, 0.32587405263376418, 0.95141498211226827], size: [0.038598752099312572, 0.34859341167432534, 0.29399321197842654], rpy: [0, 0, 0.82089732069619381]}}
