# A MotionBenchMaker-layout problem for robots/panda.urdf: table_pick 0005, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_pick_0005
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
    position: [0.674477, 0.19997, 0.203295, -1.837235, 0.066803, 2.191151, 1.988637, 0.035, 0.035]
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
        position: {x: 0.56953, y: 0.201166, z: 0}
        orientation: {x: 0, y: 0, z: 0.239998, w: 0.970773}
      id: table
      primitives:
        - {type: 1, dimensions: [0.488294, 0.837896, 0.03]}
        - {type: 3, dimensions: [0.185833, 0.025]}
        - {type: 3, dimensions: [0.185833, 0.025]}
        - {type: 3, dimensions: [0.185833, 0.025]}
        - {type: 3, dimensions: [0.185833, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.200833}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.194147, y: -0.368948, z: 0.092917}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.194147, y: -0.368948, z: 0.092917}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.194147, y: 0.368948, z: 0.092917}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.194147, y: 0.368948, z: 0.092917}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.494448, y: 0.38928, z: 0.215833}
        orientation: {x: 0, y: 0, z: -0.745776, w: 0.666196}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.148419, 0.021135]}
        - {type: 3, dimensions: [0.01, 0.025135]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.07421}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.153419}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.408135, y: 0.506885, z: 0.215833}
        orientation: {x: 0, y: 0, z: -0.058074, w: 0.998312}
      id: item2
      primitives:
        - {type: 1, dimensions: [0.061429, 0.044869, 0.057907]}
        - {type: 1, dimensions: [0.067429, 0.050869, 0.015]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.028954}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.065407}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.446093, y: 0.150488, z: 0.215833}
        orientation: {x: 0, y: 0, z: 0.959322, w: 0.282314}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.093766, 0.022123]}
        - {type: 3, dimensions: [0.01, 0.026123]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.046883}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.098766}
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
