# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_tall 0001, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_tall_0001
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
    position: [-0.071763, -0.78491, -0.034791, -2.323807, 0.032898, 1.557219, 0.952879, 0.035, 0.035]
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
        position: {x: 0.381025, y: -0.313751, z: 0}
        orientation: {x: 0, y: 0, z: -0.427957, w: 0.903799}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.300375, 0.025, 1.199289]}
        - {type: 1, dimensions: [0.300375, 0.025, 1.199289]}
        - {type: 1, dimensions: [0.025, 0.621875, 1.199289]}
        - {type: 1, dimensions: [0.300375, 0.571875, 0.025]}
        - {type: 1, dimensions: [0.300375, 0.571875, 0.025]}
        - {type: 1, dimensions: [0.300375, 0.571875, 0.025]}
        - {type: 1, dimensions: [0.300375, 0.571875, 0.025]}
        - {type: 1, dimensions: [0.300375, 0.571875, 0.025]}
        - {type: 1, dimensions: [0.300375, 0.571875, 0.072226]}
      primitive_poses:
        - position: {x: 0.150188, y: -0.298438, z: 0.599644}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.150188, y: 0.298438, z: 0.599644}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.312875, y: 0, z: 0.599644}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.150188, y: 0, z: 0.084726}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.150188, y: 0, z: 0.351536}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.150188, y: 0, z: 0.63568}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.150188, y: 0, z: 0.897157}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.150188, y: 0, z: 1.186789}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.150188, y: 0, z: 0.036113}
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
