# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_small 0007, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_small_0007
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
    position: [-0.004578, -0.703889, 0.003192, -2.381316, 0.126895, 1.550632, 0.736043, 0.035, 0.035]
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
        position: {x: 0.457191, y: 0.17081, z: 0}
        orientation: {x: 0, y: 0, z: 0.114863, w: 0.993381}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.332402, 0.02, 0.794669]}
        - {type: 1, dimensions: [0.332402, 0.02, 0.794669]}
        - {type: 1, dimensions: [0.02, 0.766577, 0.794669]}
        - {type: 1, dimensions: [0.332402, 0.726577, 0.02]}
        - {type: 1, dimensions: [0.332402, 0.726577, 0.02]}
        - {type: 1, dimensions: [0.332402, 0.726577, 0.02]}
        - {type: 1, dimensions: [0.332402, 0.726577, 0.19787]}
      primitive_poses:
        - position: {x: 0.166201, y: -0.373288, z: 0.397334}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166201, y: 0.373288, z: 0.397334}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.342402, y: 0, z: 0.397334}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166201, y: 0, z: 0.20787}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166201, y: 0, z: 0.495634}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166201, y: 0, z: 0.784669}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166201, y: 0, z: 0.098935}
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
