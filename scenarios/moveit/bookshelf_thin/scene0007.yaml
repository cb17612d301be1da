# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0007, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_thin_0007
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
    position: [0.018257, -0.953258, -0.109533, -2.19438, -0.101834, 1.76978, 0.914154, 0.035, 0.035]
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
        position: {x: 0.406396, y: -0.168469, z: 0}
        orientation: {x: 0, y: 0, z: -0.113554, w: 0.993532}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.283189, 0.01, 0.85744]}
        - {type: 1, dimensions: [0.283189, 0.01, 0.85744]}
        - {type: 1, dimensions: [0.01, 0.777563, 0.85744]}
        - {type: 1, dimensions: [0.283189, 0.757563, 0.01]}
        - {type: 1, dimensions: [0.283189, 0.757563, 0.01]}
        - {type: 1, dimensions: [0.283189, 0.757563, 0.01]}
        - {type: 1, dimensions: [0.283189, 0.757563, 0.01]}
        - {type: 1, dimensions: [0.283189, 0.757563, 0.11437]}
        - {type: 1, dimensions: [0.283189, 0.01, 0.85744]}
      primitive_poses:
        - position: {x: 0.141594, y: -0.383782, z: 0.42872}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.141594, y: 0.383782, z: 0.42872}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.288189, y: 0, z: 0.42872}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.141594, y: 0, z: 0.11937}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.141594, y: 0, z: 0.375175}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.141594, y: 0, z: 0.616032}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.141594, y: 0, z: 0.85244}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.141594, y: 0, z: 0.057185}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.141594, y: 0, z: 0.42872}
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
