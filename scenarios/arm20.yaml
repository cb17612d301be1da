name: arm20
description: >
  A 20-link arm of 0.1 m links with 39 virtual points (every link's middle
  and every joint but the first) in the scene of fig6a: the end-point passes between the
  circles while the arm bends around the lower one.
arm:
  planar:
    links: {count: 20, length: 0.1}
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
  - {joint: 11}
  - {link: 11, at: 0.5}
  - {joint: 12}
  - {link: 12, at: 0.5}
  - {joint: 13}
  - {link: 13, at: 0.5}
  - {joint: 14}
  - {link: 14, at: 0.5}
  - {joint: 15}
  - {link: 15, at: 0.5}
  - {joint: 16}
  - {link: 16, at: 0.5}
  - {joint: 17}
  - {link: 17, at: 0.5}
  - {joint: 18}
  - {link: 18, at: 0.5}
  - {joint: 19}
  - {link: 19, at: 0.5}
  - {joint: 20}
  - {link: 20, at: 0.5}
task: [x, y]
start: [0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075, 0.075]
goal: [0.3, 1.4]
obstacles:
  - {circle: {center: [0.6, 1.05], radius: 0.12}}
  - {circle: {center: [0.55, 1.6], radius: 0.12}}
planner:
  search_radius: 0.08   # 10 cm links: a 12 cm area would always hold the arm's own next-but-one links
