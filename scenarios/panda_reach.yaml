# The Franka Emika Panda (robots/panda.urdf) takes its TCP from the ready pose
# to a point ahead, to the left and below, under the PD law of eq. (17)
# (no gravity). Run:
#   build/varm simulate scenarios/panda_reach.yaml
name: panda_reach
arm:
  urdf: ../robots/panda.urdf      # relative to this file
  base_link: panda_link0
  tip_link: panda_hand_tcp
  link_radius: 0.06
task: [x, y, z]
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]   # rad, the ready pose
goal: [0.5, 0.2, 0.4]                             # m, in panda_link0's frame
simulation:
  duration: 10
  gains: {k: 40, b: 4}
  end_point: {rule: goal, step: 0.05}
