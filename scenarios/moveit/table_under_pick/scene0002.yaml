# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0002, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: table_under_pick_0002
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
    position: [0.064731, -0.879012, 0.168546, -2.352531, -0.172912, 1.503059, 0.630012, 0.035, 0.035]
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
        position: {x: 0.626675, y: 0.139775, z: 0}
        orientation: {x: 0, y: 0, z: 0.180505, w: 0.983574}
      id: table
      primitives:
        - {type: 1, dimensions: [0.645156, 1.033488, 0.03]}
        - {type: 3, dimensions: [0.471512, 0.025]}
        - {type: 3, dimensions: [0.471512, 0.025]}
        - {type: 3, dimensions: [0.471512, 0.025]}
        - {type: 3, dimensions: [0.471512, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.486512}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.272578, y: -0.466744, z: 0.235756}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.272578, y: -0.466744, z: 0.235756}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.272578, y: 0.466744, z: 0.235756}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.272578, y: 0.466744, z: 0.235756}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.626675, y: 0.139775, z: 0}
        orientation: {x: 0, y: 0, z: 0.180505, w: 0.983574}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.485156, 0.833488, 0.137727]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.068863}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.464177, y: 0.26867, z: 0.137727}
        orientation: {x: 0, y: 0, z: 0.644563, w: 0.764551}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.159602, 0.029518]}
        - {type: 3, dimensions: [0.01, 0.033518]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.079801}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.164602}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.662485, y: -0.093936, z: 0.137727}
        orientation: {x: 0, y: 0, z: -0.57491, w: 0.818216}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.081394, 0.023488]}
        - {type: 3, dimensions: [0.01, 0.027488]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.040697}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.086394}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.68062, y: 0.431196, z: 0.137727}
        orientation: {x: 0, y: 0, z: -0.944118, w: 0.329608}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.09751, 0.02314]}
        - {type: 3, dimensions: [0.01, 0.02714]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.048755}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.10251}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.543703, y: 0.118849, z: 0.137727}
        orientation: {x: 0, y: 0, z: -0.735973, w: 0.677011}
      id: item4
      primitives:
        - {type: 3, dimensions: [0.099225, 0.0233]}
        - {type: 3, dimensions: [0.01, 0.0273]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.049613}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.104225}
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
