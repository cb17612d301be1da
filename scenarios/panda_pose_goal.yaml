# The Panda from the ready pose to a pose of its tool frame beside the box of
# panda_table_box: the gripper pointing down (rpy [pi, 0, 0] turns the tool's
# z axis down), within 1 mm and 0.01 rad. Run:
#   build/varm plan scenarios/panda_pose_goal.yaml --html out/pose_goal.html
name: panda_pose_goal
arm:
  urdf: ../robots/panda.urdf
  tip_link: panda_hand_tcp
  srdf: ../robots/panda.srdf
points: [{joint: 4}, {link: 4, at: 0.5}, {joint: 6}, {link: 7, at: 0.5}]
task: [x, y, z]
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]   # rad, the ready pose
goal:
  position: [0.5, 0.2, 0.4]                       # m, in panda_link0's frame
  rpy: [3.14159265, 0, 0]                         # rad
  position_tolerance: 0.001
  orientation_tolerance: 0.01
obstacles:
  - {ground: {z: 0}}
  - {box: {center: [0.5, 0.0, 0.1], size: [0.6, 0.8, 0.2]}}     # the table, top at z = 0.2
  - {box: {center: [0.5, 0.0, 0.25], size: [0.08, 0.08, 0.1]}}  # a box on it
