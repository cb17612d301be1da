# A 3D benchmark scene (box) for robots/panda.urdf, written by
#   varm bench-scenes scenarios/bench3d --arm panda --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1
# The start and the goal configuration keep more than 2 cm from the obstacles and from
# the arm itself; the straight joint-space line between them collides.
# goal configuration (rad; its end-point is the goal): [-1.0055318744828543, -0.30621819903772618, -0.797435807241758, -2.5436749065272046, -0.90227675765880244, 2.0694872848003683, -2.3503551906019702]
name: panda-box-03
description: "varm bench-scenes: family box, arm panda, seed 1"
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
start: [-0.078348136600858306, -0.83221424599084259, 0.072471263716509027, -2.4731888608560313, 0.086265254073753711, 1.540783241548688, 0.79729451905146476]
goal: [-0.17995476922739789, -0.3885433850562513, 0.24708470061809551]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [-0.13381277381359416, -0.36145697682608169, 0.14173300730293087], size: [0.29159271254363917, 0.37526229320389665, 0.013285151459320785], rpy: [0, 0, -1.4481832435273168]}}
  - {box: {center: [-0.15083212823932649, -0.22334790321356812, 0.26246694412546429], size: [0.013285151459320799, 0.37526229320389665, 0.22818272218574601], rpy: [0, 0, -1.4481832435273168]}}
  - {box: {center: [-0.11679341938786181, -0.49956605043859537, 0.26246694412546429], size: [0.013285151459320785, 0.37526229320389665, 0.22818272218574601], rpy: [0, 0, -1.4481832435273168]}}
  - {box: {center: [-0.31344256008484395, -0.38359298076848997, 0.26246694412546429], size: [0.26502240962499757, 0.013285151459320799, 0.22818272218574601], rpy: [0, 0, -1.4481832435273168]}}
  - {box: {center: [0.045817012457655598, -0.33932097288367352, 0.26246694412546429], size: [0.26502240962499757, 0.013285151459320799, 0.22818272218574601], rpy: [0, 0, -1.4481832435273168]}}
