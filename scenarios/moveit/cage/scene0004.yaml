# A MotionBenchMaker-layout problem for robots/panda.urdf: cage 0004, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: cage_0004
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
    position: [0.182957, -0.825205, -0.169444, -2.38975, -0.115101, 1.538578, 0.831441, 0.035, 0.035]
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
        position: {x: 0.468068, y: 0.271961, z: 0}
        orientation: {x: 0, y: 0, z: 0.34821, w: 0.937417}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.490959, 0.490959, 0.262716]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.131358}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.468068, y: 0.271961, z: 0.262716}
        orientation: {x: 0, y: 0, z: 0.34821, w: 0.937417}
      id: cage
      primitives:
        - {type: 3, dimensions: [0.407974, 0.013104]}
        - {type: 3, dimensions: [0.407974, 0.013104]}
        - {type: 3, dimensions: [0.407974, 0.013104]}
        - {type: 3, dimensions: [0.407974, 0.013104]}
        - {type: 3, dimensions: [0.407974, 0.013104]}
        - {type: 3, dimensions: [0.407974, 0.013104]}
        - {type: 3, dimensions: [0.407974, 0.013104]}
        - {type: 3, dimensions: [0.390959, 0.013104]}
        - {type: 3, dimensions: [0.390959, 0.013104]}
        - {type: 3, dimensions: [0.390959, 0.013104]}
        - {type: 3, dimensions: [0.390959, 0.013104]}
        - {type: 3, dimensions: [0.390959, 0.013104]}
        - {type: 3, dimensions: [0.390959, 0.013104]}
        - {type: 3, dimensions: [0.390959, 0.013104]}
        - {type: 3, dimensions: [0.390959, 0.013104]}
        - {type: 3, dimensions: [0.390959, 0.013104]}
        - {type: 2, dimensions: [0.03]}
      primitive_poses:
        - position: {x: -0.19548, y: -0.19548, z: 0.203987}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.19548, y: -0.19548, z: 0.203987}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.19548, y: 0.19548, z: 0.203987}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.19548, y: 0.19548, z: 0.203987}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.19548, y: 0, z: 0.203987}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.19548, z: 0.203987}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.19548, z: 0.203987}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.19548, y: 0, z: 0.407974}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.19548, y: 0, z: 0.407974}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.19548, z: 0.407974}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.19548, z: 0.407974}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: -0.19548, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.19548, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.19548, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.19548, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0, z: 0.407974}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0.19548, y: 0.19548, z: 0.407974}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.520926, y: 0.248447, z: 0.262716}
        orientation: {x: 0, y: 0, z: 0.223028, w: 0.974812}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.13719, 0.022499]}
        - {type: 3, dimensions: [0.01, 0.026499]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.068595}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.14219}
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
