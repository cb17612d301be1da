# A MotionBenchMaker-layout problem for robots/panda.urdf: cage 0001, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: cage_0001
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
    position: [-0.114574, -0.660565, -0.105041, -2.236713, 0.103367, 1.462332, 0.632517, 0.035, 0.035]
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
        position: {x: 0.45945, y: 0.24237, z: 0}
        orientation: {x: 0, y: 0, z: 0.164107, w: 0.986443}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.551271, 0.551271, 0.152624]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.076312}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.45945, y: 0.24237, z: 0.152624}
        orientation: {x: 0, y: 0, z: 0.164107, w: 0.986443}
      id: cage
      primitives:
        - {type: 3, dimensions: [0.310436, 0.01098]}
        - {type: 3, dimensions: [0.310436, 0.01098]}
        - {type: 3, dimensions: [0.310436, 0.01098]}
        - {type: 3, dimensions: [0.310436, 0.01098]}
        - {type: 3, dimensions: [0.310436, 0.01098]}
        - {type: 3, dimensions: [0.310436, 0.01098]}
        - {type: 3, dimensions: [0.310436, 0.01098]}
        - {type: 3, dimensions: [0.451271, 0.01098]}
        - {type: 3, dimensions: [0.451271, 0.01098]}
        - {type: 3, dimensions: [0.451271, 0.01098]}
        - {type: 3, dimensions: [0.451271, 0.01098]}
        - {type: 3, dimensions: [0.451271, 0.01098]}
        - {type: 3, dimensions: [0.451271, 0.01098]}
        - {type: 3, dimensions: [0.451271, 0.01098]}
        - {type: 3, dimensions: [0.451271, 0.01098]}
        - {type: 3, dimensions: [0.451271, 0.01098]}
      primitive_poses:
        - position: {x: -0.225636, y: -0.225636, z: 0.155218}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.225636, y: -0.225636, z: 0.155218}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.225636, y: 0.225636, z: 0.155218}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.225636, y: 0.225636, z: 0.155218}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.225636, y: 0, z: 0.155218}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.225636, z: 0.155218}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.225636, z: 0.155218}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.225636, y: 0, z: 0.310436}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.225636, y: 0, z: 0.310436}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.225636, z: 0.310436}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.225636, z: 0.310436}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: -0.225636, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0.225636, y: 0, z: 0.03}
          orientation: {x: 0.707107, y: 0, z: 0, w: 0.707107}
        - position: {x: 0, y: -0.225636, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0.225636, z: 0.03}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
        - position: {x: 0, y: 0, z: 0.310436}
          orientation: {x: 0, y: 0.707107, z: 0, w: 0.707107}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.529876, y: 0.161147, z: 0.152624}
        orientation: {x: 0, y: 0, z: -0.937318, w: 0.348474}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.12064, 0.025929]}
        - {type: 3, dimensions: [0.01, 0.029929]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.06032}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.12564}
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
