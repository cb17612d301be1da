# The Panda's joint limits in MoveIt's joint_limits.yaml format (the layout of
# moveit_resources' panda_moveit_config): velocities as the URDF's, and
# accelerations a quarter of Franka's datasheet (15, 7.5, 10, 12.5, 15, 20,
# 20 rad/s^2), as MoveIt's Panda configuration sets them. A scenario names it with
#   limits: {file: ../robots/panda_joint_limits.yaml}
# (a path relative to the scenario; docs/FORMAT.md, "Trajectories").
default_velocity_scaling_factor: 1.0
default_acceleration_scaling_factor: 1.0
joint_limits:
  panda_joint1: {has_velocity_limits: true, max_velocity: 2.175, has_acceleration_limits: true, max_acceleration: 3.75}
  panda_joint2: {has_velocity_limits: true, max_velocity: 2.175, has_acceleration_limits: true, max_acceleration: 1.875}
  panda_joint3: {has_velocity_limits: true, max_velocity: 2.175, has_acceleration_limits: true, max_acceleration: 2.5}
  panda_joint4: {has_velocity_limits: true, max_velocity: 2.175, has_acceleration_limits: true, max_acceleration: 3.125}
  panda_joint5: {has_velocity_limits: true, max_velocity: 2.61, has_acceleration_limits: true, max_acceleration: 3.75}
  panda_joint6: {has_velocity_limits: true, max_velocity: 2.61, has_acceleration_limits: true, max_acceleration: 5.0}
  panda_joint7: {has_velocity_limits: true, max_velocity: 2.61, has_acceleration_limits: true, max_acceleration: 5.0}
  panda_finger_joint1: {has_velocity_limits: true, max_velocity: 0.1, has_acceleration_limits: false, max_acceleration: 0}
  panda_finger_joint2: {has_velocity_limits: true, max_velocity: 0.1, has_acceleration_limits: false, max_acceleration: 0}
