# A 3D benchmark scene (box) for robots/panda.urdf, written by
#   varm bench-scenes scenarios/bench3d --arm panda --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1
# The start and the goal configuration keep more than 2 cm from the obstacles and from
# the arm itself; the straight joint-space line between them collides.
# goal configuration (rad; its end-point is the goal): [-1.2514455905923552, 0.054194682049515608, -1.2221550283992377, -2.7997947456317722, -2.2508223518236727, 2.720730363633602, 2.6142786854799756]
name: panda-box-02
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
start: [0.011710444373590895, -0.80086305956126747, 0.11186598169512255, -2.4525795533678374, 0.010083522918319793, 1.4816840635505895, 0.82941924655631993]
goal: [-0.29616360499410183, -0.21284437248048343, 0.09499088693397259]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [-0.22768712668670954, -0.26184843289914417, 0.013952434813583978], size: [0.3493093852247609, 0.42193553970893283, 0.012366421764466215], rpy: [0, 0, -2.1193003847146974]}}
  - {box: {center: [-0.13984418947813104, -0.11809079470582554, 0.15459742451868191], size: [0.012366421764466201, 0.42193553970893283, 0.26892355764572967], rpy: [0, 0, -2.1193003847146974]}}
  - {box: {center: [-0.31553006389528804, -0.40560607109246283, 0.15459742451868191], size: [0.012366421764466201, 0.42193553970893283, 0.26892355764572967], rpy: [0, 0, -2.1193003847146974]}}
  - {box: {center: [-0.40243091260214248, -0.15507144625223868, 0.15459742451868191], size: [0.3245765416958285, 0.012366421764466215, 0.26892355764572967], rpy: [0, 0, -2.1193003847146974]}}
  - {box: {center: [-0.052943340771276604, -0.36862541954604972, 0.15459742451868191], size: [0.3245765416958285, 0.012366421764466229, 0.26892355764572967], rpy: [0, 0, -2.1193003847146974]}}
