# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0001, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_thin_0001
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
    position: [0.138672, -0.696327, -0.026515, -2.42237, -0.00643, 1.658058, 0.709474, 0.035, 0.035]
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
        position: {x: 0.349623, y: -0.253989, z: 0}
        orientation: {x: 0, y: 0, z: -0.363552, w: 0.931574}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.331322, 0.01, 0.942602]}
        - {type: 1, dimensions: [0.331322, 0.01, 0.942602]}
        - {type: 1, dimensions: [0.01, 0.857323, 0.942602]}
        - {type: 1, dimensions: [0.331322, 0.837323, 0.01]}
        - {type: 1, dimensions: [0.331322, 0.837323, 0.01]}
        - {type: 1, dimensions: [0.331322, 0.837323, 0.01]}
        - {type: 1, dimensions: [0.331322, 0.837323, 0.01]}
        - {type: 1, dimensions: [0.331322, 0.837323, 0.176507]}
        - {type: 1, dimensions: [0.331322, 0.01, 0.942602]}
      primitive_poses:
        - position: {x: 0.165661, y: -0.423661, z: 0.471301}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.165661, y: 0.423661, z: 0.471301}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.336322, y: 0, z: 0.471301}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.165661, y: 0, z: 0.181507}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.165661, y: 0, z: 0.439319}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.165661, y: 0, z: 0.699232}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.165661, y: 0, z: 0.937602}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.165661, y: 0, z: 0.088253}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.165661, y: 0, z: 0.471301}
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
