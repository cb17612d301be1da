# A 3D benchmark scene (tabletop) for robots/ur5.urdf, written by
#   varm bench-scenes scenarios/bench3d --arm ur5 --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1
# The start and the goal configuration keep more than 2 cm from the obstacles and from
# the arm itself; the straight joint-space line between them collides.
# goal configuration (rad; its end-point is the goal): [0.53094057022929109, -2.0207652228977304, 4.6962725699229351, -2.7501173135805974, -2.8623095907638523, -1.1661367429874248]
name: ur5-tabletop-02
description: "varm bench-scenes: family tabletop, arm ur5, seed 1"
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
start: [0.11163644527335767, -1.4546313250783673, 1.5043612290326325, -1.561632372984763, -1.685311330301086, -0.039511332473976438]
goal: [0.49020601808523145, 0.253005274789042, 0.19950270425103858]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [0.48476311791018317, 0.26512052668731917, 0.054128983035639455], size: [0.50923861816924021, 1.0955505688561122, 0.10825796607127891], rpy: [0, 0, 0.58989963834159864]}}
  - {cylinder: {center: [0.25034371720294546, 0.22798351434185074, 0.14994974613187989], axis: [0, 0, 1], radius: 0.059764584851717532, length: 0.083383560121201947}}
  - {sphere: {center: [0.37863848585948195, 0.072765624784193322, 0.16594696587172689], radius: 0.057688999800447976}}
  - {cylinder: {center: [0.47351097311217488, 0.4245947307911902, 0.1676571134729026], axis: [0, 0, 1], radius: 0.039150792778825869, length: 0.11879829480324738}}
  - {cylinder: {center: [0.40241566837531723, 0.3679107262671833, 0.18220219732816592], axis: [0, 0, 1], radius: 0.057409088599196578, length: 0.14788846251377402}}
  - {sphere: {center: [0.50095965844975987, 0.39673653511425289, 0.1408284468857024], radius: 0.032570480814423486}}
