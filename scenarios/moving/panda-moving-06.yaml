# A dynamic benchmark scene for robots/panda.urdf, written by
#   varm bench-scenes scenarios/moving --moving --arm panda --count 10 --obstacles 3 --speeds 0.1,1 --seed 1
# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The
# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm
# from the arm itself; the straight joint-space line between them is free of the ground. At the
# nominal speed (every joint at most half its velocity limit) it takes 1.88 s, and these obstacles
# meet it: obstacles[2] at t = 1.36 s
# goal configuration (rad; its end-point is the goal): [1.9770485489062142, -1.3211222706666503, -0.43836226202163076, -1.5769598732998449, 2.0721974298578298, 0.28084600613084948, -1.0719337917000473]
name: panda-moving-06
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
start: [-0.06240296230668009, -0.83853044462998327, 0.066807966411996683, -2.2354664087770537, 0.018737350763965183, 1.5746632299384729, 0.69706710502929681]
goal: [0.15633594984044452, -0.33934706283029969, 0.75378725981262062]
obstacles:
  - {ground: {z: 0}}
  - {sphere: {center: [-1.1810363167535758, 0.44729878529089628, 0.38256222044364874], radius: 0.063905572902903302, path: [[0, -1.1810363167535758, 0.44729878529089628, 0.38256222044364874], [1.3551827978586226, -0.046524357867039852, -0.28932541447973137, 0.45124672790902604], [1.8651399463851965, 0.28081351565771545, -0.20460178853213074, 0.31326607057291644]]}}
  - {box: {center: [0.84858616095309036, 0.29391383745967303, 0.28304545015063942], size: [0.24312653106929205, 0.19548320407659275, 0.22471354055746551], rpy: [0, 0, 1.8344103167046786], velocity: [-0.4234904081381855, -0.69555060213895359, 0]}}
  - {box: {center: [-1.0806825762764587, 0.068427033308128979, 0.48465187751883426], size: [0.19776907516390829, 0.23872230554422785, 0.11742687630213081], rpy: [0, 0, -1.8218414792589124], path: [[0, -1.0806825762764587, 0.068427033308128979, 0.48465187751883426], [0.36615875275225618, -0.75826215666267738, 0.14579323344302098, 0.37928577590234275], [1.5464930808763229, -0.80070975704647518, 0.82810585681147841, 0.58775433928261689]]}}
limits:
  acceleration: [3.75, 1.875, 2.5, 3.125, 3.75, 5, 5]
simulation: {duration: 10}
