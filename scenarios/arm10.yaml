name: arm10
description: >
  A 10-link arm of 0.2 m links with 19 virtual points (every link's middle
  and every joint but the first) in the scene of fig6a: the end-point passes between the
  circles while the arm bends around the lower one.
arm:
  planar:
    links: {count: 10, length: 0.2}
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
  - {joint: 7}
  - {link: 7, at: 0.5}
  - {joint: 8}
  - {link: 8, at: 0.5}
  - {joint: 9}
  - {link: 9, at: 0.5}
  - {joint: 10}
  - {link: 10, at: 0.5}
task: [x, y]
start: [0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15]
goal: [0.3, 1.4]
obstacles:
  - {circle: {center: [0.6, 1.05], radius: 0.12}}
  - {circle: {center: [0.55, 1.6], radius: 0.12}}
