# A MotionBenchMaker-layout problem for robots/panda.urdf: bookshelf_tall 0005, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: bookshelf_tall_0005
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
    position: [-0.060799, -0.944881, 0.102459, -2.370037, -0.00496, 1.747081, 0.782427, 0.035, 0.035]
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
        position: {x: 0.504309, y: 0.033307, z: 0}
        orientation: {x: 0, y: 0, z: 0.068407, w: 0.997658}
      id: bookshelf
      primitives:
        - {type: 1, dimensions: [0.30726, 0.025, 1.398661]}
        - {type: 1, dimensions: [0.30726, 0.025, 1.398661]}
        - {type: 1, dimensions: [0.025, 0.610766, 1.398661]}
        - {type: 1, dimensions: [0.30726, 0.560766, 0.025]}
        - {type: 1, dimensions: [0.30726, 0.560766, 0.025]}
        - {type: 1, dimensions: [0.30726, 0.560766, 0.025]}
        - {type: 1, dimensions: [0.30726, 0.560766, 0.025]}
        - {type: 1, dimensions: [0.30726, 0.560766, 0.025]}
        - {type: 1, dimensions: [0.30726, 0.560766, 0.025]}
      primitive_poses:
        - position: {x: 0.15363, y: -0.292883, z: 0.69933}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15363, y: 0.292883, z: 0.69933}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.31976, y: 0, z: 0.69933}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15363, y: 0, z: 0.002366}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15363, y: 0, z: 0.28407}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15363, y: 0, z: 0.55954}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15363, y: 0, z: 0.852632}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15363, y: 0, z: 1.12395}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.15363, y: 0, z: 1.386161}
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
