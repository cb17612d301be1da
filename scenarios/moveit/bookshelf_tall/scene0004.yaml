# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_tall 0004, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_tall_0004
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
    position: [0.176413, -0.650705, -0.166172, -2.476873, -0.144145, 1.673922, 0.859514, 0.035, 0.035]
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
        position: {x: 0.495283, y: -0.218822, z: 0}
        orientation: {x: 0, y: 0, z: -0.095686, w: 0.995412}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.340614, 0.025, 1.479823]}
        - {type: 1, dimensions: [0.340614, 0.025, 1.479823]}
        - {type: 1, dimensions: [0.025, 0.682779, 1.479823]}
        - {type: 1, dimensions: [0.340614, 0.632779, 0.025]}
        - {type: 1, dimensions: [0.340614, 0.632779, 0.025]}
        - {type: 1, dimensions: [0.340614, 0.632779, 0.025]}
        - {type: 1, dimensions: [0.340614, 0.632779, 0.025]}
        - {type: 1, dimensions: [0.340614, 0.632779, 0.025]}
        - {type: 1, dimensions: [0.340614, 0.632779, 0.025]}
        - {type: 1, dimensions: [0.340614, 0.632779, 0.061582]}
      primitive_poses:
        - position: {x: 0.170307, y: -0.328889, z: 0.739911}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170307, y: 0.328889, z: 0.739911}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.353114, y: 0, z: 0.739911}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170307, y: 0, z: 0.074082}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170307, y: 0, z: 0.341747}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170307, y: 0, z: 0.628948}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170307, y: 0, z: 0.908325}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170307, y: 0, z: 1.188779}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170307, y: 0, z: 1.467323}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.170307, y: 0, z: 0.030791}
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
