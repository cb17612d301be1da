# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0005, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_under_pick_0005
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
    position: [1.614696, 0.347401, -1.107901, -2.662444, -2.414865, 2.038504, 0.814695, 0.035, 0.035]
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
        position: {x: 0.600124, y: 0.165679, z: 0}
        orientation: {x: 0, y: 0, z: 0.091861, w: 0.995772}
      id: table
      primitives:
        - {type: 1, dimensions: [0.530811, 1.056234, 0.03]}
        - {type: 3, dimensions: [0.547658, 0.025]}
        - {type: 3, dimensions: [0.547658, 0.025]}
        - {type: 3, dimensions: [0.547658, 0.025]}
        - {type: 3, dimensions: [0.547658, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.562658}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.215405, y: -0.478117, z: 0.273829}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.215405, y: -0.478117, z: 0.273829}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.215405, y: 0.478117, z: 0.273829}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.215405, y: 0.478117, z: 0.273829}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.600124, y: 0.165679, z: 0}
        orientation: {x: 0, y: 0, z: 0.091861, w: 0.995772}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.370811, 0.856234, 0.120221]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.06011}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.529515, y: -0.051684, z: 0.120221}
        orientation: {x: 0, y: 0, z: -0.564437, w: 0.825476}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.127222, 0.021023]}
        - {type: 3, dimensions: [0.01, 0.025023]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.063611}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.132222}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.69032, y: -0.05504, z: 0.120221}
        orientation: {x: 0, y: 0, z: -0.94442, w: 0.32874}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.105762, 0.031055]}
        - {type: 3, dimensions: [0.01, 0.035055]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.052881}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.110762}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.545568, y: 0.115549, z: 0.120221}
        orientation: {x: 0, y: 0, z: 0.819679, w: 0.572823}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.133433, 0.020136]}
        - {type: 3, dimensions: [0.01, 0.024136]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.066717}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.138433}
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
