# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0010, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: box_0010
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
    position: [-0.178763, -0.978373, -0.134345, -2.372393, -0.138087, 1.684108, 0.914472, 0.035, 0.035]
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
        position: {x: 0.501351, y: 0.092555, z: 0}
        orientation: {x: 0, y: 0, z: 0.116396, w: 0.993203}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.409041, 0.487118, 0.166765]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.083383}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.501351, y: 0.092555, z: 0.166765}
        orientation: {x: 0, y: 0, z: 0.116396, w: 0.993203}
      id: box
      primitives:
        - {type: 1, dimensions: [0.309041, 0.387118, 0.010662]}
        - {type: 1, dimensions: [0.010662, 0.387118, 0.240881]}
        - {type: 1, dimensions: [0.010662, 0.387118, 0.240881]}
        - {type: 1, dimensions: [0.287718, 0.010662, 0.240881]}
        - {type: 1, dimensions: [0.287718, 0.010662, 0.240881]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.005331}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.14919, y: 0, z: 0.120441}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.14919, y: 0, z: 0.120441}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.188228, z: 0.120441}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.188228, z: 0.120441}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.367267, y: 0.207567, z: 0.177427}
        orientation: {x: 0, y: 0, z: -0.999996, w: 0.002868}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.118287, 0.023311]}
        - {type: 3, dimensions: [0.01, 0.027311]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.059143}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.123287}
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
