# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0008, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: box_0008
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
    position: [0.098513, -0.736048, -0.162686, -2.545501, 0.101871, 1.420273, 0.95616, 0.035, 0.035]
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
        position: {x: 0.540199, y: 0.004326, z: 0}
        orientation: {x: 0, y: 0, z: 0.101164, w: 0.99487}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.457365, 0.436835, 0.132078]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.066039}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.540199, y: 0.004326, z: 0.132078}
        orientation: {x: 0, y: 0, z: 0.101164, w: 0.99487}
      id: box
      primitives:
        - {type: 1, dimensions: [0.357365, 0.336835, 0.019849]}
        - {type: 1, dimensions: [0.019849, 0.336835, 0.180993]}
        - {type: 1, dimensions: [0.019849, 0.336835, 0.180993]}
        - {type: 1, dimensions: [0.317668, 0.019849, 0.180993]}
        - {type: 1, dimensions: [0.317668, 0.019849, 0.180993]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.009924}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.168758, y: 0, z: 0.090497}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.168758, y: 0, z: 0.090497}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.158493, z: 0.090497}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.158493, z: 0.090497}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.401944, y: 0.086753, z: 0.151927}
        orientation: {x: 0, y: 0, z: 0.153283, w: 0.988182}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.145664, 0.023614]}
        - {type: 3, dimensions: [0.01, 0.027614]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.072832}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.150664}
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
