# A MotionBenchMaker-layout problem for robots/panda.urdf: cage 0003, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: cage_0003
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
    position: [-0.133787, -0.858727, 0.051299, -2.424558, -0.108222, 1.689663, 0.670001, 0.035, 0.035]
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
        position: {x: 0.508463, y: 0.281888, z: 0}
        orientation: {x: 0, y: 0, z: 0.212136, w: 0.97724}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.500687, 0.500687, 0.223898]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.111949}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.508463, y: 0.281888, z: 0.223898}
        orientation: {x: 0, y: 0, z: 0.212136, w: 0.97724}
      id: cage
      primitives:
        - {type: 3, dimensions: [0.376963, 0.009636]}
        - {type: 3, dimensions: [0.376963, 0.009636]}
        - {type: 3, dimensions: [0.376963, 0.009636]}
        - {type: 3, dimensions: [0.376963, 0.009636]}
        - {type: 3, dimensions: [0.376963, 0.009636]}
        - {type: 3, dimensions: [0.376963, 0.009636]}
        - {type: 3, dimensions: [0.376963, 0.009636]}
        - {type: 3, dimensions: [0.400687, 0.009636]}
        - {type: 3, dimensions: [0.400687, 0.009636]}
        - {type: 3, dimensions: [0.400687, 0.009636]}
        - {type: 3, dimensions: [0.400687, 0.009636]}
        - {type: 3, dimensions: [0.400687, 0.009636]}
        - {type: 3, dimensions: [0.400687, 0.009636]}
        - {type: 3, dimensions: [0.400687, 0.009636]}
        - {type: 3, dimensions: [0.400687, 0.009636]}
        - {type: 3, dimensions: [0.400687, 0.009636]}
        - {type: 2, dimensions: [0.03]}
      primitive_poses:
        - position: {x: -0.200343, y: -0.200343, z: 0.188481}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.200343, y: -0.200343, z: 0.188481}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.200343, y: 0.200343, z: 0.188481}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.200343, y: 0.200343, z: 0.188481}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.200343, y: 0, z: 0.188481}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.200343, z: 0.188481}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.200343, z: 0.188481}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.200343, y: 0, z: 0.376963}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.200343, y: 0, z: 0.376963}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.200343, z: 0.376963}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.200343, z: 0.376963}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: -0.200343, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.200343, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.200343, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.200343, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0, z: 0.376963}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0.200343, y: 0.200343, z: 0.376963}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.592533, y: 0.268264, z: 0.223898}
        orientation: {x: 0, y: 0, z: 0.125859, w: 0.992048}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.145777, 0.029442]}
        - {type: 3, dimensions: [0.01, 0.033442]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.072889}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.150777}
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
