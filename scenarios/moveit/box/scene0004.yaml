# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0004, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: box_0004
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
    position: [0.115534, -0.972163, -0.158637, -2.415419, 0.069803, 1.558071, 0.802903, 0.035, 0.035]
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
        position: {x: 0.414843, y: -0.283118, z: 0}
        orientation: {x: 0, y: 0, z: -0.080438, w: 0.99676}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.430351, 0.435365, 0.233482]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.116741}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.414843, y: -0.283118, z: 0.233482}
        orientation: {x: 0, y: 0, z: -0.080438, w: 0.99676}
      id: box
      primitives:
        - {type: 1, dimensions: [0.330351, 0.335365, 0.01109]}
        - {type: 1, dimensions: [0.01109, 0.335365, 0.23524]}
        - {type: 1, dimensions: [0.01109, 0.335365, 0.23524]}
        - {type: 1, dimensions: [0.308171, 0.01109, 0.23524]}
        - {type: 1, dimensions: [0.308171, 0.01109, 0.23524]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.005545}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.15963, y: 0, z: 0.11762}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15963, y: 0, z: 0.11762}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.162138, z: 0.11762}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.162138, z: 0.11762}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.546148, y: -0.186328, z: 0.244572}
        orientation: {x: 0, y: 0, z: 0.45843, w: 0.88873}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.080719, 0.028418]}
        - {type: 3, dimensions: [0.01, 0.032418]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.04036}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.085719}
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
