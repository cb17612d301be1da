# A MotionBenchMaker-layout problem for robots/panda.urdf: table_under_pick 0007, written by
#   varm bench-scenes --moveit DIR --count 10 --seed 1
# Start and goal keep 1 cm from the scene and from the robot itself (its URDF collision geometry,
# the fingers at 0.035 m); the start is the ready pose perturbed; the straight joint-space line between them collides.
name: table_under_pick_0007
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
    position: [0.018672, -0.786208, 0.160776, -2.455925, 0.061198, 1.46348, 0.92027, 0.035, 0.035]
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
        position: {x: 0.592967, y: -0.099183, z: 0}
        orientation: {x: 0, y: 0, z: -0.10805, w: 0.994145}
      id: table
      primitives:
        - {type: 1, dimensions: [0.528774, 1.107407, 0.03]}
        - {type: 3, dimensions: [0.579391, 0.025]}
        - {type: 3, dimensions: [0.579391, 0.025]}
        - {type: 3, dimensions: [0.579391, 0.025]}
        - {type: 3, dimensions: [0.579391, 0.025]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.594391}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.214387, y: -0.503704, z: 0.289696}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.214387, y: -0.503704, z: 0.289696}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: -0.214387, y: 0.503704, z: 0.289696}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0.214387, y: 0.503704, z: 0.289696}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.592967, y: -0.099183, z: 0}
        orientation: {x: 0, y: 0, z: -0.10805, w: 0.994145}
      id: stand
      primitives:
        - {type: 1, dimensions: [0.368774, 0.907407, 0.105217]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.052609}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.683673, y: -0.243463, z: 0.105217}
        orientation: {x: 0, y: 0, z: -0.698575, w: 0.715537}
      id: item1
      primitives:
        - {type: 3, dimensions: [0.119839, 0.030314]}
        - {type: 3, dimensions: [0.01, 0.034314]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.059919}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.124839}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.675481, y: 0.172493, z: 0.105217}
        orientation: {x: 0, y: 0, z: -0.570256, w: 0.821467}
      id: item2
      primitives:
        - {type: 3, dimensions: [0.150456, 0.02602]}
        - {type: 3, dimensions: [0.01, 0.03002]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.075228}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.155456}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      meshes: []
      mesh_poses: []
      operation: 0
    - header: {frame_id: panda_link0}
      pose:
        position: {x: 0.619764, y: -0.099947, z: 0.105217}
        orientation: {x: 0, y: 0, z: 0.551516, w: 0.834164}
      id: item3
      primitives:
        - {type: 3, dimensions: [0.097733, 0.020527]}
        - {type: 3, dimensions: [0.01, 0.024527]}
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.048866}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.102733}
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
