# A MotionBenchMaker-layout problem for robots/panda.urdf: cage 0007, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: cage_0007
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
    position: [-0.177532, -0.935982, -0.163072, -2.213599, -0.075654, 1.627737, 0.800482, 0.035, 0.035]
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
        position: {x: 0.510189, y: 0.125819, z: 0}
        orientation: {x: 0, y: 0, z: 0.21953, w: 0.975606}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.500213, 0.500213, 0.216129]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.108064}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.510189, y: 0.125819, z: 0.216129}
        orientation: {x: 0, y: 0, z: 0.21953, w: 0.975606}
      id: cage
      primitives:
        - {type: 3, dimensions: [0.377312, 0.0127]}
        - {type: 3, dimensions: [0.377312, 0.0127]}
        - {type: 3, dimensions: [0.377312, 0.0127]}
        - {type: 3, dimensions: [0.377312, 0.0127]}
        - {type: 3, dimensions: [0.377312, 0.0127]}
        - {type: 3, dimensions: [0.377312, 0.0127]}
        - {type: 3, dimensions: [0.377312, 0.0127]}
        - {type: 3, dimensions: [0.400213, 0.0127]}
        - {type: 3, dimensions: [0.400213, 0.0127]}
        - {type: 3, dimensions: [0.400213, 0.0127]}
        - {type: 3, dimensions: [0.400213, 0.0127]}
        - {type: 3, dimensions: [0.400213, 0.0127]}
        - {type: 3, dimensions: [0.400213, 0.0127]}
        - {type: 3, dimensions: [0.400213, 0.0127]}
        - {type: 3, dimensions: [0.400213, 0.0127]}
        - {type: 3, dimensions: [0.400213, 0.0127]}
        - {type: 2, dimensions: [0.03]}
      primitive_poses:
        - position: {x: -0.200106, y: -0.200106, z: 0.188656}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.200106, y: -0.200106, z: 0.188656}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.200106, y: 0.200106, z: 0.188656}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.200106, y: 0.200106, z: 0.188656}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.200106, y: 0, z: 0.188656}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.200106, z: 0.188656}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.200106, z: 0.188656}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.200106, y: 0, z: 0.377312}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.200106, y: 0, z: 0.377312}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.200106, z: 0.377312}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.200106, z: 0.377312}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: -0.200106, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.200106, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.200106, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.200106, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0, z: 0.377312}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0.200106, y: 0.200106, z: 0.377312}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.548152, y: 0.219487, z: 0.216129}
        orientation: {x: 0, y: 0, z: -0.33391, w: 0.942605}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.149546, 0.021841]}
        - {type: 3, dimensions: [0.01, 0.025841]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.074773}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.154546}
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
