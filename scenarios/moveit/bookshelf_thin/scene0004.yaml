# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0004, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: bookshelf_thin_0004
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
    position: [0.944614, -0.646997, -1.094375, -2.471133, -2.861786, 2.503336, -0.007332, 0.035, 0.035]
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
        position: {x: 0.395492, y: -0.264907, z: 0}
        orientation: {x: 0, y: 0, z: -0.219532, w: 0.975605}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.292324, 0.01, 0.786485]}
        - {type: 1, dimensions: [0.292324, 0.01, 0.786485]}
        - {type: 1, dimensions: [0.01, 0.821728, 0.786485]}
        - {type: 1, dimensions: [0.292324, 0.801728, 0.01]}
        - {type: 1, dimensions: [0.292324, 0.801728, 0.01]}
        - {type: 1, dimensions: [0.292324, 0.801728, 0.01]}
        - {type: 1, dimensions: [0.292324, 0.801728, 0.01]}
        - {type: 1, dimensions: [0.292324, 0.801728, 0.072923]}
        - {type: 1, dimensions: [0.292324, 0.01, 0.786485]}
      primitive_poses:
        - position: {x: 0.146162, y: -0.405864, z: 0.393242}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.146162, y: 0.405864, z: 0.393242}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.297324, y: 0, z: 0.393242}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.146162, y: 0, z: 0.077923}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.146162, y: 0, z: 0.30808}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.146162, y: 0, z: 0.538671}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.146162, y: 0, z: 0.781485}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.146162, y: 0, z: 0.036461}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.146162, y: 0, z: 0.393242}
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
