# ARM.yaml of `varm bench-plan --arm ARM.yaml DIR` for the files here.
arm:
  urdf: ../../../robots/panda.urdf
  srdf: panda_moveit.srdf
  group: panda_arm
  tip_link: panda_hand_tcp
