# Fig. 3(c): a seven-link planar arm, task [x, y, phi], a virtual point on link 6.
# Only joint 7 lies between the two points, so J (6 x 7) has rank 4: singular.
arm:
  planar:
    links: {count: 7, length: 0.3}
points:
  - {link: 6, at: 0.5}
task: [x, y, phi]
q: [0.3, -0.4, 0.5, 0.2, -0.6, 0.7, 0.25]
dx: [0.01, 0.0, 0.0, 0.0, 0.01, 0.0]
weights: [1, 1, 1, 2, 2, 2]
