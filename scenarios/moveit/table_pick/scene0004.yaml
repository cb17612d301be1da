# A MotionBenchMaker-layout problem for robots/panda.urdf: table_pick 0004, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_pick_0004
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
    position: [-0.490223, 0.022988, 0.54859, -2.138122, -2.693966, 2.613569, 0.403, 0.035, 0.035]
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
        position: {x: 0.616715, y: -0.034328, z: 0}
        orientation: {x: 0, y: 0, z: -0.025183, w: 0.999683}
      id: table
      primitives:
        - {type: 1, dimensions: [0.516055, 1.033551, 0.03]}
        - {type: 3, dimensions: [0.287135, 0.025]}
        - {type: 3, dimensions: [0.287135, 0.025]}
        - {type: 3, dimensions: [0.287135, 0.025]}
        - {type: 3, dimensions: [0.287135, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.302135}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.208027, y: -0.466776, z: 0.143567}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.208027, y: -0.466776, z: 0.143567}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.208027, y: 0.466776, z: 0.143567}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.208027, y: 0.466776, z: 0.143567}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.581234, y: -0.35392, z: 0.317135}
        orientation: {x: 0, y: 0, z: 0.984712, w: 0.174193}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.153568, 0.02689]}
        - {type: 3, dimensions: [0.01, 0.03089]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.076784}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.158568}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.746395, y: -0.28795, z: 0.317135}
        orientation: {x: 0, y: 0, z: -0.990474, w: 0.137702}
      id: item2
      primitives:
        - {type: 1, dimensions: [0.047889, 0.058889, 0.103466]}
        - {type: 1, dimensions: [0.053889, 0.064889, 0.015]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.051733}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.110966}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.633036, y: 0.206832, z: 0.317135}
        orientation: {x: 0, y: 0, z: 0.502411, w: 0.864629}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.093162, 0.031911]}
        - {type: 3, dimensions: [0.01, 0.035911]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.046581}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.098162}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.708384, y: 0.016129, z: 0.317135}
        orientation: {x: 0, y: 0, z: -0.79821, w: 0.602379}
      id: item4
      primitives:
        - {type: 3, dimensions: [0.126792, 0.021054]}
        - {type: 3, dimensions: [0.01, 0.025054]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.063396}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.131792}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.629116, y: -0.106511, z: 0.317135}
        orientation: {x: 0, y: 0, z: -0.527433, w: 0.849596}
      id: item5
      primitives:
        - {type: 3, dimensions: [0.12346, 0.030071]}
        - {type: 3, dimensions: [0.01, 0.034071]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.06173}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.12846}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.4791, y: -0.160668, z: 0.317135}
        orientation: {x: 0, y: 0, z: 0.086841, w: 0.996222}
      id: item6
      primitives:
        - {type: 3, dimensions: [0.088611, 0.02658]}
        - {type: 3, dimensions: [0.01, 0.03058]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.044306}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.093611}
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
