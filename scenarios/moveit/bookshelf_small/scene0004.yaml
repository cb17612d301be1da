# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_small 0004, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_small_0004
robot_model_name: panda
fixed_frame_transforms:
  - header: {frame_id: panda_link0}
    child_frame_id: panda_link0
    transform:
      translation: {x: 0, y: 0, z: 0}
      rotation: {x: 0, y: 0, z: 0, w: 1}
robot_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0.031683, -0.672897, -0.063437, -2.545353, -0.169604, 1.445272, 0.65338, 0.035, 0.035]
  attached_collision_objects: []
  is_diff: false
world:
  collision_objects:
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0, y: 0, z: -0.011}
        orientation: {x: 0, y: 0, z: 0, w: 1}
      id: floor
      primitives:
        - {type: 1, dimensions: [2.4, 2.4, 0.02]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.457921, y: 0.130232, z: 0}
        orientation: {x: 0, y: 0, z: 0.22912, w: 0.973398}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.317613, 0.02, 1.114414]}
        - {type: 1, dimensions: [0.317613, 0.02, 1.114414]}
        - {type: 1, dimensions: [0.02, 0.76252, 1.114414]}
        - {type: 1, dimensions: [0.317613, 0.72252, 0.02]}
        - {type: 1, dimensions: [0.317613, 0.72252, 0.02]}
        - {type: 1, dimensions: [0.317613, 0.72252, 0.02]}
        - {type: 1, dimensions: [0.317613, 0.72252, 0.02]}
        - {type: 1, dimensions: [0.317613, 0.72252, 0.20967]}
      primitive_poses:
        - position: {x: 0.158806, y: -0.37126, z: 0.557207}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.158806, y: 0.37126, z: 0.557207}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.327613, y: 0, z: 0.557207}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.158806, y: 0, z: 0.21967}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.158806, y: 0, z: 0.528801}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.158806, y: 0, z: 0.8063}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.158806, y: 0, z: 1.104414}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.158806, y: 0, z: 0.104835}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_rightfinger]
  entry_values:
    - {enabled: [false, true, true]}
    - {enabled: [true, false, true]}
    - {enabled: [true, true, false]}
is_diff: false
