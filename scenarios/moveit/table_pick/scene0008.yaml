# A MotionBenchMaker-layout problem for robots/panda.urdf: table_pick 0008, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_pick_0008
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
    position: [-0.017739, -0.671479, -0.588655, -2.934661, 2.555802, 2.470949, 0.866645, 0.035, 0.035]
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
        position: {x: 0.594644, y: -0.063578, z: 0}
        orientation: {x: 0, y: 0, z: -0.12571, w: 0.992067}
      id: table
      primitives:
        - {type: 1, dimensions: [0.533905, 0.820942, 0.03]}
        - {type: 3, dimensions: [0.218772, 0.025]}
        - {type: 3, dimensions: [0.218772, 0.025]}
        - {type: 3, dimensions: [0.218772, 0.025]}
        - {type: 3, dimensions: [0.218772, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.233772}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.216953, y: -0.360471, z: 0.109386}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.216953, y: -0.360471, z: 0.109386}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.216953, y: 0.360471, z: 0.109386}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.216953, y: 0.360471, z: 0.109386}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.593388, y: 0.152635, z: 0.248772}
        orientation: {x: 0, y: 0, z: -0.746811, w: 0.665037}
      id: item1
      primitives:
        - {type: 1, dimensions: [0.064161, 0.067264, 0.083487]}
        - {type: 1, dimensions: [0.070161, 0.073264, 0.015]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.041744}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.090987}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.746307, y: -0.289894, z: 0.248772}
        orientation: {x: 0, y: 0, z: -0.061159, w: 0.998128}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.097727, 0.028915]}
        - {type: 3, dimensions: [0.01, 0.032915]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.048863}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.102727}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.837895, y: 0.223634, z: 0.248772}
        orientation: {x: 0, y: 0, z: -0.844567, w: 0.535451}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.119013, 0.025489]}
        - {type: 3, dimensions: [0.01, 0.029489]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.059507}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.124013}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.576125, y: -0.3502, z: 0.248772}
        orientation: {x: 0, y: 0, z: -0.516752, w: 0.856135}
      id: item4
      primitives:
        - {type: 1, dimensions: [0.05087, 0.072372, 0.06099]}
        - {type: 1, dimensions: [0.05687, 0.078372, 0.015]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.030495}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.06849}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.44799, y: -0.17237, z: 0.248772}
        orientation: {x: 0, y: 0, z: 0.756308, w: 0.654216}
      id: item5
      primitives:
        - {type: 3, dimensions: [0.134705, 0.024361]}
        - {type: 3, dimensions: [0.01, 0.028361]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.067353}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.139705}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.706743, y: -0.137028, z: 0.248772}
        orientation: {x: 0, y: 0, z: 0.830068, w: 0.557662}
      id: item6
      primitives:
        - {type: 3, dimensions: [0.093524, 0.023236]}
        - {type: 3, dimensions: [0.01, 0.027236]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.046762}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.098524}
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
