# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0008, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_thin_0008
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
    position: [0.067496, -0.866632, 0.176909, -2.313111, -0.079147, 1.409924, 0.59116, 0.035, 0.035]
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
        position: {x: 0.353084, y: 0.279688, z: 0}
        orientation: {x: 0, y: 0, z: 0.244568, w: 0.969632}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.346454, 0.01, 0.911833]}
        - {type: 1, dimensions: [0.346454, 0.01, 0.911833]}
        - {type: 1, dimensions: [0.01, 0.750031, 0.911833]}
        - {type: 1, dimensions: [0.346454, 0.730031, 0.01]}
        - {type: 1, dimensions: [0.346454, 0.730031, 0.01]}
        - {type: 1, dimensions: [0.346454, 0.730031, 0.01]}
        - {type: 1, dimensions: [0.346454, 0.730031, 0.01]}
        - {type: 1, dimensions: [0.346454, 0.730031, 0.151075]}
        - {type: 1, dimensions: [0.346454, 0.01, 0.911833]}
      primitive_poses:
        - position: {x: 0.173227, y: -0.370016, z: 0.455916}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.173227, y: 0.370016, z: 0.455916}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.351454, y: 0, z: 0.455916}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.173227, y: 0, z: 0.156075}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.173227, y: 0, z: 0.405112}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.173227, y: 0, z: 0.650739}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.173227, y: 0, z: 0.906833}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.173227, y: 0, z: 0.075537}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.173227, y: 0, z: 0.455916}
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
