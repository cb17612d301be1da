# The Panda from the ready pose to a joint configuration beside the box of
# panda_table_box (the gripper down at about [0.5, -0.2, 0.4]),
# every joint within 0.001 rad. Run:
#   build/varm plan scenarios/panda_joint_goal.yaml --html out/joint_goal.html
name: panda_joint_goal
arm:
  urdf: ../robots/panda.urdf
  tip_link: panda_hand_tcp
  srdf: ../robots/panda.srdf
points: [{joint: 4}, {link: 4, at: 0.5}, {joint: 6}, {link: 7, at: 0.5}]
task: [x, y, z]
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]   # rad, the ready pose
goal: {joints: [-0.64, -0.0725, 0.2515, -1.9637, 0.0195, 1.8936, 0.39], tolerance: 0.001}   # rad
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [0.5, 0.0, 0.1], size: [0.6, 0.8, 0.2]}}     # the table, top at z = 0.2
  - {box: {center: [0.5, 0.0, 0.25], size: [0.08, 0.08, 0.1]}}  # a box on it
