# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0004, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: table_under_pick_0004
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
    position: [0.022654, -0.855826, 0.026449, -2.203425, -0.15671, 1.564684, 0.712901, 0.035, 0.035]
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
        position: {x: 0.500246, y: -0.327323, z: 0}
        orientation: {x: 0, y: 0, z: -0.239077, w: 0.971001}
      id: table
      primitives:
        - {type: 1, dimensions: [0.566925, 1.116638, 0.03]}
        - {type: 3, dimensions: [0.527013, 0.025]}
        - {type: 3, dimensions: [0.527013, 0.025]}
        - {type: 3, dimensions: [0.527013, 0.025]}
        - {type: 3, dimensions: [0.527013, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.542013}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.233462, y: -0.508319, z: 0.263506}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.233462, y: -0.508319, z: 0.263506}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.233462, y: 0.508319, z: 0.263506}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.233462, y: 0.508319, z: 0.263506}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.500246, y: -0.327323, z: 0}
        orientation: {x: 0, y: 0, z: -0.239077, w: 0.971001}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.406925, 0.916638, 0.062939]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.03147}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.60121, y: -0.140793, z: 0.062939}
        orientation: {x: 0, y: 0, z: 0.747625, w: 0.664121}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.155962, 0.028793]}
        - {type: 3, dimensions: [0.01, 0.032793]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.077981}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.160962}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.366788, y: -0.488775, z: 0.062939}
        orientation: {x: 0, y: 0, z: -0.962218, w: 0.27228}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.135153, 0.029267]}
        - {type: 3, dimensions: [0.01, 0.033267]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.067576}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.140153}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.50657, y: -0.635646, z: 0.062939}
        orientation: {x: 0, y: 0, z: 0.273318, w: 0.961924}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.10009, 0.024504]}
        - {type: 3, dimensions: [0.01, 0.028504]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.050045}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.10509}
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
