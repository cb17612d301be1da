# A 3D benchmark scene (tabletop) for robots/panda.urdf, written by
#   varm bench-scenes scenarios/bench3d --arm panda --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1
# The start and the goal configuration keep more than 2 cm from the obstacles and from
# the arm itself; the straight joint-space line between them collides.
# goal configuration (rad; its end-point is the goal): [1.2092939942596455, 0.15577903482957711, 2.5389976273575976, -2.6105980124118982, -2.1256865728224597, 2.2079010927521536, 1.3179774531180266]
name: panda-tabletop-04
description: "varm bench-scenes: family tabletop, arm panda, seed 1"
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
start: [-0.1295293184698863, -0.88975716814838057, -0.080546336103008639, -2.222249341809921, 0.034837666717993654, 1.6697205508346595, 0.85385588627190456]
goal: [-0.47221540493835812, -0.21582961263326217, 0.27845777198383537]
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [-0.42049993405105401, -0.20421258227048147, 0.095266052866137346], size: [0.46352041338397265, 0.82528064293945369, 0.19053210573227469], rpy: [0, 0, -2.6852184979555815]}}
  - {cylinder: {center: [-0.24805160000211221, -0.1099368226966593, 0.25659872343589518], axis: [0, 0, 1], radius: 0.025677524944776042, length: 0.13213323540724092}}
  - {box: {center: [-0.37872638234183292, -0.13212640180006974, 0.29448986987163839], size: [0.066915617418929652, 0.047021299811639369, 0.20791552827872745], rpy: [0, 0, -3.0158772153075062]}}
  - {cylinder: {center: [-0.46862002134970715, -0.0024792751360502019, 0.28995735037664205], axis: [0, 0, 1], radius: 0.029435812287782168, length: 0.19885048928873478}}
  - {box: {center: [-0.62032362440440048, -0.1265525555677329, 0.28638531130209699], size: [0.056199650950871094, 0.072530028555853249, 0.19170641113964459], rpy: [0, 0, -1.1660489415655242]}}
  - {sphere: {center: [-0.29872302086212393, -0.0179077806388242, 0.22326484272797495], radius: 0.032732736995700264}}
  - {cylinder: {center: [-0.47005139039170241, -0.0060093789900377559, 0.29835596189387592], axis: [0, 0, 1], radius: 0.02861044709953061, length: 0.21564771232320246}}
  - {cylinder: {center: [-0.47761730659523399, 0.016156724532031042, 0.28656265595418962], axis: [0, 0, 1], radius: 0.053732659023948373, length: 0.19206110044382985}}
