# A MoveIt problem as a varm scenario (docs/FORMAT.md, "MoveIt problems").
arm:
  urdf: ../../../robots/panda.urdf
  srdf: panda_moveit.srdf
  group: panda_arm
  tip_link: panda_hand_tcp
moveit:
  scene: scene_all.yaml
  request: request_joints.yaml
