# A MotionBenchMaker-layout problem for robots/panda.urdf: cage 0002, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: cage_0002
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
    position: [0.058715, -0.894078, 0.133242, -2.538143, 0.121699, 1.618048, 0.982888, 0.035, 0.035]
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
        position: {x: 0.490243, y: -0.177676, z: 0}
        orientation: {x: 0, y: 0, z: -0.101243, w: 0.994862}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.48306, 0.48306, 0.191002]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.095501}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.490243, y: -0.177676, z: 0.191002}
        orientation: {x: 0, y: 0, z: -0.101243, w: 0.994862}
      id: cage
      primitives:
        - {type: 3, dimensions: [0.400011, 0.013485]}
        - {type: 3, dimensions: [0.400011, 0.013485]}
        - {type: 3, dimensions: [0.400011, 0.013485]}
        - {type: 3, dimensions: [0.400011, 0.013485]}
        - {type: 3, dimensions: [0.400011, 0.013485]}
        - {type: 3, dimensions: [0.400011, 0.013485]}
        - {type: 3, dimensions: [0.400011, 0.013485]}
        - {type: 3, dimensions: [0.38306, 0.013485]}
        - {type: 3, dimensions: [0.38306, 0.013485]}
        - {type: 3, dimensions: [0.38306, 0.013485]}
        - {type: 3, dimensions: [0.38306, 0.013485]}
        - {type: 3, dimensions: [0.38306, 0.013485]}
        - {type: 3, dimensions: [0.38306, 0.013485]}
        - {type: 3, dimensions: [0.38306, 0.013485]}
        - {type: 3, dimensions: [0.38306, 0.013485]}
        - {type: 3, dimensions: [0.38306, 0.013485]}
      primitive_poses:
        - position: {x: -0.19153, y: -0.19153, z: 0.200005}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.19153, y: -0.19153, z: 0.200005}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.19153, y: 0.19153, z: 0.200005}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.19153, y: 0.19153, z: 0.200005}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.19153, y: 0, z: 0.200005}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.19153, z: 0.200005}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.19153, z: 0.200005}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.19153, y: 0, z: 0.400011}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.19153, y: 0, z: 0.400011}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.19153, z: 0.400011}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.19153, z: 0.400011}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: -0.19153, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.19153, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.19153, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.19153, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0, z: 0.400011}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.496202, y: -0.114755, z: 0.191002}
        orientation: {x: 0, y: 0, z: 0.899786, w: 0.436331}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.157661, 0.022921]}
        - {type: 3, dimensions: [0.01, 0.026921]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.078831}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.162661}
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
