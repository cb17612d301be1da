# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0003, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is a grasp pose in another cell; the straight joint-space line between them collides.
name: table_under_pick_0003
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
    position: [-0.916624, 0.207122, -0.282274, -2.4871, 2.453834, 1.935527, 1.114499, 0.035, 0.035]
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
        position: {x: 0.467598, y: -0.289925, z: 0}
        orientation: {x: 0, y: 0, z: -0.206303, w: 0.978488}
      id: table
      primitives:
        - {type: 1, dimensions: [0.511957, 1.138506, 0.03]}
        - {type: 3, dimensions: [0.498318, 0.025]}
        - {type: 3, dimensions: [0.498318, 0.025]}
        - {type: 3, dimensions: [0.498318, 0.025]}
        - {type: 3, dimensions: [0.498318, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.513318}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.205978, y: -0.519253, z: 0.249159}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.205978, y: -0.519253, z: 0.249159}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.205978, y: 0.519253, z: 0.249159}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.205978, y: 0.519253, z: 0.249159}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.467598, y: -0.289925, z: 0}
        orientation: {x: 0, y: 0, z: -0.206303, w: 0.978488}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.351957, 0.938506, 0.13322]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.06661}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.405208, y: -0.196047, z: 0.13322}
        orientation: {x: 0, y: 0, z: -0.246328, w: 0.969186}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.082914, 0.022786]}
        - {type: 3, dimensions: [0.01, 0.026786]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.041457}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.087914}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.352857, y: -0.5252, z: 0.13322}
        orientation: {x: 0, y: 0, z: -0.968206, w: 0.250155}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.150255, 0.025493]}
        - {type: 3, dimensions: [0.01, 0.029493]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.075128}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.155255}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.505398, y: -0.088881, z: 0.13322}
        orientation: {x: 0, y: 0, z: -0.999951, w: 0.009884}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.115614, 0.027769]}
        - {type: 3, dimensions: [0.01, 0.031769]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.057807}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.120614}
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
