# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0001, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: box_0001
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
    position: [-0.165194, -0.810022, -0.12298, -2.343474, 0.093226, 1.580189, 0.72006, 0.035, 0.035]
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
        position: {x: 0.475232, y: 0.047656, z: 0}
        orientation: {x: 0, y: 0, z: -0.188399, w: 0.982093}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.414595, 0.527232, 0.231964]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.115982}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.475232, y: 0.047656, z: 0.231964}
        orientation: {x: 0, y: 0, z: -0.188399, w: 0.982093}
      id: box
      primitives:
        - {type: 1, dimensions: [0.314595, 0.427232, 0.015668]}
        - {type: 1, dimensions: [0.015668, 0.427232, 0.22931]}
        - {type: 1, dimensions: [0.015668, 0.427232, 0.22931]}
        - {type: 1, dimensions: [0.28326, 0.015668, 0.22931]}
        - {type: 1, dimensions: [0.28326, 0.015668, 0.22931]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.007834}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.149464, y: 0, z: 0.114655}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.149464, y: 0, z: 0.114655}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.205782, z: 0.114655}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.205782, z: 0.114655}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.439265, y: 0.232, z: 0.247632}
        orientation: {x: 0, y: 0, z: -0.219932, w: 0.975515}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.106659, 0.02596]}
        - {type: 3, dimensions: [0.01, 0.02996]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.053329}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.111659}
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
