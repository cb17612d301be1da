# The reactive controller (docs/REACTIVE.md): the Panda (robots/panda.urdf)
# reaches a point ahead and to the left, arriving after about 1 s; at
# t = 1.6 s a ball of 6 cm radius crosses right through that goal at 0.5 m/s.
# The velocity dampers move the arm out of its way and Steps 1-5 bring it
# back; with `controller: {damper: false}` the ball hits the arm resting at
# its goal. Run:
#   build/varm react scenarios/panda_react_crossing.yaml --html crossing.html
name: panda_react_crossing
arm:
  urdf: ../robots/panda.urdf      # relative to this file
  base_link: panda_link0
  tip_link: panda_hand_tcp
  link_radius: 0.04                # every link a capsule of 4 cm
  ignore_self_pairs: [[2, 4], [4, 7], [5, 7]]
points:                            # the whole arm: Steps 1-3 and the dampers on every point
  - {link: 2, at: 0.5}
  - {joint: 3}
  - {link: 3, at: 0.5}
  - {joint: 4}
  - {link: 4, at: 0.5}
  - {joint: 5}
  - {link: 6, at: 0.5}
  - {joint: 7}
  - {link: 7, at: 0.5}
task: [x, y, z]
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]   # rad, the ready pose
goal: [0.5, 0.2, 0.4]                             # m, in panda_link0's frame
simulation:
  duration: 6
  gains: {k: 40, b: 4}
controller:
  rate: 1000
  speed: 0.25
obstacles:
  - {ground: {z: 0}}
  # At the goal at t = 1.6 s.
  - {sphere: {center: [0.5, -0.6, 0.4], radius: 0.06, velocity: [0, 0.5, 0]}}
