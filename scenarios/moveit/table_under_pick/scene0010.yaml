# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0010, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: table_under_pick_0010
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
    position: [0.022291, -0.898615, 0.081509, -2.340122, 0.071471, 1.374413, 0.907177, 0.035, 0.035]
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
        position: {x: 0.60638, y: -0.109126, z: 0}
        orientation: {x: 0, y: 0, z: -0.144422, w: 0.989516}
      id: table
      primitives:
        - {type: 1, dimensions: [0.623788, 1.17475, 0.03]}
        - {type: 3, dimensions: [0.470992, 0.025]}
        - {type: 3, dimensions: [0.470992, 0.025]}
        - {type: 3, dimensions: [0.470992, 0.025]}
        - {type: 3, dimensions: [0.470992, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.485992}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.261894, y: -0.537375, z: 0.235496}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.261894, y: -0.537375, z: 0.235496}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.261894, y: 0.537375, z: 0.235496}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.261894, y: 0.537375, z: 0.235496}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.60638, y: -0.109126, z: 0}
        orientation: {x: 0, y: 0, z: -0.144422, w: 0.989516}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.463788, 0.97475, 0.116051]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.058025}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.47386, y: -0.047007, z: 0.116051}
        orientation: {x: 0, y: 0, z: 0.63755, w: 0.770409}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.135896, 0.026555]}
        - {type: 3, dimensions: [0.01, 0.030555]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.067948}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.140896}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.734234, y: 0.019237, z: 0.116051}
        orientation: {x: 0, y: 0, z: 0.997713, w: 0.06759}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.106405, 0.027872]}
        - {type: 3, dimensions: [0.01, 0.031872]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.053202}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.111405}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.735231, y: -0.227689, z: 0.116051}
        orientation: {x: 0, y: 0, z: 0.968577, w: 0.248714}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.155513, 0.02495]}
        - {type: 3, dimensions: [0.01, 0.02895]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.077756}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.160513}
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
