name: fig6a
description: >
  The paper's Fig. 6: the five-link arm of Table 1 with nine virtual points
  (the middle of every link and every joint but the first), searched areas of
  12 cm. The end-point passes between two obstacles while the arm bends around
  the lower one.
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
start: [0.3, 0.3, 0.3, 0.3, 0.3]
goal: [0.3, 1.4]
obstacles:
  - {circle: {center: [0.6, 1.05], radius: 0.12}}
  - {circle: {center: [0.55, 1.6], radius: 0.12}}
planner:
  search_radius: 0.12
