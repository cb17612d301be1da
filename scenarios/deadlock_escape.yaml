name: deadlock_escape
description: >
  The goal behind a wall that the arm must reach around below. The
  virtual-arm planner deadlocks (the end-point is pulled into the wall); the
  hybrid planner escapes with OMPL toward inverse-kinematics goal
  configurations (varm plan --planner hybrid, the default).
arm:
  planar:
    links: {count: 5, length: 0.4}
points:
  - {link: 1, at: 0.5}
  - {joint: 2}
  - {link: 2, at: 0.5}
  - {joint: 3}
  - {link: 3, at: 0.5}
  - {joint: 4}
  - {link: 4, at: 0.5}
  - {joint: 5}
  - {link: 5, at: 0.5}
task: [x, y]
start: [1.6, -0.5, -0.5, -0.5, -0.5]
goal: [1.65, 0.5]
obstacles:
  - {segment: [[1.45, 0.2], [1.45, 1.6]]}
planner:
  max_steps: 1000
  deadlock_steps: 40
