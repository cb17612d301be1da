# A dynamic benchmark scene for robots/ur5.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm ur5 --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 1.35 s, and these obstacles
# meet it: obstacles[2] at t = 0.584 s
# goal configuration (rad; its end-point is the goal): [-2.0086911682515733, -0.92227008121180321, 0.93346692125178632, -3.2631456302488653, -1.0087327053148019, 0.58188571271591716]
name: ur5-moving-07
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
start: [0.11758647449187684, -1.4299966888610511, 1.5542599282280802, -1.7137135793472549, -1.7006096283856706, -0.14449411452901631]
goal: [0.16152470059473953, 0.7058272783757481, 0.52522514447372926]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [-0.47122026036158182, 0.87129297129068672, 0.49079069943947884], radius: 0.052270478623840683, velocity: [-0.097520206985345137, -0.84772576057117266, 0]}}
  - {sphere: {center: [-0.610377129775862, -1.2235429609828983, 0.8015019224812503], radius: 0.10480516276595103, path: [[0, -0.610377129775862, -1.2235429609828983, 0.8015019224812503], [1.4766906071544843, -0.30576266020165782, -0.34929655548598282, 0.55450834691411188], [2.3007929550838311, -0.36538134379138143, -0.39509708535120647, 0.51225737567045326]]}}
  - {box: {center: [-0.7604059782194561, 0.34769480870279784, 0.892896583023715], size: [0.20224106533687028, 0.19681419701764336, 0.17718100348939131], rpy: [0, 0, 2.1336535044946743], velocity: [0.62047429694186818, -0.32966660510817819, 0]}}
limits:
  acceleration: [3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001]
simulation: {duration: 10}
