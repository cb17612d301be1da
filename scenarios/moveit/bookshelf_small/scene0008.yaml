# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_small 0008, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: bookshelf_small_0008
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
    position: [-0.785476, 0.696767, 1.712505, -1.559581, -1.939333, 2.554929, -1.111233, 0.035, 0.035]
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
        position: {x: 0.382665, y: 0.278291, z: 0}
        orientation: {x: 0, y: 0, z: 0.208404, w: 0.978043}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.333548, 0.02, 0.796346]}
        - {type: 1, dimensions: [0.333548, 0.02, 0.796346]}
        - {type: 1, dimensions: [0.02, 0.604754, 0.796346]}
        - {type: 1, dimensions: [0.333548, 0.564754, 0.02]}
        - {type: 1, dimensions: [0.333548, 0.564754, 0.02]}
        - {type: 1, dimensions: [0.333548, 0.564754, 0.02]}
        - {type: 1, dimensions: [0.333548, 0.564754, 0.177235]}
      primitive_poses:
        - position: {x: 0.166774, y: -0.292377, z: 0.398173}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166774, y: 0.292377, z: 0.398173}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.343548, y: 0, z: 0.398173}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166774, y: 0, z: 0.187235}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166774, y: 0, z: 0.474135}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166774, y: 0, z: 0.786346}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166774, y: 0, z: 0.088618}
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
