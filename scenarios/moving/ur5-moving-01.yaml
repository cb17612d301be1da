# A dynamic benchmark scene for robots/ur5.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm ur5 --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 1.94 s, and these obstacles
# meet it: obstacles[2] at t = 1.4 s, obstacles[3] at t = 0.976 s
# goal configuration (rad; its end-point is the goal): [0.55152290195816533, -1.7722730229717389, 1.1363816691396889, -0.51003042148285171, 1.4752339444583509, -1.233046879900259]
name: ur5-moving-01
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
start: [0.025223303408237308, -1.5599636543805628, 1.720913095392917, -1.4354585818815007, -1.5745930928631711, -0.069014303276524011]
goal: [-0.23725422662413401, -0.28333058415670076, 0.77414270778584282]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [-0.40812808776713649, -0.49369394496164659, 0.69909050724608424], radius: 0.10228310694889581, path: [[0, -0.40812808776713649, -0.49369394496164659, 0.69909050724608424], [1.3981189572036692, -0.27235462702671365, -0.23521998843787134, 0.64931411349593249], [2.4060606718013444, -0.37600024973000967, -1.062361736924101, 0.45663686437068618]]}}
  - {sphere: {center: [-0.68734530342671563, -0.29311002591370627, 0.44504467923851043], radius: 0.10536037744236523, path: [[0, -0.68734530342671563, -0.29311002591370627, 0.44504467923851043], [0.97598349268188089, -0.35518158363322488, -0.30561145030770537, 0.56867311380751429], [1.7409413639575502, -0.6197739571858103, -0.68654906406102989, 0.75284816891517325]]}}
  - {sphere: {center: [0.31313645696730896, -0.14140582660182938, 0.61841731745095441], radius: 0.064090320370784687, velocity: [-0.11771438096714119, -0.084429360567040174, 0]}}
limits:
  acceleration: [3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001, 3.1400000000000001]
simulation: {duration: 10}
