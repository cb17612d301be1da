# Fig. 4(c) of the paper: one virtual point on joint 3 (n = 2); both it and
# the end-point get a step toward the goal, and both move to it. With l n = 4
# rows and m = 5 joints the virtual arms are redundant (eq. 15): the weights
# do not change the step.
#   varm simulate scenarios/fig4c.yaml --json out/fig4c.json --csv out/fig4c.csv --svg docs/fig4c.svg
# The paper gives the arm (Table 1) but not the gains, steps, start or goal;
# the values chosen here are explained in docs/SIMULATION.md.
name: fig4c
description: Fig. 4(c), joint 3 and the end-point toward the goal
arm:
  planar:
    links: {count: 5, length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}   # Table 1
points:
  - {joint: 3}
task: [x, y]
# An arch over the x axis: absolute link angles 1.2, 0.6, 0, -0.6, -1.2 rad;
# the end-point starts at (1.35, 0), 1.56 m from the goal.
start: [1.2, -0.6, -0.6, -0.6, -0.6]
# Within 0.8 m of the base (links 1 + 2), so that joint 3 can reach it: a goal
# out of joint 3's reach drives links 1 and 2 into the straight, singular pose.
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
  virtual_points: {rule: goal, step: 0.05}      # joint 3: 5 cm toward the goal
  end_point: {rule: goal, step: 0.05}           # the end-point: 5 cm toward the goal
