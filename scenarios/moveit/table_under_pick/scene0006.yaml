# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0006, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_under_pick_0006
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
    position: [1.549704, 0.314658, -1.002411, -2.730146, -2.214992, 1.872494, 0.760011, 0.035, 0.035]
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
        position: {x: 0.575188, y: -0.117981, z: 0}
        orientation: {x: 0, y: 0, z: -0.121851, w: 0.992548}
      id: table
      primitives:
        - {type: 1, dimensions: [0.56494, 1.000175, 0.03]}
        - {type: 3, dimensions: [0.589802, 0.025]}
        - {type: 3, dimensions: [0.589802, 0.025]}
        - {type: 3, dimensions: [0.589802, 0.025]}
        - {type: 3, dimensions: [0.589802, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.604802}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.23247, y: -0.450087, z: 0.294901}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.23247, y: -0.450087, z: 0.294901}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.23247, y: 0.450087, z: 0.294901}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.23247, y: 0.450087, z: 0.294901}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.575188, y: -0.117981, z: 0}
        orientation: {x: 0, y: 0, z: -0.121851, w: 0.992548}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.40494, 0.800175, 0.099558]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.049779}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.484973, y: -0.216049, z: 0.099558}
        orientation: {x: 0, y: 0, z: -0.431246, w: 0.902234}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.1112, 0.025607]}
        - {type: 3, dimensions: [0.01, 0.029607]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.0556}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.1162}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.52404, y: 0.069514, z: 0.099558}
        orientation: {x: 0, y: 0, z: 0.765989, w: 0.642854}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.151883, 0.031563]}
        - {type: 3, dimensions: [0.01, 0.035563]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.075941}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.156883}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.346281, y: -0.293227, z: 0.099558}
        orientation: {x: 0, y: 0, z: 0.833565, w: 0.552421}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.13342, 0.027699]}
        - {type: 3, dimensions: [0.01, 0.031699]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.06671}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.13842}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.677037, y: -0.288622, z: 0.099558}
        orientation: {x: 0, y: 0, z: -0.999674, w: 0.025518}
      id: item4
      primitives:
        - {type: 3, dimensions: [0.082686, 0.026439]}
        - {type: 3, dimensions: [0.01, 0.030439]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.041343}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.087686}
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
