# A moveit_msgs/PlanningScene as YAML (field names of the message), written
# for tests/io/read/test_moveit_scene.cpp: one of each primitive, a rotated object
# pose composed with a primitive pose, a mesh, an allowed-collision matrix, an
# attached object and a robot state.
name: test_scene
robot_model_name: panda
fixed_frame_transforms:
  - header: {frame_id: world}
    child_frame_id: world
    transform:
      translation: {x: 0, y: 0, z: 0}
      rotation: {x: 0, y: 0, z: 0, w: 1}
robot_state:
  joint_state:
    header: {frame_id: world}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7,
           panda_finger_joint1, panda_finger_joint2]
    position: [0.1, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.035, 0.035]
  attached_collision_objects:
    - link_name: panda_hand
      object:
        header: {frame_id: panda_hand}
        id: held_box
        pose:
          position: {x: 0, y: 0, z: 0.1}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        primitives:
          - type: 1
            dimensions: [0.02, 0.02, 0.04]
        primitive_poses:
          - position: {x: 0, y: 0, z: 0}
            orientation: {x: 0, y: 0, z: 0, w: 1}
        operation: "\0"
      touch_links: [panda_hand, panda_leftfinger, panda_rightfinger]
  is_diff: false
world:
  collision_objects:
    - header: {frame_id: panda_link0}
      id: turned_bar
      pose:                       # turned 90 degrees about z
        position: {x: 0.6, y: 0.4, z: 0.3}
        orientation: {x: 0, y: 0, z: 0.7071067811865476, w: 0.7071067811865476}
      primitives:
        - type: 1                 # BOX [x, y, z]
          dimensions: [0.2, 0.05, 0.05]
      primitive_poses:            # 0.1 m along the object's x: the world's y
        - position: {x: 0.1, y: 0, z: 0}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      operation: 0
    - header: {frame_id: world}
      id: ball
      primitives:
        - type: 2                 # SPHERE [radius]
          dimensions: [0.05]
      primitive_poses:
        - position: {x: 0.7, y: -0.4, z: 0.3}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      operation: "\0"
    - header: {frame_id: world}
      id: post
      pose:
        position: {x: -0.5, y: 0.5, z: 0}
        orientation: {x: 0, y: 0, z: 0, w: 1}
      primitives:
        - type: 3                 # CYLINDER [height, radius]
          dimensions: [0.4, 0.03]
        - type: 4                 # CONE [height, radius]
          dimensions: [0.2, 0.08]
      primitive_poses:
        - position: {x: 0, y: 0, z: 0.2}
          orientation: {x: 0, y: 0, z: 0, w: 1}
        - position: {x: 0, y: 0, z: 0.5}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      operation: "\0"
    - header: {frame_id: world}
      id: wedge
      meshes:
        - vertices:
            - {x: 0, y: 0, z: 0}
            - {x: 0.1, y: 0, z: 0}
            - {x: 0, y: 0.1, z: 0}
            - {x: 0, y: 0, z: 0.1}
          triangles:
            - vertex_indices: [0, 2, 1]
            - vertex_indices: [0, 1, 3]
            - vertex_indices: [0, 3, 2]
            - vertex_indices: [1, 2, 3]
      mesh_poses:
        - position: {x: -0.5, y: -0.5, z: 0.2}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      operation: "\0"
allowed_collision_matrix:
  entry_names: [panda_link5, panda_link7, held_box, ball]
  entry_values:
    - enabled: [false, true, false, false]
    - enabled: [true, false, false, false]
    - enabled: [false, false, false, false]
    - enabled: [false, false, false, false]
link_padding: []
link_scale: []
object_colors: []
is_diff: false
