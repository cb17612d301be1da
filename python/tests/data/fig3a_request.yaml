# Fig. 3(a): the seven-link planar arm, task [x, y, phi], a virtual point on link 4.
# J is 6 x 7 of full row rank: the redundant case, eq. (15).
arm:
  planar:
    links: {count: 7, length: 0.3}
points:
  - {link: 4, at: 0.5}
task: [x, y, phi]
q: [0.3, -0.4, 0.5, 0.2, -0.6, 0.7, 0.25]
dx: [0.01, -0.005, 0.02, 0.0, 0.01, -0.01]
weights: [1, 1, 1, 2, 2, 2]
