# A MotionBenchMaker-layout problem for robots/panda.urdf: table_pick 0001, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_pick_0001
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
    position: [-0.465818, -0.343961, 0.418422, -2.753206, 2.549992, 2.031079, 1.277953, 0.035, 0.035]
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
        position: {x: 0.550712, y: -0.143695, z: 0}
        orientation: {x: 0, y: 0, z: -0.179945, w: 0.983677}
      id: table
      primitives:
        - {type: 1, dimensions: [0.401618, 0.869921, 0.03]}
        - {type: 3, dimensions: [0.234383, 0.025]}
        - {type: 3, dimensions: [0.234383, 0.025]}
        - {type: 3, dimensions: [0.234383, 0.025]}
        - {type: 3, dimensions: [0.234383, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.249383}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.150809, y: -0.38496, z: 0.117191}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.150809, y: -0.38496, z: 0.117191}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.150809, y: 0.38496, z: 0.117191}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.150809, y: 0.38496, z: 0.117191}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.512372, y: -0.117748, z: 0.264383}
        orientation: {x: 0, y: 0, z: 0.765412, w: 0.64354}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.125548, 0.028897]}
        - {type: 3, dimensions: [0.01, 0.032897]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.062774}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.130548}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.549189, y: 0.076553, z: 0.264383}
        orientation: {x: 0, y: 0, z: -0.208305, w: 0.978064}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.15378, 0.020753]}
        - {type: 3, dimensions: [0.01, 0.024753]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.07689}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.15878}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.672535, y: 0.161679, z: 0.264383}
        orientation: {x: 0, y: 0, z: 0.454039, w: 0.890982}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.119286, 0.029231]}
        - {type: 3, dimensions: [0.01, 0.033231]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.059643}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.124286}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.732135, y: 0.055655, z: 0.264383}
        orientation: {x: 0, y: 0, z: 0.715856, w: 0.698248}
      id: item4
      primitives:
        - {type: 3, dimensions: [0.158576, 0.022355]}
        - {type: 3, dimensions: [0.01, 0.026355]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.079288}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.163576}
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
