# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_tall 0001, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
# The goal's tool frame (panda_hand_tcp in panda_link0): position [0.406098, -0.388533, 0.522692], orientation {x, y, z, w} [0.337252, 0.659729, -0.305685, 0.597977]
workspace_parameters:
  header: {frame_id: panda_link0}
  min_corner: {x: -1.5, y: -1.5, z: -1.5}
  max_corner: {x: 1.5, y: 1.5, z: 1.5}
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [-0.071763, -0.78491, -0.034791, -2.323807, 0.032898, 1.557219, 0.952879, 0.035, 0.035]
  is_diff: false
goal_constraints:
  - name: goal
    joint_constraints:
      - {joint_name: panda_joint1, position: -0.661887, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: -0.371307, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -0.120814, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.264965, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: -2.491736, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 2.851507, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 0.128659, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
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
