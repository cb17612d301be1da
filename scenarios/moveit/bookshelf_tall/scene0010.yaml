# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_tall 0010, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: bookshelf_tall_0010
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
    position: [-0.712456, -0.255023, 0.546706, -2.258209, 2.895593, 2.546957, 1.136672, 0.035, 0.035]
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
        position: {x: 0.510375, y: 0.002017, z: 0}
        orientation: {x: 0, y: 0, z: -0.121846, w: 0.992549}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.328313, 0.025, 1.414647]}
        - {type: 1, dimensions: [0.328313, 0.025, 1.414647]}
        - {type: 1, dimensions: [0.025, 0.825306, 1.414647]}
        - {type: 1, dimensions: [0.328313, 0.775306, 0.025]}
        - {type: 1, dimensions: [0.328313, 0.775306, 0.025]}
        - {type: 1, dimensions: [0.328313, 0.775306, 0.025]}
        - {type: 1, dimensions: [0.328313, 0.775306, 0.025]}
        - {type: 1, dimensions: [0.328313, 0.775306, 0.025]}
        - {type: 1, dimensions: [0.328313, 0.775306, 0.025]}
      primitive_poses:
        - position: {x: 0.164156, y: -0.400153, z: 0.707323}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164156, y: 0.400153, z: 0.707323}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.340813, y: 0, z: 0.707323}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164156, y: 0, z: 0.022003}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164156, y: 0, z: 0.312943}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164156, y: 0, z: 0.579643}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164156, y: 0, z: 0.849667}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164156, y: 0, z: 1.137065}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164156, y: 0, z: 1.402147}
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
