# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0003, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_thin_0003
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
    position: [-0.189192, -0.816429, 0.180845, -2.433352, 0.015503, 1.447748, 0.868065, 0.035, 0.035]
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
        position: {x: 0.479231, y: 0.020645, z: 0}
        orientation: {x: 0, y: 0, z: 0.114142, w: 0.993464}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.328612, 0.01, 0.894686]}
        - {type: 1, dimensions: [0.328612, 0.01, 0.894686]}
        - {type: 1, dimensions: [0.01, 0.824046, 0.894686]}
        - {type: 1, dimensions: [0.328612, 0.804046, 0.01]}
        - {type: 1, dimensions: [0.328612, 0.804046, 0.01]}
        - {type: 1, dimensions: [0.328612, 0.804046, 0.01]}
        - {type: 1, dimensions: [0.328612, 0.804046, 0.01]}
        - {type: 1, dimensions: [0.328612, 0.804046, 0.147479]}
        - {type: 1, dimensions: [0.328612, 0.01, 0.894686]}
      primitive_poses:
        - position: {x: 0.164306, y: -0.407023, z: 0.447343}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164306, y: 0.407023, z: 0.447343}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.333612, y: 0, z: 0.447343}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164306, y: 0, z: 0.152479}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164306, y: 0, z: 0.405891}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164306, y: 0, z: 0.630105}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164306, y: 0, z: 0.889686}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164306, y: 0, z: 0.07374}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.164306, y: 0, z: 0.447343}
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
