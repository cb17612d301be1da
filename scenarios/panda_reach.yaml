# The Franka Emika Panda (robots/panda.urdf) takes its TCP from the ready pose
# to a point ahead, to the left and below, under the PD law of eq. (17)
# (no gravity), checked against a table top and a box on it (the obstacles of a
# spatial arm are checked along the motion, not avoided). Run:
#   build/varm simulate scenarios/panda_reach.yaml
name: panda_reach
arm:
  urdf: ../robots/panda.urdf      # relative to this file
  base_link: panda_link0
  tip_link: panda_hand_tcp
  link_radius: 0.04                # every link a capsule of 4 cm
  ignore_self_pairs: [[2, 4]]      # one capsule per link: 2 and 4 always overlap at the elbow
task: [x, y, z]
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]   # rad, the ready pose
goal: [0.5, 0.2, 0.4]                             # m, in panda_link0's frame
simulation:
  duration: 10
  gains: {k: 40, b: 4}
  end_point: {rule: goal, step: 0.05}
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [0.5, -0.3, 0.1], size: [0.2, 0.2, 0.2]}}
