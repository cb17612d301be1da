# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0005, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
# The goal's tool frame (panda_hand_tcp in panda_link0): position [0.483250, -0.034780, 0.185977], orientation {x, y, z, w} [0.114848, 0.648977, -0.131059, 0.740583]
workspace_parameters:
  header: {frame_id: panda_link0}
  min_corner: {x: -1.5, y: -1.5, z: -1.5}
  max_corner: {x: 1.5, y: 1.5, z: 1.5}
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [1.614696, 0.347401, -1.107901, -2.662444, -2.414865, 2.038504, 0.814695, 0.035, 0.035]
  is_diff: false
goal_constraints:
  - name: goal
    joint_constraints:
      - {joint_name: panda_joint1, position: 1.192991, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint2, position: 0.462426, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint3, position: -0.923571, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint4, position: -2.757207, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint5, position: -2.45506, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint6, position: 1.740139, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
      - {joint_name: panda_joint7, position: 1.00981, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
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
