# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0009, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_under_pick_0009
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
    position: [1.095705, -0.493614, -2.139241, -2.963023, 2.725515, 1.607719, 0.369726, 0.035, 0.035]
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
        position: {x: 0.498728, y: -0.326708, z: 0}
        orientation: {x: 0, y: 0, z: -0.325944, w: 0.945389}
      id: table
      primitives:
        - {type: 1, dimensions: [0.548118, 0.965019, 0.03]}
        - {type: 3, dimensions: [0.533309, 0.025]}
        - {type: 3, dimensions: [0.533309, 0.025]}
        - {type: 3, dimensions: [0.533309, 0.025]}
        - {type: 3, dimensions: [0.533309, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.548309}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.224059, y: -0.43251, z: 0.266654}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.224059, y: -0.43251, z: 0.266654}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.224059, y: 0.43251, z: 0.266654}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.224059, y: 0.43251, z: 0.266654}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.498728, y: -0.326708, z: 0}
        orientation: {x: 0, y: 0, z: -0.325944, w: 0.945389}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.388118, 0.765019, 0.081149]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.040574}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.550924, y: -0.071033, z: 0.081149}
        orientation: {x: 0, y: 0, z: 0.989902, w: 0.14175}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.131682, 0.029337]}
        - {type: 3, dimensions: [0.01, 0.033337]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.065841}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.136682}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.377431, y: -0.313506, z: 0.081149}
        orientation: {x: 0, y: 0, z: -0.166126, w: 0.986105}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.150304, 0.02823]}
        - {type: 3, dimensions: [0.01, 0.03223]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.075152}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.155304}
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
