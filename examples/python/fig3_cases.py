"""The three cases of the paper's Fig. 3 with the virtual-arm solver (eq. 5-16).

A seven-link planar arm (m = 7), task [x, y, phi] (l = 3):
  (a) a virtual point on link 4: J is 6 x 7 of full row rank, redundant, eq. (15);
  (b) five virtual points (links 2 to 6): J is 18 x 7 of full column rank, over-constrained, eq. (16);
  (c) a virtual point on link 6: only joint 7 lies between it and the end-point, J is 6 x 7 of rank 4.
For each: the case, the rank of J, the step dq toward "the virtual points hold, the end-point moves
1 cm along x", and how far dX = J dq (eq. 14) is from that desired dX*.
Run: PYTHONPATH=build/python python3 examples/python/fig3_cases.py
"""
import numpy as np

import varm

CASES = {"a": [4], "b": [2, 3, 4, 5, 6], "c": [6]}


def main():
    chain = varm.Chain.planar([0.3] * 7)
    task = varm.Task(["x", "y", "phi"])
    q = np.array([0.3, -0.4, 0.5, 0.2, -0.6, 0.7, 0.25])
    np.set_printoptions(precision=5, suppress=True, linewidth=120)
    for name, links in CASES.items():
        arms = varm.VirtualArms(chain, [varm.PointSpec.on_link(k, 0.5) for k in links], task)
        kin = varm.Kinematics(arms)
        kin.compute(q)
        # The virtual points hold still and the end-point moves 1 cm along x, its angle held; the
        # end-point's rows weigh twice as much (W, eq. 10).
        dx_desired = np.zeros(arms.rows)
        dx_desired[-3] = 0.01
        weights = np.ones(arms.rows)
        weights[-3:] = 2.0
        result = varm.Solver(arms).solve(kin.jacobian, weights, dx_desired)
        print(f"Fig. 3({name}): points on links {links} + the end-point, J {arms.rows} x {arms.dof}")
        print(f"  case {result.ik_case.name}, rank {result.rank}")
        print(f"  step dq = {result.dq}")
        print(f"  |dX - dX*| = {np.linalg.norm(result.dx - dx_desired):.3e} (m, rad): "
              + ("reached" if np.allclose(result.dx, dx_desired, atol=1e-12) else "the weighted least-squares best"))


if __name__ == "__main__":
    main()
