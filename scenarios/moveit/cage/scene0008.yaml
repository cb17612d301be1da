# A MotionBenchMaker-layout problem for robots/panda.urdf: cage 0008, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: cage_0008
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
    position: [0.014673, -0.617814, 0.13003, -2.5357, 0.176883, 1.524864, 0.935084, 0.035, 0.035]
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
        position: {x: 0.543906, y: -0.012042, z: 0}
        orientation: {x: 0, y: 0, z: -0.030206, w: 0.999544}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.589639, 0.589639, 0.253867]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.126934}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.543906, y: -0.012042, z: 0.253867}
        orientation: {x: 0, y: 0, z: -0.030206, w: 0.999544}
      id: cage
      primitives:
        - {type: 3, dimensions: [0.415471, 0.01053]}
        - {type: 3, dimensions: [0.415471, 0.01053]}
        - {type: 3, dimensions: [0.415471, 0.01053]}
        - {type: 3, dimensions: [0.415471, 0.01053]}
        - {type: 3, dimensions: [0.415471, 0.01053]}
        - {type: 3, dimensions: [0.415471, 0.01053]}
        - {type: 3, dimensions: [0.415471, 0.01053]}
        - {type: 3, dimensions: [0.489639, 0.01053]}
        - {type: 3, dimensions: [0.489639, 0.01053]}
        - {type: 3, dimensions: [0.489639, 0.01053]}
        - {type: 3, dimensions: [0.489639, 0.01053]}
        - {type: 3, dimensions: [0.489639, 0.01053]}
        - {type: 3, dimensions: [0.489639, 0.01053]}
        - {type: 3, dimensions: [0.489639, 0.01053]}
        - {type: 3, dimensions: [0.489639, 0.01053]}
        - {type: 3, dimensions: [0.489639, 0.01053]}
        - {type: 2, dimensions: [0.03]}
      primitive_poses:
        - position: {x: -0.244819, y: -0.244819, z: 0.207736}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.244819, y: -0.244819, z: 0.207736}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.244819, y: 0.244819, z: 0.207736}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.244819, y: 0.244819, z: 0.207736}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.244819, y: 0, z: 0.207736}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.244819, z: 0.207736}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.244819, z: 0.207736}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.244819, y: 0, z: 0.415471}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.244819, y: 0, z: 0.415471}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.244819, z: 0.415471}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.244819, z: 0.415471}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: -0.244819, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.244819, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.244819, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.244819, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0, z: 0.415471}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0.244819, y: 0.244819, z: 0.415471}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.678265, y: -0.011424, z: 0.253867}
        orientation: {x: 0, y: 0, z: 0.678212, w: 0.734867}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.091395, 0.030702]}
        - {type: 3, dimensions: [0.01, 0.034702]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.045698}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.096395}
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
