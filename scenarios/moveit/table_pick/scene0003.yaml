# A MotionBenchMaker-layout problem for robots/panda.urdf: table_pick 0003, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_pick_0003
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
    position: [0.236272, -0.078613, 0.400641, -1.831165, -0.116072, 1.707396, 2.140953, 0.035, 0.035]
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
        position: {x: 0.576149, y: 0.169089, z: 0}
        orientation: {x: 0, y: 0, z: 0.10906, w: 0.994035}
      id: table
      primitives:
        - {type: 1, dimensions: [0.516763, 0.921037, 0.03]}
        - {type: 3, dimensions: [0.269213, 0.025]}
        - {type: 3, dimensions: [0.269213, 0.025]}
        - {type: 3, dimensions: [0.269213, 0.025]}
        - {type: 3, dimensions: [0.269213, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.284213}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.208381, y: -0.410519, z: 0.134606}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.208381, y: -0.410519, z: 0.134606}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.208381, y: 0.410519, z: 0.134606}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.208381, y: 0.410519, z: 0.134606}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.45634, y: 0.432427, z: 0.299213}
        orientation: {x: 0, y: 0, z: -0.991125, w: 0.132936}
      id: item1
      primitives:
        - {type: 1, dimensions: [0.057888, 0.049692, 0.130724]}
        - {type: 1, dimensions: [0.063888, 0.055692, 0.015]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.065362}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.138224}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.532108, y: -0.047278, z: 0.299213}
        orientation: {x: 0, y: 0, z: -0.935092, w: 0.354404}
      id: item2
      primitives:
        - {type: 1, dimensions: [0.043934, 0.06518, 0.124298]}
        - {type: 1, dimensions: [0.049934, 0.07118, 0.015]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.062149}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.131798}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.7073, y: 0.233846, z: 0.299213}
        orientation: {x: 0, y: 0, z: -0.624792, w: 0.780791}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.088995, 0.025897]}
        - {type: 3, dimensions: [0.01, 0.029897]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.044497}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.093995}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.438818, y: 0.294208, z: 0.299213}
        orientation: {x: 0, y: 0, z: -0.961749, w: 0.273931}
      id: item4
      primitives:
        - {type: 3, dimensions: [0.109453, 0.024633]}
        - {type: 3, dimensions: [0.01, 0.028633]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.054726}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.114453}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.601475, y: 0.065409, z: 0.299213}
        orientation: {x: 0, y: 0, z: -0.699867, w: 0.714273}
      id: item5
      primitives:
        - {type: 3, dimensions: [0.08714, 0.020639]}
        - {type: 3, dimensions: [0.01, 0.024639]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.04357}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.09214}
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
