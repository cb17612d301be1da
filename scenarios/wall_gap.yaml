name: wall_gap
description: >
  A wall with a 25 cm gap: the five-link arm must thread its end-point and two
  links through the gap to reach a goal behind the wall.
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
start: [2.0, -0.7, -0.7, -0.7, -0.7]
goal: [1.55, 0.3]
obstacles:
  - {polyline: [[1.1, -0.4], [1.1, 0.55], [1.25, 0.55]]}
  - {polyline: [[1.25, 0.8], [1.1, 0.8], [1.1, 1.9]]}
