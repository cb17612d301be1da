# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0001, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_under_pick_0001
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
    position: [-1.247185, -0.153564, 2.089674, -2.678995, -2.831907, 1.992719, 0.798192, 0.035, 0.035]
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
        position: {x: 0.619355, y: 0.18158, z: 0}
        orientation: {x: 0, y: 0, z: 0.140416, w: 0.990093}
      id: table
      primitives:
        - {type: 1, dimensions: [0.610778, 0.978084, 0.03]}
        - {type: 3, dimensions: [0.479895, 0.025]}
        - {type: 3, dimensions: [0.479895, 0.025]}
        - {type: 3, dimensions: [0.479895, 0.025]}
        - {type: 3, dimensions: [0.479895, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.494895}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.255389, y: -0.439042, z: 0.239947}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.255389, y: -0.439042, z: 0.239947}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.255389, y: 0.439042, z: 0.239947}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.255389, y: 0.439042, z: 0.239947}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.619355, y: 0.18158, z: 0}
        orientation: {x: 0, y: 0, z: 0.140416, w: 0.990093}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.450778, 0.778084, 0.147243]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.073621}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.646678, y: -0.021512, z: 0.147243}
        orientation: {x: 0, y: 0, z: 0.05276, w: 0.998607}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.144834, 0.026985]}
        - {type: 3, dimensions: [0.01, 0.030985]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.072417}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.149834}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.452389, y: 0.389903, z: 0.147243}
        orientation: {x: 0, y: 0, z: 0.215801, w: 0.976437}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.148846, 0.022904]}
        - {type: 3, dimensions: [0.01, 0.026904]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.074423}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.153846}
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
