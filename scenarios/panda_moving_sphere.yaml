# The Franka Emika Panda (robots/panda.urdf) reaches from the ready pose to a
# point ahead and to the left while a ball of 8 cm radius crosses the
# workspace from its right at 0.3 m/s, through the straight line from the
# start to the goal (near it from t = 1.5 s to t = 2.5 s), and a box slides
# along the floor on a path (docs/FORMAT.md, "Moving obstacles"). `varm plan`
# and `varm simulate` take the obstacles where they are at t = 0 (with a
# warning); the reactive controller avoids them as they move. Run:
#   build/varm simulate scenarios/panda_moving_sphere.yaml
name: panda_moving_sphere
arm:
  urdf: ../robots/panda.urdf      # relative to this file
  base_link: panda_link0
  tip_link: panda_hand_tcp
  link_radius: 0.04                # every link a capsule of 4 cm
  ignore_self_pairs: [[2, 4]]      # one capsule per link: 2 and 4 always overlap at the elbow
task: [x, y, z]
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]   # rad, the ready pose
goal: [0.5, 0.2, 0.4]                             # m, in panda_link0's frame
simulation:
  duration: 6
  gains: {k: 40, b: 4}
  end_point: {rule: goal, step: 0.05}
obstacles:
  - {ground: {z: 0}}
  # Crosses y = 0.1 (between start and goal) at t = 2 s.
  - {sphere: {center: [0.42, -0.5, 0.5], radius: 0.08, velocity: [0, 0.3, 0]}}
  # Still until 1 s, then along x and back; its centre at the path's points.
  - {box: {center: [0, 0, 0], size: [0.1, 0.1, 0.1],
           path: [[1, 0.7, -0.4, 0.05], [3, 0.4, -0.4, 0.05], [5, 0.7, -0.4, 0.05]]}}
