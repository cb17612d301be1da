# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_thin 0010, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_thin_0010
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
    position: [0.168295, -0.835753, -0.122421, -2.278347, 0.148341, 1.395235, 0.729178, 0.035, 0.035]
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
        position: {x: 0.531119, y: 0.042958, z: 0}
        orientation: {x: 0, y: 0, z: -0.043917, w: 0.999035}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.332343, 0.01, 0.811163]}
        - {type: 1, dimensions: [0.332343, 0.01, 0.811163]}
        - {type: 1, dimensions: [0.01, 0.855711, 0.811163]}
        - {type: 1, dimensions: [0.332343, 0.835711, 0.01]}
        - {type: 1, dimensions: [0.332343, 0.835711, 0.01]}
        - {type: 1, dimensions: [0.332343, 0.835711, 0.01]}
        - {type: 1, dimensions: [0.332343, 0.835711, 0.01]}
        - {type: 1, dimensions: [0.332343, 0.835711, 0.08739]}
        - {type: 1, dimensions: [0.332343, 0.01, 0.811163]}
      primitive_poses:
        - position: {x: 0.166171, y: -0.422855, z: 0.405582}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166171, y: 0.422855, z: 0.405582}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.337343, y: 0, z: 0.405582}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166171, y: 0, z: 0.09239}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166171, y: 0, z: 0.315752}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166171, y: 0, z: 0.57253}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166171, y: 0, z: 0.806163}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166171, y: 0, z: 0.043695}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.166171, y: 0, z: 0.405582}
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
