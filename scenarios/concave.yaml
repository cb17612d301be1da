name: concave
description: >
  A concave obstacle: a U-shaped polygon whose pocket holds the goal. The
  end-point must enter the pocket while the links keep off its two arms.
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
goal: [1.35, 0.6]
obstacles:
  - {polygon: [[1.0, 0.2], [1.7, 0.2], [1.7, 1.0], [1.0, 1.0], [1.0, 0.76], [1.5, 0.76], [1.5, 0.44], [1.0, 0.44]]}
