# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0006, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_thin_0006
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
    position: [-0.177324, -0.901241, 0.103621, -2.256145, -0.075887, 1.757883, 0.800227, 0.035, 0.035]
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
        position: {x: 0.421155, y: -0.119289, z: 0}
        orientation: {x: 0, y: 0, z: -0.259392, w: 0.965772}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.353152, 0.01, 0.776358]}
        - {type: 1, dimensions: [0.353152, 0.01, 0.776358]}
        - {type: 1, dimensions: [0.01, 0.829112, 0.776358]}
        - {type: 1, dimensions: [0.353152, 0.809112, 0.01]}
        - {type: 1, dimensions: [0.353152, 0.809112, 0.01]}
        - {type: 1, dimensions: [0.353152, 0.809112, 0.01]}
        - {type: 1, dimensions: [0.353152, 0.809112, 0.01]}
        - {type: 1, dimensions: [0.353152, 0.809112, 0.044819]}
        - {type: 1, dimensions: [0.353152, 0.01, 0.776358]}
      primitive_poses:
        - position: {x: 0.176576, y: -0.409556, z: 0.388179}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.176576, y: 0.409556, z: 0.388179}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.358152, y: 0, z: 0.388179}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.176576, y: 0, z: 0.049819}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.176576, y: 0, z: 0.307493}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.176576, y: 0, z: 0.546902}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.176576, y: 0, z: 0.771358}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.176576, y: 0, z: 0.022409}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.176576, y: 0, z: 0.388179}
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
