# The Panda as MoveIt names it, for the MotionBenchMaker-layout problems of
# scenarios/moveit (varm bench-scenes --moveit): the group panda_arm of
# robots/panda.srdf is the chain panda_link0 -> panda_hand_tcp.
arm: {urdf: panda.urdf, srdf: panda.srdf, group: panda_arm}
