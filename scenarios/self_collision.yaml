name: self_collision
description: >
  Self-collision avoidance: a six-link arm starts curled up and must bring its
  end-point back past its own first links; no obstacles but the arm itself.
arm:
  planar:
    links: {count: 6, length: 0.3}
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
  - {joint: 6}
  - {link: 6, at: 0.5}
task: [x, y]
start: [0.0, 1.3, 1.3, 1.0, 0.2, 0.2]
goal: [0.45, -0.2]
planner:
  self_collision: true
