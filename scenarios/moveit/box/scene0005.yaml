# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0005, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: box_0005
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
    position: [-0.099087, -0.700917, -0.000868, -2.236985, -0.1419, 1.378823, 0.883024, 0.035, 0.035]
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
        position: {x: 0.535383, y: 0.050232, z: 0}
        orientation: {x: 0, y: 0, z: 0.251333, w: 0.967901}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.425643, 0.46329, 0.245981]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.122991}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.535383, y: 0.050232, z: 0.245981}
        orientation: {x: 0, y: 0, z: 0.251333, w: 0.967901}
      id: box
      primitives:
        - {type: 1, dimensions: [0.325643, 0.36329, 0.015449]}
        - {type: 1, dimensions: [0.015449, 0.36329, 0.208445]}
        - {type: 1, dimensions: [0.015449, 0.36329, 0.208445]}
        - {type: 1, dimensions: [0.294745, 0.015449, 0.208445]}
        - {type: 1, dimensions: [0.294745, 0.015449, 0.208445]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.007725}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.155097, y: 0, z: 0.104223}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.155097, y: 0, z: 0.104223}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.17392, z: 0.104223}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.17392, z: 0.104223}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.567792, y: 0.212724, z: 0.26143}
        orientation: {x: 0, y: 0, z: 0.912386, w: 0.40933}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.107216, 0.02185]}
        - {type: 3, dimensions: [0.01, 0.02585]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.053608}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.112216}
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
