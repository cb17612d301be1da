# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0009, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_thin_0009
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
    position: [-0.128501, -0.694565, -0.068574, -2.388213, -0.007451, 1.733359, 0.820253, 0.035, 0.035]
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
        position: {x: 0.502478, y: -0.140286, z: 0}
        orientation: {x: 0, y: 0, z: -0.04029, w: 0.999188}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.345346, 0.01, 1.087832]}
        - {type: 1, dimensions: [0.345346, 0.01, 1.087832]}
        - {type: 1, dimensions: [0.01, 0.813468, 1.087832]}
        - {type: 1, dimensions: [0.345346, 0.793468, 0.01]}
        - {type: 1, dimensions: [0.345346, 0.793468, 0.01]}
        - {type: 1, dimensions: [0.345346, 0.793468, 0.01]}
        - {type: 1, dimensions: [0.345346, 0.793468, 0.01]}
        - {type: 1, dimensions: [0.345346, 0.793468, 0.01]}
        - {type: 1, dimensions: [0.345346, 0.793468, 0.137043]}
        - {type: 1, dimensions: [0.345346, 0.01, 1.087832]}
      primitive_poses:
        - position: {x: 0.172673, y: -0.401734, z: 0.543916}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.172673, y: 0.401734, z: 0.543916}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.350346, y: 0, z: 0.543916}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.172673, y: 0, z: 0.142043}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.172673, y: 0, z: 0.370933}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.172673, y: 0, z: 0.619278}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.172673, y: 0, z: 0.861942}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.172673, y: 0, z: 1.082832}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.172673, y: 0, z: 0.068521}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.172673, y: 0, z: 0.543916}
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
