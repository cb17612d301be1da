# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0008, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: table_under_pick_0008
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
    position: [0.068109, -0.978979, 0.033746, -2.39754, 0.101336, 1.457903, 0.822902, 0.035, 0.035]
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
        position: {x: 0.504394, y: -0.321921, z: 0}
        orientation: {x: 0, y: 0, z: -0.214584, w: 0.976706}
      id: table
      primitives:
        - {type: 1, dimensions: [0.54153, 1.02669, 0.03]}
        - {type: 3, dimensions: [0.522106, 0.025]}
        - {type: 3, dimensions: [0.522106, 0.025]}
        - {type: 3, dimensions: [0.522106, 0.025]}
        - {type: 3, dimensions: [0.522106, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.537106}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.220765, y: -0.463345, z: 0.261053}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.220765, y: -0.463345, z: 0.261053}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.220765, y: 0.463345, z: 0.261053}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.220765, y: 0.463345, z: 0.261053}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.504394, y: -0.321921, z: 0}
        orientation: {x: 0, y: 0, z: -0.214584, w: 0.976706}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.38153, 0.82669, 0.130823]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.065412}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.510732, y: -0.19305, z: 0.130823}
        orientation: {x: 0, y: 0, z: -0.007237, w: 0.999974}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.099087, 0.024876]}
        - {type: 3, dimensions: [0.01, 0.028876]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.049544}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.104087}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.505035, y: -0.374115, z: 0.130823}
        orientation: {x: 0, y: 0, z: -0.839186, w: 0.543844}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.106139, 0.025568]}
        - {type: 3, dimensions: [0.01, 0.029568]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.053069}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.111139}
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
