# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0003, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: box_0003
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
    position: [-0.07088, -0.867894, -0.080561, -2.538069, 0.028103, 1.376369, 0.871785, 0.035, 0.035]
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
        position: {x: 0.432015, y: 0.320707, z: 0}
        orientation: {x: 0, y: 0, z: 0.160082, w: 0.987104}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.469091, 0.530602, 0.193325]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.096663}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.432015, y: 0.320707, z: 0.193325}
        orientation: {x: 0, y: 0, z: 0.160082, w: 0.987104}
      id: box
      primitives:
        - {type: 1, dimensions: [0.369091, 0.430602, 0.011034]}
        - {type: 1, dimensions: [0.011034, 0.430602, 0.209745]}
        - {type: 1, dimensions: [0.011034, 0.430602, 0.209745]}
        - {type: 1, dimensions: [0.347024, 0.011034, 0.209745]}
        - {type: 1, dimensions: [0.347024, 0.011034, 0.209745]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.005517}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.179029, y: 0, z: 0.104872}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.179029, y: 0, z: 0.104872}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.209784, z: 0.104872}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.209784, z: 0.104872}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.50677, y: 0.518749, z: 0.204359}
        orientation: {x: 0, y: 0, z: -0.601199, w: 0.799099}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.099183, 0.029943]}
        - {type: 3, dimensions: [0.01, 0.033943]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.049592}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.104183}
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
