# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_small 0010, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: bookshelf_small_0010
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
    position: [0.848568, -0.418533, 0.041492, -2.2841, 2.434435, 2.76309, 1.472542, 0.035, 0.035]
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
        position: {x: 0.40803, y: 0.303152, z: 0}
        orientation: {x: 0, y: 0, z: 0.421695, w: 0.906738}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.341799, 0.02, 1.005882]}
        - {type: 1, dimensions: [0.341799, 0.02, 1.005882]}
        - {type: 1, dimensions: [0.02, 0.702863, 1.005882]}
        - {type: 1, dimensions: [0.341799, 0.662863, 0.02]}
        - {type: 1, dimensions: [0.341799, 0.662863, 0.02]}
        - {type: 1, dimensions: [0.341799, 0.662863, 0.02]}
        - {type: 1, dimensions: [0.341799, 0.662863, 0.02]}
        - {type: 1, dimensions: [0.341799, 0.662863, 0.1417]}
      primitive_poses:
        - position: {x: 0.170899, y: -0.341431, z: 0.502941}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170899, y: 0.341431, z: 0.502941}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.351799, y: 0, z: 0.502941}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170899, y: 0, z: 0.1517}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170899, y: 0, z: 0.415895}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170899, y: 0, z: 0.728019}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170899, y: 0, z: 0.995882}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170899, y: 0, z: 0.07085}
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
