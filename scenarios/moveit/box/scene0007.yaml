# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0007, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: box_0007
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
    position: [-0.065688, -0.757438, -0.070873, -2.234159, 0.141681, 1.389947, 0.897507, 0.035, 0.035]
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
        position: {x: 0.513736, y: -0.267222, z: 0}
        orientation: {x: 0, y: 0, z: -0.455675, w: 0.890146}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.478706, 0.494735, 0.111439]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.055719}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.513736, y: -0.267222, z: 0.111439}
        orientation: {x: 0, y: 0, z: -0.455675, w: 0.890146}
      id: box
      primitives:
        - {type: 1, dimensions: [0.378706, 0.394735, 0.016381]}
        - {type: 1, dimensions: [0.016381, 0.394735, 0.182841]}
        - {type: 1, dimensions: [0.016381, 0.394735, 0.182841]}
        - {type: 1, dimensions: [0.345943, 0.016381, 0.182841]}
        - {type: 1, dimensions: [0.345943, 0.016381, 0.182841]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.008191}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.181162, y: 0, z: 0.09142}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.181162, y: 0, z: 0.09142}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.189177, z: 0.09142}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.189177, z: 0.09142}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.550358, y: -0.076913, z: 0.12782}
        orientation: {x: 0, y: 0, z: 0.99825, w: 0.059133}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.090129, 0.020822]}
        - {type: 3, dimensions: [0.01, 0.024822]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.045065}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.095129}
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
