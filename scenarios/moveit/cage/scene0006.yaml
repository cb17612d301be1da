# A MotionBenchMaker-layout problem for robots/panda.urdf: cage 0006, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: cage_0006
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
    position: [0.155932, -0.788967, 0.079683, -2.455267, -0.074383, 1.624402, 0.779645, 0.035, 0.035]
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
        position: {x: 0.425656, y: -0.337458, z: 0}
        orientation: {x: 0, y: 0, z: -0.264736, w: 0.964321}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.523002, 0.523002, 0.207976]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.103988}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.425656, y: -0.337458, z: 0.207976}
        orientation: {x: 0, y: 0, z: -0.264736, w: 0.964321}
      id: cage
      primitives:
        - {type: 3, dimensions: [0.344463, 0.008982]}
        - {type: 3, dimensions: [0.344463, 0.008982]}
        - {type: 3, dimensions: [0.344463, 0.008982]}
        - {type: 3, dimensions: [0.344463, 0.008982]}
        - {type: 3, dimensions: [0.344463, 0.008982]}
        - {type: 3, dimensions: [0.344463, 0.008982]}
        - {type: 3, dimensions: [0.344463, 0.008982]}
        - {type: 3, dimensions: [0.423002, 0.008982]}
        - {type: 3, dimensions: [0.423002, 0.008982]}
        - {type: 3, dimensions: [0.423002, 0.008982]}
        - {type: 3, dimensions: [0.423002, 0.008982]}
        - {type: 3, dimensions: [0.423002, 0.008982]}
        - {type: 3, dimensions: [0.423002, 0.008982]}
        - {type: 3, dimensions: [0.423002, 0.008982]}
        - {type: 3, dimensions: [0.423002, 0.008982]}
        - {type: 3, dimensions: [0.423002, 0.008982]}
      primitive_poses:
        - position: {x: -0.211501, y: -0.211501, z: 0.172231}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.211501, y: -0.211501, z: 0.172231}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.211501, y: 0.211501, z: 0.172231}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.211501, y: 0.211501, z: 0.172231}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.211501, y: 0, z: 0.172231}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.211501, z: 0.172231}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.211501, z: 0.172231}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.211501, y: 0, z: 0.344463}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.211501, y: 0, z: 0.344463}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.211501, z: 0.344463}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.211501, z: 0.344463}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: -0.211501, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.211501, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.211501, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.211501, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0, z: 0.344463}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.526603, y: -0.314612, z: 0.207976}
        orientation: {x: 0, y: 0, z: 0.1075, w: 0.994205}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.149449, 0.027226]}
        - {type: 3, dimensions: [0.01, 0.031226]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.074724}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.154449}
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
