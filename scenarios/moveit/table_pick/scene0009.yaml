# A MotionBenchMaker-layout problem for robots/panda.urdf: table_pick 0009, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: table_pick_0009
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
    position: [0.050826, -0.772928, -0.084073, -2.482157, 0.052097, 1.471004, 0.866938, 0.035, 0.035]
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
        position: {x: 0.543511, y: 0.167885, z: 0}
        orientation: {x: 0, y: 0, z: 0.191992, w: 0.981397}
      id: table
      primitives:
        - {type: 1, dimensions: [0.449591, 1.070954, 0.03]}
        - {type: 3, dimensions: [0.306339, 0.025]}
        - {type: 3, dimensions: [0.306339, 0.025]}
        - {type: 3, dimensions: [0.306339, 0.025]}
        - {type: 3, dimensions: [0.306339, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.321339}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.174795, y: -0.485477, z: 0.153169}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.174795, y: -0.485477, z: 0.153169}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.174795, y: 0.485477, z: 0.153169}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.174795, y: 0.485477, z: 0.153169}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.345067, y: 0.441089, z: 0.336339}
        orientation: {x: 0, y: 0, z: 0.770321, w: 0.637656}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.116088, 0.025352]}
        - {type: 3, dimensions: [0.01, 0.029352]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.058044}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.121088}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.65653, y: 0.228959, z: 0.336339}
        orientation: {x: 0, y: 0, z: -0.701751, w: 0.712422}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.130111, 0.023205]}
        - {type: 3, dimensions: [0.01, 0.027205]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.065055}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.135111}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.45945, y: -0.059358, z: 0.336339}
        orientation: {x: 0, y: 0, z: 0.639057, w: 0.76916}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.087101, 0.023225]}
        - {type: 3, dimensions: [0.01, 0.027225]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.043551}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.092101}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.424655, y: 0.244989, z: 0.336339}
        orientation: {x: 0, y: 0, z: 0.822765, w: 0.568382}
      id: item4
      primitives:
        - {type: 3, dimensions: [0.138326, 0.030529]}
        - {type: 3, dimensions: [0.01, 0.034529]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.069163}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.143326}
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
