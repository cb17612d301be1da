# Fig. 4(a) of the paper: nine virtual arms (n = 10), on the middle of every
# link and on every joint but the first; every virtual point's desired
# displacement is the null vector ("hold"), the end-point's is a step toward
# the goal. The virtual points try to keep their places but are pulled along.
#   varm simulate scenarios/fig4a.yaml --json out/fig4a.json --csv out/fig4a.csv --svg docs/fig4a.svg
# The paper gives the arm (Table 1) but not the gains, steps, start or goal;
# the values chosen here are explained in docs/SIMULATION.md.
name: fig4a
description: Fig. 4(a), null virtual displacements (hold)
arm:
  planar:
    links: {count: 5, length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}   # Table 1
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
# An arch over the x axis: absolute link angles 1.2, 0.6, 0, -0.6, -1.2 rad;
# the end-point starts at (1.35, 0), 1.56 m from the goal.
start: [1.2, -0.6, -0.6, -0.6, -0.6]
# Within 0.8 m of the base, so that joint 3 can reach it too (Fig. 4c).
goal: [0.0, 0.7]
simulation:
  duration: 20          # s, time limit
  step: 0.0005          # s, RK4 integration step
  control_period: 0.001 # s, eq. (17) evaluated and held (2 RK4 steps)
  # Diagonal K_j and B_j (eq. 17), decreasing toward the tip with the inertia
  # that each joint moves; K/B = 10 1/s everywhere.
  gains: {k: [80, 60, 40, 20, 10], b: [8, 6, 4, 2, 1]}
  tolerance: 0.005      # m, end-point distance that counts as reached
  rest_speed: 0.02      # rad/s, every joint slower than this counts as at rest
  gravity: false        # the paper's arm moves in a horizontal plane
  virtual_points: {rule: hold}                  # dX_i* = 0, weight 1
  end_point: {rule: goal, step: 0.05, weight: 100}  # 5 cm toward the goal; priority over the 9 holds (eq. 10)
