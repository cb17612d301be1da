# A MotionBenchMaker-layout problem for robots/panda.urdf: table_pick 0002, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_pick_0002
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
    position: [-1.454685, 0.025557, 1.873113, -2.376668, -2.63543, 2.328229, 0.416908, 0.035, 0.035]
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
        position: {x: 0.439026, y: 0.33507, z: 0}
        orientation: {x: 0, y: 0, z: 0.397503, w: 0.917601}
      id: table
      primitives:
        - {type: 1, dimensions: [0.419525, 0.830322, 0.03]}
        - {type: 3, dimensions: [0.254652, 0.025]}
        - {type: 3, dimensions: [0.254652, 0.025]}
        - {type: 3, dimensions: [0.254652, 0.025]}
        - {type: 3, dimensions: [0.254652, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.269652}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.159763, y: -0.365161, z: 0.127326}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.159763, y: -0.365161, z: 0.127326}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.159763, y: 0.365161, z: 0.127326}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.159763, y: 0.365161, z: 0.127326}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.285031, y: 0.295624, z: 0.284652}
        orientation: {x: 0, y: 0, z: 0.120037, w: 0.992769}
      id: item1
      primitives:
        - {type: 1, dimensions: [0.043465, 0.060702, 0.116082]}
        - {type: 1, dimensions: [0.049465, 0.066702, 0.015]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.058041}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.123582}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.348109, y: 0.592872, z: 0.284652}
        orientation: {x: 0, y: 0, z: -0.501652, w: 0.86507}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.158639, 0.023967]}
        - {type: 3, dimensions: [0.01, 0.027967]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.07932}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.163639}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.181414, y: 0.411517, z: 0.284652}
        orientation: {x: 0, y: 0, z: 0.167717, w: 0.985835}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.086674, 0.02071]}
        - {type: 3, dimensions: [0.01, 0.02471]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.043337}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.091674}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.643631, y: 0.21109, z: 0.284652}
        orientation: {x: 0, y: 0, z: -0.995297, w: 0.096868}
      id: item4
      primitives:
        - {type: 3, dimensions: [0.089488, 0.030142]}
        - {type: 3, dimensions: [0.01, 0.034142]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.044744}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.094488}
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
