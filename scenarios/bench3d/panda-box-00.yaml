# A 3D benchmark scene (box) for robots/panda.urdf, written by
#   varm bench-scenes scenarios/bench3d --arm panda --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1
# The start and the goal configuration keep more than 2 cm from the obstacles and from
# the arm itself; the straight joint-space line between them collides.
# goal configuration (rad; its end-point is the goal): [-0.58016099743241067, 0.67628167028658259, -1.60339930570413, -2.498914668931246, 0.12520106834121636, 2.078256076236821, -1.9462699253800038]
name: panda-box-00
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
start: [0.1249438667336423, -0.67554014692076136, 0.012947347339929527, -2.3248654672723448, -0.0069093235603452374, 1.5973320287447674, 0.78573953602447622]
goal: [-0.2902827097895791, -0.25734362783814008, 0.19758765662587349]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [-0.29137377596183639, -0.29829396079424331, 0.10247603621014159], size: [0.37933566702958432, 0.35404525728639591, 0.01721880351066335], rpy: [0, 0, -1.8366627641934705]}}
  - {box: {center: [-0.24380151277123968, -0.12359697889094934, 0.20869837906060928], size: [0.01721880351066335, 0.35404525728639591, 0.19522588219027207], rpy: [0, 0, -1.8366627641934705]}}
  - {box: {center: [-0.3389460391524331, -0.47299094269753716, 0.20869837906060928], size: [0.01721880351066335, 0.35404525728639591, 0.19522588219027207], rpy: [0, 0, -1.8366627641934705]}}
  - {box: {center: [-0.4538698396027257, -0.25404416653483491, 0.20869837906060928], size: [0.34489806000825762, 0.01721880351066335, 0.19522588219027207], rpy: [0, 0, -1.8366627641934705]}}
  - {box: {center: [-0.12887771232094702, -0.34254375505365164, 0.20869837906060928], size: [0.34489806000825762, 0.01721880351066335, 0.19522588219027207], rpy: [0, 0, -1.8366627641934705]}}
