# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_small 0003, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_small_0003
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
    position: [0.149627, -0.775129, -0.092567, -2.287284, 0.173943, 1.733783, 0.696048, 0.035, 0.035]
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
        position: {x: 0.511551, y: 0.004036, z: 0}
        orientation: {x: 0, y: 0, z: 0.110418, w: 0.993885}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.326373, 0.02, 0.778982]}
        - {type: 1, dimensions: [0.326373, 0.02, 0.778982]}
        - {type: 1, dimensions: [0.02, 0.778033, 0.778982]}
        - {type: 1, dimensions: [0.326373, 0.738033, 0.02]}
        - {type: 1, dimensions: [0.326373, 0.738033, 0.02]}
        - {type: 1, dimensions: [0.326373, 0.738033, 0.02]}
        - {type: 1, dimensions: [0.326373, 0.738033, 0.165214]}
      primitive_poses:
        - position: {x: 0.163186, y: -0.379017, z: 0.389491}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.163186, y: 0.379017, z: 0.389491}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.336373, y: 0, z: 0.389491}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.163186, y: 0, z: 0.175214}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.163186, y: 0, z: 0.493293}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.163186, y: 0, z: 0.768982}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.163186, y: 0, z: 0.082607}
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
