# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0004, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
# The goal's tool frame (panda_hand_tcp in panda_link0): position [0.355147, -0.258382, 0.329466], orientation {x, y, z, w} [0.038179, 0.998423, 0.033774, -0.023535]
workspace_parameters:
  header: {frame_id: panda_link0}
  min_corner: {x: -1.5, y: -1.5, z: -1.5}
  max_corner: {x: 1.5, y: 1.5, z: 1.5}
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.115534, -0.972163, -0.158637, -2.415419, 0.069803, 1.558071, 0.802903, 0.035, 0.035]
  is_diff: false
goal_constraints:
  - name: goal
    joint_constraints:
      - {joint_name: panda_joint1, position: -1.854693, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: -0.638097, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: 1.063279, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.321449, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: 0.576459, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.831793, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 2.8973, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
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
