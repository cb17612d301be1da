# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_tall 0002, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: bookshelf_tall_0002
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
    position: [0.179512, -0.177649, -0.677148, -1.66919, 1.344428, 2.843726, 2.478259, 0.035, 0.035]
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
        position: {x: 0.45949, y: -0.244643, z: 0}
        orientation: {x: 0, y: 0, z: -0.209272, w: 0.977858}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.300941, 0.025, 1.496138]}
        - {type: 1, dimensions: [0.300941, 0.025, 1.496138]}
        - {type: 1, dimensions: [0.025, 0.691636, 1.496138]}
        - {type: 1, dimensions: [0.300941, 0.641636, 0.025]}
        - {type: 1, dimensions: [0.300941, 0.641636, 0.025]}
        - {type: 1, dimensions: [0.300941, 0.641636, 0.025]}
        - {type: 1, dimensions: [0.300941, 0.641636, 0.025]}
        - {type: 1, dimensions: [0.300941, 0.641636, 0.025]}
        - {type: 1, dimensions: [0.300941, 0.641636, 0.025]}
      primitive_poses:
        - position: {x: 0.15047, y: -0.333318, z: 0.748069}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15047, y: 0.333318, z: 0.748069}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.313441, y: 0, z: 0.748069}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15047, y: 0, z: 0.027554}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15047, y: 0, z: 0.323699}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15047, y: 0, z: 0.620297}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15047, y: 0, z: 0.908311}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15047, y: 0, z: 1.186238}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15047, y: 0, z: 1.483638}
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
