# A MotionBenchMaker-layout problem for robots/panda.urdf: cage 0005, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: cage_0005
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
    position: [-0.064698, -0.822534, -0.149429, -2.197345, -0.027616, 1.399592, 0.622879, 0.035, 0.035]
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
        position: {x: 0.525901, y: 0.06792, z: 0}
        orientation: {x: 0, y: 0, z: 0.187666, w: 0.982233}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.518449, 0.518449, 0.154535]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.077267}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.525901, y: 0.06792, z: 0.154535}
        orientation: {x: 0, y: 0, z: 0.187666, w: 0.982233}
      id: cage
      primitives:
        - {type: 3, dimensions: [0.410573, 0.010641]}
        - {type: 3, dimensions: [0.410573, 0.010641]}
        - {type: 3, dimensions: [0.410573, 0.010641]}
        - {type: 3, dimensions: [0.410573, 0.010641]}
        - {type: 3, dimensions: [0.410573, 0.010641]}
        - {type: 3, dimensions: [0.410573, 0.010641]}
        - {type: 3, dimensions: [0.410573, 0.010641]}
        - {type: 3, dimensions: [0.418449, 0.010641]}
        - {type: 3, dimensions: [0.418449, 0.010641]}
        - {type: 3, dimensions: [0.418449, 0.010641]}
        - {type: 3, dimensions: [0.418449, 0.010641]}
        - {type: 3, dimensions: [0.418449, 0.010641]}
        - {type: 3, dimensions: [0.418449, 0.010641]}
        - {type: 3, dimensions: [0.418449, 0.010641]}
        - {type: 3, dimensions: [0.418449, 0.010641]}
        - {type: 3, dimensions: [0.418449, 0.010641]}
        - {type: 2, dimensions: [0.03]}
      primitive_poses:
        - position: {x: -0.209225, y: -0.209225, z: 0.205286}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.209225, y: -0.209225, z: 0.205286}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.209225, y: 0.209225, z: 0.205286}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.209225, y: 0.209225, z: 0.205286}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.209225, y: 0, z: 0.205286}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.209225, z: 0.205286}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.209225, z: 0.205286}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.209225, y: 0, z: 0.410573}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.209225, y: 0, z: 0.410573}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.209225, z: 0.410573}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.209225, z: 0.410573}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: -0.209225, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.209225, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.209225, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.209225, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0, z: 0.410573}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0.209225, y: 0.209225, z: 0.410573}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.561049, y: 0.075052, z: 0.154535}
        orientation: {x: 0, y: 0, z: -0.749299, w: 0.662231}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.126476, 0.02233]}
        - {type: 3, dimensions: [0.01, 0.02633]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.063238}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.131476}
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
