# A moveit_msgs/MotionPlanRequest as YAML: a pose goal of panda_link8 (the
# flange, fixed to the tip panda_hand_tcp) with a point offset, and a second
# Constraints entry with a position alone of the tip (tests/io/read/test_moveit_request.cpp).
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
goal_constraints:
  - position_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_link8
        target_point_offset: {x: 0, y: 0, z: 0.05}
        constraint_region:
          primitives:
            - type: 2
              dimensions: [0.002]
          primitive_poses:
            - position: {x: 0.45, y: 0.1, z: 0.35}
              orientation: {x: 0, y: 0, z: 0, w: 1}
        weight: 1
    orientation_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_link8
        orientation: {x: 1, y: 0, z: 0, w: 0}       # pointing down
        absolute_x_axis_tolerance: 0.02
        absolute_y_axis_tolerance: 0.01
        absolute_z_axis_tolerance: 0.03
        weight: 1
  - position_constraints:
      - header: {frame_id: world}
        link_name: panda_hand_tcp
        constraint_region:
          primitives:
            - type: 1
              dimensions: [0.004, 0.006, 0.01]
          primitive_poses:
            - position: {x: 0.4, y: -0.1, z: 0.3}
group_name: panda_arm
allowed_planning_time: 1.0
