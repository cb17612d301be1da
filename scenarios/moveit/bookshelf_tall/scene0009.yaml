# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_tall 0009, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_tall_0009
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
    position: [0.134417, -0.956154, 0.074381, -2.459787, -0.180555, 1.720614, 0.748156, 0.035, 0.035]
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
        position: {x: 0.438593, y: -0.239798, z: 0}
        orientation: {x: 0, y: 0, z: -0.245117, w: 0.969494}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.323531, 0.025, 1.12091]}
        - {type: 1, dimensions: [0.323531, 0.025, 1.12091]}
        - {type: 1, dimensions: [0.025, 0.775028, 1.12091]}
        - {type: 1, dimensions: [0.323531, 0.725028, 0.025]}
        - {type: 1, dimensions: [0.323531, 0.725028, 0.025]}
        - {type: 1, dimensions: [0.323531, 0.725028, 0.025]}
        - {type: 1, dimensions: [0.323531, 0.725028, 0.025]}
        - {type: 1, dimensions: [0.323531, 0.725028, 0.025]}
      primitive_poses:
        - position: {x: 0.161765, y: -0.375014, z: 0.560455}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.161765, y: 0.375014, z: 0.560455}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.336031, y: 0, z: 0.560455}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.161765, y: 0, z: -0.004327}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.161765, y: 0, z: 0.284706}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.161765, y: 0, z: 0.552281}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.161765, y: 0, z: 0.842246}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.161765, y: 0, z: 1.10841}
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
