# A MoveIt problem as MoveIt poses it: problem 1 of the box family of the
# MotionBenchMaker-layout suite in moveit/ (a moveit_msgs/PlanningScene and a
# moveit_msgs/MotionPlanRequest as YAML, a joint-space goal). Run:
#   build/varm plan scenarios/moveit_problem.yaml --html out/moveit_box.html
name: moveit_box_0001
arm: {urdf: ../robots/panda.urdf, srdf: ../robots/panda.srdf, group: panda_arm}
moveit:
  scene: moveit/box/scene0001.yaml
  request: moveit/box/request0001.yaml
