# A 3D benchmark scene (window) for robots/panda.urdf, written by
#   varm bench-scenes scenarios/bench3d --arm panda --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1
# The start and the goal configuration keep more than 2 cm from the obstacles and from
# the arm itself; the straight joint-space line between them collides.
# goal configuration (rad; its end-point is the goal): [1.1043551222858858, -0.017643350770635724, 0.26361144419245264, -2.4697702103934858, 1.3080072736001482, 2.7370109977377148, 2.0882587229180416]
name: panda-window-04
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
start: [-0.089118762687162595, -0.64713091130671541, 0.018304422899745598, -2.2425802278912261, 0.044061388868283702, 1.4448825075576659, 0.89551416971170072]
goal: [0.10531907053481013, 0.51888336047152461, 0.22998642672489986]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [0.42059036998165378, 0.24476890723956152, 0.51955615162996138], size: [0.045238801420839247, 0.4137524555869509, 1.0391123032599228], rpy: [0, 0, 1.2650725187609211]}}
  - {box: {center: [-0.28122789304649898, 0.46627605421192186, 0.51955615162996138], size: [0.045238801420839247, 0.52742867574267893, 1.0391123032599228], rpy: [0, 0, 1.2650725187609211]}}
  - {box: {center: [0.096782483398388852, 0.34696881411393055, 0.14450082438389267], size: [0.045238801420839247, 0.26535392305677902, 0.28900164876778534], rpy: [0, 0, 1.2650725187609211]}}
  - {box: {center: [0.096782483398388852, 0.34696881411393055, 0.82842528832054474], size: [0.045238801420839247, 0.26535392305677902, 0.42137402987875605], rpy: [0, 0, 1.2650725187609211]}}
