name: deadlock
description: >
  The deadlock the paper warns of: the goal lies straight behind a long wall.
  The end-point is pulled into the wall and pushed back by it; with local
  information only, the planner cannot find the way around and must say so.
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
goal: [1.8, 0.7]
obstacles:
  - {segment: [[1.45, -0.6], [1.45, 1.8]]}
planner:
  max_steps: 1000
  deadlock_steps: 40
