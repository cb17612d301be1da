# A moveit_msgs/MotionPlanRequest as YAML: a joint goal (tests/io/read/test_moveit_request.cpp).
workspace_parameters:
  header: {frame_id: world}
  min_corner: {x: -1, y: -1, z: -1}
  max_corner: {x: 1, y: 1, z: 1}
start_state:
  joint_state:
    header: {frame_id: world}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7,
           panda_finger_joint1]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.03]
  is_diff: false
goal_constraints:
  - name: ""
    joint_constraints:
      - {joint_name: panda_joint1, position: 0.5, tolerance_above: 0.001, tolerance_below: 0.002, weight: 1}
      - {joint_name: panda_joint2, position: -0.5, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: 0.1, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.0, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 0.2, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.8, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 0.6, tolerance_above: 0.0005, tolerance_below: 0.001, weight: 1}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
path_constraints: {name: "", joint_constraints: [], position_constraints: [], orientation_constraints: [], visibility_constraints: []}
trajectory_constraints: {constraints: []}
pipeline_id: ompl
planner_id: RRTConnect
group_name: panda_arm
num_planning_attempts: 1
allowed_planning_time: 5.0
max_velocity_scaling_factor: 1.0
max_acceleration_scaling_factor: 1.0
