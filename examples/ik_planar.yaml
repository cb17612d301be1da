# varm ik on the paper's five-link planar arm (Table 1's lengths) within
# limits: a batch of targets, one JSON line each. The virtual point on joint 3
# holds a posture at level 2, below the end-point's level 1.
# build/varm ik examples/ik_planar.yaml   (exit 0 when every target is solved)
arm:
  planar:
    links: {count: 5, length: 0.4}
  limits: [[-2.5, 2.5], [-2.5, 2.5], [-2.5, 2.5], [-2.5, 2.5], [-2.5, 2.5]]
points:
  - {joint: 3}
posture: [[0.3, 0.6]]
levels: [2]
targets:
  - [1.2, 0.8]
  - {position: [1.0, 0.6], phi: 0.0}
  - {position: [-0.5, 1.1], phi: 2.0}
time_limit: 0.5
