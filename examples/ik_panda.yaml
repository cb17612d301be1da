# varm ik: the Panda's TCP to a pose (position and orientation), from the
# middle of the joint limits; every iterate stays within the URDF's limits.
# build/varm ik examples/ik_panda.yaml   (exit 0 when solved)
arm:
  urdf: ../robots/panda.urdf
  tip_link: panda_hand_tcp
target:
  position: [0.45, 0.1, 0.35]
  rpy: [3.14159265, 0, 0.3]   # gripper pointing down, turned 0.3 rad about the vertical
tolerance: 1.0e-5
time_limit: 0.5
