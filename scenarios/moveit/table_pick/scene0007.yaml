# A MotionBenchMaker-layout problem for robots/panda.urdf: table_pick 0007, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: table_pick_0007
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
    position: [0.149006, -0.944867, 0.126623, -2.549391, 0.046014, 1.72727, 0.70487, 0.035, 0.035]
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
        position: {x: 0.548343, y: -0.068031, z: 0}
        orientation: {x: 0, y: 0, z: -0.155677, w: 0.987808}
      id: table
      primitives:
        - {type: 1, dimensions: [0.405941, 0.956902, 0.03]}
        - {type: 3, dimensions: [0.317622, 0.025]}
        - {type: 3, dimensions: [0.317622, 0.025]}
        - {type: 3, dimensions: [0.317622, 0.025]}
        - {type: 3, dimensions: [0.317622, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.332622}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.15297, y: -0.428451, z: 0.158811}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15297, y: -0.428451, z: 0.158811}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.15297, y: 0.428451, z: 0.158811}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15297, y: 0.428451, z: 0.158811}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.501838, y: 0.076684, z: 0.347622}
        orientation: {x: 0, y: 0, z: -0.743252, w: 0.669012}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.124375, 0.028336]}
        - {type: 3, dimensions: [0.01, 0.032336]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.062188}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.129375}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.54203, y: -0.062106, z: 0.347622}
        orientation: {x: 0, y: 0, z: -0.647587, w: 0.761991}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.119421, 0.027171]}
        - {type: 3, dimensions: [0.01, 0.031171]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.05971}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.124421}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.681918, y: 0.234037, z: 0.347622}
        orientation: {x: 0, y: 0, z: -0.295576, w: 0.955319}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.117226, 0.023096]}
        - {type: 3, dimensions: [0.01, 0.027096]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.058613}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.122226}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.692095, y: 0.094119, z: 0.347622}
        orientation: {x: 0, y: 0, z: 0.736509, w: 0.676428}
      id: item4
      primitives:
        - {type: 3, dimensions: [0.080242, 0.028241]}
        - {type: 3, dimensions: [0.01, 0.032241]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.040121}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.085242}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.503195, y: -0.319231, z: 0.347622}
        orientation: {x: 0, y: 0, z: 0.947786, w: 0.318907}
      id: item5
      primitives:
        - {type: 3, dimensions: [0.104789, 0.022047]}
        - {type: 3, dimensions: [0.01, 0.026047]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.052395}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.109789}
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
