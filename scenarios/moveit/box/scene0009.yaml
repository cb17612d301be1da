# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0009, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: box_0009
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
    position: [0.117698, -0.755108, 0.193317, -2.157948, -0.148306, 1.598536, 0.872649, 0.035, 0.035]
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
        position: {x: 0.3859, y: -0.283819, z: 0}
        orientation: {x: 0, y: 0, z: -0.086208, w: 0.996277}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.502296, 0.496462, 0.080475]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.040238}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.3859, y: -0.283819, z: 0.080475}
        orientation: {x: 0, y: 0, z: -0.086208, w: 0.996277}
      id: box
      primitives:
        - {type: 1, dimensions: [0.402296, 0.396462, 0.016425]}
        - {type: 1, dimensions: [0.016425, 0.396462, 0.208076]}
        - {type: 1, dimensions: [0.016425, 0.396462, 0.208076]}
        - {type: 1, dimensions: [0.369447, 0.016425, 0.208076]}
        - {type: 1, dimensions: [0.369447, 0.016425, 0.208076]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.008212}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.192936, y: 0, z: 0.104038}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.192936, y: 0, z: 0.104038}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.190019, z: 0.104038}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.190019, z: 0.104038}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.552831, y: -0.16898, z: 0.0969}
        orientation: {x: 0, y: 0, z: 0.086739, w: 0.996231}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.08819, 0.027875]}
        - {type: 3, dimensions: [0.01, 0.031875]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.044095}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.09319}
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
