# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0002, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: box_0002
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
    position: [0.069635, -0.713507, -0.132404, -2.450943, 0.148426, 1.674384, 0.683007, 0.035, 0.035]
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
        position: {x: 0.500314, y: -0.135849, z: 0}
        orientation: {x: 0, y: 0, z: -0.213053, w: 0.977041}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.475218, 0.43321, 0.202022]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.101011}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.500314, y: -0.135849, z: 0.202022}
        orientation: {x: 0, y: 0, z: -0.213053, w: 0.977041}
      id: box
      primitives:
        - {type: 1, dimensions: [0.375218, 0.33321, 0.015519]}
        - {type: 1, dimensions: [0.015519, 0.33321, 0.175816]}
        - {type: 1, dimensions: [0.015519, 0.33321, 0.175816]}
        - {type: 1, dimensions: [0.344179, 0.015519, 0.175816]}
        - {type: 1, dimensions: [0.344179, 0.015519, 0.175816]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.00776}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.179849, y: 0, z: 0.087908}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.179849, y: 0, z: 0.087908}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.158845, z: 0.087908}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.158845, z: 0.087908}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.426463, y: 0.020144, z: 0.217541}
        orientation: {x: 0, y: 0, z: 0.85407, w: 0.520158}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.158111, 0.023598]}
        - {type: 3, dimensions: [0.01, 0.027598]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.079055}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.163111}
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
