# A MotionBenchMaker-layout problem for robots/panda.urdf: table_pick 0010, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_pick_0010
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
    position: [1.47498, -0.855037, -1.339342, -2.799986, 2.896133, 2.260674, 0.115602, 0.035, 0.035]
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
        position: {x: 0.648354, y: 0.018359, z: 0}
        orientation: {x: 0, y: 0, z: 0.1093, w: 0.994009}
      id: table
      primitives:
        - {type: 1, dimensions: [0.5184, 0.943662, 0.03]}
        - {type: 3, dimensions: [0.201949, 0.025]}
        - {type: 3, dimensions: [0.201949, 0.025]}
        - {type: 3, dimensions: [0.201949, 0.025]}
        - {type: 3, dimensions: [0.201949, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.216949}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.2092, y: -0.421831, z: 0.100974}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.2092, y: -0.421831, z: 0.100974}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.2092, y: 0.421831, z: 0.100974}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.2092, y: 0.421831, z: 0.100974}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.560308, y: -0.185906, z: 0.231949}
        orientation: {x: 0, y: 0, z: -0.95305, w: 0.302812}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.150782, 0.025679]}
        - {type: 3, dimensions: [0.01, 0.029679]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.075391}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.155782}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.809885, y: 0.122636, z: 0.231949}
        orientation: {x: 0, y: 0, z: -0.723785, w: 0.690026}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.156743, 0.021199]}
        - {type: 3, dimensions: [0.01, 0.025199]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.078372}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.161743}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.507865, y: 0.199395, z: 0.231949}
        orientation: {x: 0, y: 0, z: 0.031102, w: 0.999516}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.137002, 0.026612]}
        - {type: 3, dimensions: [0.01, 0.030612]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.068501}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.142002}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.705301, y: 0.344613, z: 0.231949}
        orientation: {x: 0, y: 0, z: -0.850644, w: 0.525742}
      id: item4
      primitives:
        - {type: 3, dimensions: [0.148706, 0.023079]}
        - {type: 3, dimensions: [0.01, 0.027079]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.074353}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.153706}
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
