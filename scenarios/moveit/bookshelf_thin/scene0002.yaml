# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0002, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_thin_0002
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
    position: [0.16861, -0.750551, -0.189905, -2.547207, 0.023056, 1.64735, 0.822253, 0.035, 0.035]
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
        position: {x: 0.488689, y: 0.014765, z: 0}
        orientation: {x: 0, y: 0, z: 0.04635, w: 0.998925}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.31776, 0.01, 1.183495]}
        - {type: 1, dimensions: [0.31776, 0.01, 1.183495]}
        - {type: 1, dimensions: [0.01, 0.784292, 1.183495]}
        - {type: 1, dimensions: [0.31776, 0.764292, 0.01]}
        - {type: 1, dimensions: [0.31776, 0.764292, 0.01]}
        - {type: 1, dimensions: [0.31776, 0.764292, 0.01]}
        - {type: 1, dimensions: [0.31776, 0.764292, 0.01]}
        - {type: 1, dimensions: [0.31776, 0.764292, 0.01]}
        - {type: 1, dimensions: [0.31776, 0.764292, 0.207115]}
        - {type: 1, dimensions: [0.31776, 0.01, 1.183495]}
      primitive_poses:
        - position: {x: 0.15888, y: -0.387146, z: 0.591747}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15888, y: 0.387146, z: 0.591747}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.32276, y: 0, z: 0.591747}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15888, y: 0, z: 0.212115}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15888, y: 0, z: 0.457157}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15888, y: 0, z: 0.71326}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15888, y: 0, z: 0.945057}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15888, y: 0, z: 1.178495}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15888, y: 0, z: 0.103558}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15888, y: 0, z: 0.591747}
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
