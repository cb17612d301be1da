# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0005, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_thin_0005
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
    position: [-0.097854, -0.614284, -0.058655, -2.412899, -0.100751, 1.720869, 0.599489, 0.035, 0.035]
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
        position: {x: 0.353923, y: 0.288295, z: 0}
        orientation: {x: 0, y: 0, z: 0.433801, w: 0.901009}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.350633, 0.01, 0.794674]}
        - {type: 1, dimensions: [0.350633, 0.01, 0.794674]}
        - {type: 1, dimensions: [0.01, 0.797561, 0.794674]}
        - {type: 1, dimensions: [0.350633, 0.777561, 0.01]}
        - {type: 1, dimensions: [0.350633, 0.777561, 0.01]}
        - {type: 1, dimensions: [0.350633, 0.777561, 0.01]}
        - {type: 1, dimensions: [0.350633, 0.777561, 0.01]}
        - {type: 1, dimensions: [0.350633, 0.777561, 0.057031]}
        - {type: 1, dimensions: [0.350633, 0.01, 0.794674]}
      primitive_poses:
        - position: {x: 0.175317, y: -0.39378, z: 0.397337}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.175317, y: 0.39378, z: 0.397337}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.355633, y: 0, z: 0.397337}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.175317, y: 0, z: 0.062031}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.175317, y: 0, z: 0.306876}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.175317, y: 0, z: 0.55512}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.175317, y: 0, z: 0.789674}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.175317, y: 0, z: 0.028515}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.175317, y: 0, z: 0.397337}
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
