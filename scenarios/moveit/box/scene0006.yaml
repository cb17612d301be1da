# A MotionBenchMaker-layout problem for robots/panda.urdf: box 0006, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: box_0006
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
    position: [-0.16824, -0.96182, -0.166733, -2.211535, -0.09441, 1.412472, 0.654777, 0.035, 0.035]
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
        position: {x: 0.45513, y: 0.246344, z: 0}
        orientation: {x: 0, y: 0, z: 0.090932, w: 0.995857}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.466482, 0.490303, 0.124333]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.062166}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.45513, y: 0.246344, z: 0.124333}
        orientation: {x: 0, y: 0, z: 0.090932, w: 0.995857}
      id: box
      primitives:
        - {type: 1, dimensions: [0.366482, 0.390303, 0.01628]}
        - {type: 1, dimensions: [0.01628, 0.390303, 0.21961]}
        - {type: 1, dimensions: [0.01628, 0.390303, 0.21961]}
        - {type: 1, dimensions: [0.333922, 0.01628, 0.21961]}
        - {type: 1, dimensions: [0.333922, 0.01628, 0.21961]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.00814}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.175101, y: 0, z: 0.109805}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.175101, y: 0, z: 0.109805}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: -0.187011, z: 0.109805}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0.187011, z: 0.109805}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.305117, y: 0.359925, z: 0.140613}
        orientation: {x: 0, y: 0, z: 0.573496, w: 0.819208}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.103632, 0.022873]}
        - {type: 3, dimensions: [0.01, 0.026873]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.051816}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.108632}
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
