# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0009, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
# The goal's tool frame (panda_hand_tcp in panda_link0): position [0.561678, -0.393362, 0.231611], orientation {x, y, z, w} [-0.014631, 0.706095, 0.014667, 0.707814]
workspace_parameters:
  header: {frame_id: panda_link0}
  min_corner: {x: -1.5, y: -1.5, z: -1.5}
  max_corner: {x: 1.5, y: 1.5, z: 1.5}
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.128501, -0.694565, -0.068574, -2.388213, -0.007451, 1.733359, 0.820253, 0.035, 0.035]
  is_diff: false
goal_constraints:
  - name: goal
    joint_constraints:
      - {joint_name: panda_joint1, position: -0.550096, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 0.481794, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -0.26964, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.07822, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 2.264672, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.876483, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 1.317698, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
pipeline_id: ompl
planner_id: RRTConnectkConfigDefault
group_name: panda_arm
num_planning_attempts: 1
allowed_planning_time: 10
max_velocity_scaling_factor: 1
max_acceleration_scaling_factor: 1
