# Fig. 3(b): the same arm with five virtual points (on links 2 to 6): J is 18 x 7 of
# full column rank: the over-constrained case, eq. (16).
arm:
  planar:
    links: {count: 7, length: 0.3}
points:
  - {link: 2, at: 0.5}
  - {link: 3, at: 0.5}
  - {link: 4, at: 0.5}
  - {link: 5, at: 0.5}
  - {link: 6, at: 0.5}
task: [x, y, phi]
q: [0.3, -0.4, 0.5, 0.2, -0.6, 0.7, 0.25]
dx: [0.0, 0.0, 0.0, 0.005, 0.0, 0.01, 0.0, 0.0, 0.0, 0.01, 0.0, 0.0, 0.0, 0.005, 0.0, 0.01, 0.01, 0.0]
weights: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 10, 10, 10]
