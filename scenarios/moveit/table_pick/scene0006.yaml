# A MotionBenchMaker-layout problem for robots/panda.urdf: table_pick 0006, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: table_pick_0006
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
    position: [-0.010808, -0.608133, 0.013695, -2.463994, 0.138014, 1.613945, 0.7219, 0.035, 0.035]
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
        position: {x: 0.560742, y: 0.117843, z: 0}
        orientation: {x: 0, y: 0, z: 0.189293, w: 0.981921}
      id: table
      primitives:
        - {type: 1, dimensions: [0.449373, 0.821741, 0.03]}
        - {type: 3, dimensions: [0.29841, 0.025]}
        - {type: 3, dimensions: [0.29841, 0.025]}
        - {type: 3, dimensions: [0.29841, 0.025]}
        - {type: 3, dimensions: [0.29841, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.31341}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.174687, y: -0.36087, z: 0.149205}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.174687, y: -0.36087, z: 0.149205}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.174687, y: 0.36087, z: 0.149205}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.174687, y: 0.36087, z: 0.149205}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.450142, y: 0.405143, z: 0.32841}
        orientation: {x: 0, y: 0, z: -0.095762, w: 0.995404}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.120336, 0.0205]}
        - {type: 3, dimensions: [0.01, 0.0245]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.060168}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.125336}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.603705, y: 0.334707, z: 0.32841}
        orientation: {x: 0, y: 0, z: 0.744648, w: 0.667457}
      id: item2
      primitives:
        - {type: 1, dimensions: [0.053393, 0.060769, 0.067353]}
        - {type: 1, dimensions: [0.059393, 0.066769, 0.015]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.033676}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.074853}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.647539, y: 0.090413, z: 0.32841}
        orientation: {x: 0, y: 0, z: -0.983441, w: 0.181231}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.152354, 0.022216]}
        - {type: 3, dimensions: [0.01, 0.026216]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.076177}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.157354}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.631292, y: -0.109554, z: 0.32841}
        orientation: {x: 0, y: 0, z: -0.909278, w: 0.416189}
      id: item4
      primitives:
        - {type: 3, dimensions: [0.137839, 0.02418]}
        - {type: 3, dimensions: [0.01, 0.02818]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.06892}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.142839}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.677334, y: 0.212046, z: 0.32841}
        orientation: {x: 0, y: 0, z: 0.125342, w: 0.992114}
      id: item5
      primitives:
        - {type: 3, dimensions: [0.091369, 0.024202]}
        - {type: 3, dimensions: [0.01, 0.028202]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.045685}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.096369}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.4913, y: 0.220214, z: 0.32841}
        orientation: {x: 0, y: 0, z: 0.592814, w: 0.805339}
      id: item6
      primitives:
        - {type: 3, dimensions: [0.137623, 0.029317]}
        - {type: 3, dimensions: [0.01, 0.033317]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.068811}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.142623}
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
