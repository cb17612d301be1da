name: fig6b
description: >
  The paper's Fig. 6b: the five-link arm of Table 1 with nine virtual points
  and searched areas of 12 cm. The arm reaches down between a circle and a
  square; its third and fourth links bend over the circle.
arm:
  planar:
    links: {count: 5, length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}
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
start: [1.6, -0.3, -0.3, -0.3, -0.3]
goal: [1.3, 0.7]
obstacles:
  - {circle: {center: [1.0, 0.9], radius: 0.1}}
  - {polygon: [[1.35, 0.8], [1.55, 0.8], [1.55, 1.0], [1.35, 1.0]]}
planner:
  search_radius: 0.12
