# A MotionBenchMaker-layout problem for robots/panda.urdf: cage 0009, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: cage_0009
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
    position: [-0.063489, -0.97777, -0.189597, -2.222078, 0.082258, 1.413649, 0.89599, 0.035, 0.035]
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
        position: {x: 0.550067, y: -0.01934, z: 0}
        orientation: {x: 0, y: 0, z: -0.033201, w: 0.999449}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.540244, 0.540244, 0.243478]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.121739}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.550067, y: -0.01934, z: 0.243478}
        orientation: {x: 0, y: 0, z: -0.033201, w: 0.999449}
      id: cage
      primitives:
        - {type: 3, dimensions: [0.394197, 0.011812]}
        - {type: 3, dimensions: [0.394197, 0.011812]}
        - {type: 3, dimensions: [0.394197, 0.011812]}
        - {type: 3, dimensions: [0.394197, 0.011812]}
        - {type: 3, dimensions: [0.394197, 0.011812]}
        - {type: 3, dimensions: [0.394197, 0.011812]}
        - {type: 3, dimensions: [0.394197, 0.011812]}
        - {type: 3, dimensions: [0.440244, 0.011812]}
        - {type: 3, dimensions: [0.440244, 0.011812]}
        - {type: 3, dimensions: [0.440244, 0.011812]}
        - {type: 3, dimensions: [0.440244, 0.011812]}
        - {type: 3, dimensions: [0.440244, 0.011812]}
        - {type: 3, dimensions: [0.440244, 0.011812]}
        - {type: 3, dimensions: [0.440244, 0.011812]}
        - {type: 3, dimensions: [0.440244, 0.011812]}
        - {type: 3, dimensions: [0.440244, 0.011812]}
      primitive_poses:
        - position: {x: -0.220122, y: -0.220122, z: 0.197099}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.220122, y: -0.220122, z: 0.197099}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.220122, y: 0.220122, z: 0.197099}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.220122, y: 0.220122, z: 0.197099}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.220122, y: 0, z: 0.197099}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.220122, z: 0.197099}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.220122, z: 0.197099}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.220122, y: 0, z: 0.394197}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.220122, y: 0, z: 0.394197}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.220122, z: 0.394197}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.220122, z: 0.394197}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: -0.220122, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.220122, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.220122, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.220122, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0, z: 0.394197}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.570032, y: -0.125744, z: 0.243478}
        orientation: {x: 0, y: 0, z: -0.981522, w: 0.19135}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.13579, 0.02363]}
        - {type: 3, dimensions: [0.01, 0.02763]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.067895}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.14079}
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
