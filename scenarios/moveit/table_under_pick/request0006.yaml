# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0006, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
# The goal's tool frame (panda_hand_tcp in panda_link0): position [0.435008, -0.178727, 0.178016], orientation {x, y, z, w} [0.228526, 0.687805, -0.217241, 0.653840]
workspace_parameters:
  header: {frame_id: panda_link0}
  min_corner: {x: -1.5, y: -1.5, z: -1.5}
  max_corner: {x: 1.5, y: 1.5, z: 1.5}
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.549704, 0.314658, -1.002411, -2.730146, -2.214992, 1.872494, 0.760011, 0.035, 0.035]
  is_diff: false
goal_constraints:
  - name: goal
    joint_constraints:
      - {joint_name: panda_joint1, position: 1.080265, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 0.385186, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -1.178212, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.799169, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: -2.582484, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.969481, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 0.988095, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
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
