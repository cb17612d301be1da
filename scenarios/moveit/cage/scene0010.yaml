# A MotionBenchMaker-layout problem for robots/panda.urdf: cage 0010, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: cage_0010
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
    position: [0.124299, -0.816466, 0.071078, -2.344073, 0.197226, 1.500739, 0.975574, 0.035, 0.035]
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
        position: {x: 0.493535, y: 0.312708, z: 0}
        orientation: {x: 0, y: 0, z: 0.326699, w: 0.945129}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.530366, 0.530366, 0.116431]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.058216}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.493535, y: 0.312708, z: 0.116431}
        orientation: {x: 0, y: 0, z: 0.326699, w: 0.945129}
      id: cage
      primitives:
        - {type: 3, dimensions: [0.378169, 0.010096]}
        - {type: 3, dimensions: [0.378169, 0.010096]}
        - {type: 3, dimensions: [0.378169, 0.010096]}
        - {type: 3, dimensions: [0.378169, 0.010096]}
        - {type: 3, dimensions: [0.378169, 0.010096]}
        - {type: 3, dimensions: [0.378169, 0.010096]}
        - {type: 3, dimensions: [0.378169, 0.010096]}
        - {type: 3, dimensions: [0.430366, 0.010096]}
        - {type: 3, dimensions: [0.430366, 0.010096]}
        - {type: 3, dimensions: [0.430366, 0.010096]}
        - {type: 3, dimensions: [0.430366, 0.010096]}
        - {type: 3, dimensions: [0.430366, 0.010096]}
        - {type: 3, dimensions: [0.430366, 0.010096]}
        - {type: 3, dimensions: [0.430366, 0.010096]}
        - {type: 3, dimensions: [0.430366, 0.010096]}
        - {type: 3, dimensions: [0.430366, 0.010096]}
        - {type: 2, dimensions: [0.03]}
      primitive_poses:
        - position: {x: -0.215183, y: -0.215183, z: 0.189085}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.215183, y: -0.215183, z: 0.189085}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.215183, y: 0.215183, z: 0.189085}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.215183, y: 0.215183, z: 0.189085}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.215183, y: 0, z: 0.189085}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.215183, z: 0.189085}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.215183, z: 0.189085}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.215183, y: 0, z: 0.378169}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.215183, y: 0, z: 0.378169}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.215183, z: 0.378169}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.215183, z: 0.378169}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: -0.215183, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.215183, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.215183, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.215183, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0, z: 0.378169}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0.215183, y: 0.215183, z: 0.378169}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.512025, y: 0.324084, z: 0.116431}
        orientation: {x: 0, y: 0, z: 0.506905, w: 0.862002}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.13758, 0.030841]}
        - {type: 3, dimensions: [0.01, 0.034841]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.06879}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.14258}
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
