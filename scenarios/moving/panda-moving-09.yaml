# A dynamic benchmark scene for robots/panda.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm panda --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 2.3 s, and these obstacles
# meet it: obstacles[2] at t = 1.6 s, obstacles[3] at t = 1.53 s
# goal configuration (rad; its end-point is the goal): [-1.0832662570463356, 1.0034294118256453, 1.9891670260328129, -0.48200337944355143, -2.6856501312326566, 1.7238996588514468, -2.1719659235921549]
name: panda-moving-09
description: "varm bench-scenes --moving: arm panda, seed 1"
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
start: [0.011582587973883979, -0.71176540421861045, -0.093211631982542661, -2.2636418732610353, -0.14937553476122456, 1.6527793525398933, 0.82473190185804857]
goal: [0.4603928535356196, -0.62267439963311433, 0.77052998424013952]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [1.653901744398433, 0.63114947541622224, 1.3512290408975869], radius: 0.11994703847890717, path: [[0, 1.653901744398433, 0.63114947541622224, 1.3512290408975869], [1.6041175147180382, 0.67518443015139507, -0.11102946394557148, 0.83026881636089833], [2.7681401145074478, 0.15818962641104495, -0.85370257359494461, 0.98841715645966244]]}}
  - {box: {center: [1.6930871494309816, -0.021255300580271863, 0.60725526526434159], size: [0.13728627430319046, 0.20558721196405899, 0.12541867856922784], rpy: [0, 0, -1.0399921694084231], path: [[0, 1.6930871494309816, -0.021255300580271863, 0.60725526526434159], [1.5306460016197254, 0.52781539733221439, 0.077912294957077466, 0.82349362382726832], [2.6976036082570545, 0.53266895862996566, -0.10509329701801171, 0.90214096398397337]]}}
  - {sphere: {center: [-0.44788055930524046, -0.15212734851084062, 0.69298051808141725], radius: 0.056900238569933252, path: [[0, -0.44788055930524046, -0.15212734851084062, 0.69298051808141725], [0.23458850731393482, -0.26321056893987332, -0.16760067940230755, 0.69800396110068719], [1.7029238868086529, 0.30005534210413437, 1.1328160828474403, 0.62753702980354087]]}}
limits:
  acceleration: [3.75, 1.875, 2.5, 3.125, 3.75, 5, 5]
simulation: {duration: 10}
