# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_small 0005, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: bookshelf_small_0005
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
    position: [-1.223646, 0.721498, 1.976275, -1.814502, -2.229643, 2.106779, -0.844732, 0.035, 0.035]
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
        position: {x: 0.528957, y: -0.055709, z: 0}
        orientation: {x: 0, y: 0, z: 0.028527, w: 0.999593}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.314906, 0.02, 1.096256]}
        - {type: 1, dimensions: [0.314906, 0.02, 1.096256]}
        - {type: 1, dimensions: [0.02, 0.713389, 1.096256]}
        - {type: 1, dimensions: [0.314906, 0.673389, 0.02]}
        - {type: 1, dimensions: [0.314906, 0.673389, 0.02]}
        - {type: 1, dimensions: [0.314906, 0.673389, 0.02]}
        - {type: 1, dimensions: [0.314906, 0.673389, 0.02]}
        - {type: 1, dimensions: [0.314906, 0.673389, 0.222293]}
      primitive_poses:
        - position: {x: 0.157453, y: -0.346694, z: 0.548128}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.157453, y: 0.346694, z: 0.548128}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.324906, y: 0, z: 0.548128}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.157453, y: 0, z: 0.232293}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.157453, y: 0, z: 0.508991}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.157453, y: 0, z: 0.796671}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.157453, y: 0, z: 1.086256}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.157453, y: 0, z: 0.111147}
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
