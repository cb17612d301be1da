"""The classes against independent computations: finite differences, numpy's pseudo inverse, eq. (4), (12)-(16)."""
import gc

import numpy as np
import pytest

import varm
from support import DATA, ROOT

Q_FIG3 = np.array([0.3, -0.4, 0.5, 0.2, -0.6, 0.7, 0.25])


def fig3_arms(case):
    """The seven-link arm of Fig. 3 with task [x, y, phi]: (a) a point on link 4, (b) five points, on
    links 2 to 6, (c) a point on link 6."""
    links = {"a": [4], "b": [2, 3, 4, 5, 6], "c": [6]}[case]
    return varm.VirtualArms(varm.Chain.planar([0.3] * 7), [varm.PointSpec.on_link(k, 0.5) for k in links],
                            varm.Task(["x", "y", "phi"]))


def jacobian(arms, q):
    kin = varm.Kinematics(arms)
    kin.compute(q)
    return np.array(kin.jacobian)


def random_step(arms, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(-0.01, 0.01, arms.rows), rng.uniform(0.5, 5.0, arms.rows)


# (Fig. 3 case, IkCase, rank): (a) full row rank 6; (b) full column rank 7; (c) the point on link 6 fixes
# x, y, phi of links 1-6 (rank 3 from joints 1-6) and joint 7 adds one more: rank 4 of 6 rows.
FIG3 = [("a", varm.IkCase.Redundant, 6), ("b", varm.IkCase.OverConstrained, 7), ("c", varm.IkCase.Singular, 4)]


@pytest.mark.parametrize("case,ik_case,rank", FIG3, ids=[f[0] for f in FIG3])
def test_fig3_cases_have_the_papers_case_and_rank(case, ik_case, rank):
    arms = fig3_arms(case)
    dx, w = random_step(arms, 1)
    result = varm.Solver(arms).solve(jacobian(arms, Q_FIG3), w, dx)
    assert result.ik_case == ik_case and result.rank == rank
    assert np.linalg.matrix_rank(jacobian(arms, Q_FIG3)) == rank  # numpy agrees on the rank


@pytest.mark.parametrize("case", ["a", "b", "c"])
def test_step_is_the_minimum_norm_weighted_least_squares_solution(case):
    # Eq. (11)-(13) with u = 0: dq minimises |W^1/2 (dX* - J dq)|, and has the least norm among the minimisers.
    arms = fig3_arms(case)
    J = jacobian(arms, Q_FIG3)
    for seed in range(3):
        dx, w = random_step(arms, seed)
        result = varm.Solver(arms).solve(J, w, dx)
        s = np.sqrt(w)
        expected = np.linalg.pinv(s[:, None] * J, rcond=1e-9) @ (s * dx)
        assert np.allclose(result.dq, expected, rtol=0, atol=1e-12)
        assert result.step_scale == 1.0 and not result.clamped


def test_redundant_step_is_eq_15_and_reaches_the_desired_displacement():
    arms = fig3_arms("a")
    J = jacobian(arms, Q_FIG3)
    dx, w = random_step(arms, 4)
    result = varm.Solver(arms).solve(J, w, dx)
    assert np.allclose(result.dq, np.linalg.pinv(J) @ dx, rtol=0, atol=1e-12)  # the weights do not matter
    assert np.allclose(result.dx, dx, rtol=0, atol=1e-13)


def test_over_constrained_step_is_eq_16():
    arms = fig3_arms("b")
    J = jacobian(arms, Q_FIG3)
    dx, w = random_step(arms, 5)
    result = varm.Solver(arms).solve(J, w, dx)
    JtW = J.T * w
    assert np.allclose(result.dq, np.linalg.solve(JtW @ J, JtW @ dx), rtol=0, atol=1e-12)
    assert np.linalg.norm(result.dx - dx) > 1e-4  # no dq satisfies eq. (2) exactly here


@pytest.mark.parametrize("case", ["a", "b", "c"])
def test_resulting_displacement_is_j_times_the_step(case):
    arms = fig3_arms(case)
    J = jacobian(arms, Q_FIG3)
    dx, w = random_step(arms, 6)
    result = varm.Solver(arms).solve(J, w, dx)
    assert np.allclose(result.dx, J @ result.dq, rtol=0, atol=1e-15 * np.abs(J).sum() * np.abs(result.dq).max())


@pytest.mark.parametrize("case", ["a", "c"])
def test_the_three_decompositions_give_the_same_step(case):
    arms = fig3_arms(case)
    J = jacobian(arms, Q_FIG3)
    dx, w = random_step(arms, 7)
    steps = {}
    for d in (varm.RankDecomposition.ColumnPivotingQR, varm.RankDecomposition.FullPivotingLU,
              varm.RankDecomposition.Svd):
        solver = varm.Solver(arms, varm.SolverOptions(decomposition=d))
        assert solver.options.decomposition == d
        result = solver.solve(J, w, dx)
        steps[d] = result.dq
        # Eq. (5): J = Ja Jb of rank p.
        assert solver.ja.shape == (arms.rows, result.rank) and solver.jb.shape == (result.rank, arms.dof)
        assert np.allclose(solver.ja @ solver.jb, J, rtol=0, atol=1e-12)
    qr = steps[varm.RankDecomposition.ColumnPivotingQR]
    for dq in steps.values():
        assert np.max(np.abs(dq - qr)) < 1e-9


def test_null_space_vector_moves_the_joints_without_moving_the_points():
    # Eq. (12): dq(u) - dq(0) = (I - Jb+ Jb) u, with Jb = J in the redundant case.
    arms = fig3_arms("a")
    J = jacobian(arms, Q_FIG3)
    dx, w = random_step(arms, 8)
    u = np.linspace(-0.05, 0.05, arms.dof)
    solver = varm.Solver(arms)
    difference = solver.solve(J, w, dx, u).dq - solver.solve(J, w, dx).dq
    assert np.allclose(difference, (np.eye(arms.dof) - np.linalg.pinv(J) @ J) @ u, rtol=0, atol=1e-12)
    assert np.linalg.norm(difference) > 1e-6 and np.allclose(J @ difference, 0.0, rtol=0, atol=1e-12)
    # With link 4's point held, the end-point's x, y, phi pin joints 5-7: the null space moves joints 1-4 only.
    assert np.allclose(difference[4:], 0.0, rtol=0, atol=1e-14)


def test_max_step_norm_scales_the_step_down():
    arms = fig3_arms("a")
    J = jacobian(arms, Q_FIG3)
    dx, w = random_step(arms, 9)
    free = varm.Solver(arms).solve(J, w, dx)
    limit = 0.5 * np.linalg.norm(free.dq)
    clamped = varm.Solver(arms, varm.SolverOptions(max_step_norm=limit)).solve(J, w, dx)
    assert clamped.clamped and np.isclose(np.linalg.norm(clamped.dq), limit, rtol=1e-12)
    assert np.allclose(clamped.dq, clamped.step_scale * free.dq, rtol=0, atol=1e-15)


def test_in_place_solve_writes_the_same_step_into_the_given_arrays():
    arms = fig3_arms("c")
    kin = varm.Kinematics(arms)
    kin.compute(Q_FIG3)
    dx, w = random_step(arms, 10)
    solver = varm.Solver(arms)
    fresh = solver.solve(kin.jacobian, w, dx)
    dq_out, dx_out = np.full(arms.dof, np.nan), np.full(arms.rows, np.nan)
    rank = solver.solve_into(kin.jacobian, w, dx, dq_out, dx_out)
    assert np.array_equal(dq_out, fresh.dq) and np.array_equal(dx_out, fresh.dx)
    assert rank == fresh.rank == solver.last.rank and solver.last.ik_case == fresh.ik_case


# --- kinematics ---------------------------------------------------------------


def spatial_arms():
    return varm.load_scenario(ROOT / "scenarios" / "bench3d" / "panda-box-00.yaml").arms


def planar_arms():
    return varm.load_scenario(ROOT / "scenarios" / "fig6a.yaml").arms


@pytest.mark.parametrize("make_arms", [planar_arms, spatial_arms], ids=["fig6a", "panda"])
def test_jacobian_equals_central_differences_of_the_points(make_arms):
    arms = make_arms()
    l = arms.task_dim
    kin = varm.Kinematics(arms)
    rng = np.random.default_rng(11)
    h = 1e-6
    for _ in range(3):
        q = rng.uniform(-1.5, 1.5, arms.dof)
        kin.compute(q)
        J = np.array(kin.jacobian)
        assert J.shape == (arms.rows, arms.dof)
        numeric = np.empty_like(J)
        for j in range(arms.dof):
            e = np.zeros(arms.dof)
            e[j] = h
            kin.compute_positions(q + e)
            plus = np.array(kin.points[:l])
            kin.compute_positions(q - e)
            minus = np.array(kin.points[:l])
            numeric[:, j] = ((plus - minus) / (2 * h)).T.reshape(-1)  # point by point, l rows each
        assert np.max(np.abs(J - numeric)) < 1e-7


def test_phi_rows_count_the_joints_before_the_point():
    # The absolute angle of a point on link k is q1 + ... + qk: its row is k ones, then zeros.
    arms = fig3_arms("b")
    J = jacobian(arms, Q_FIG3)
    for i, link in enumerate([2, 3, 4, 5, 6, 7]):
        assert np.array_equal(J[3 * i + 2], (np.arange(1, 8) <= link).astype(float))


def test_kinematics_views_follow_compute_and_are_read_only():
    arms = planar_arms()
    kin = varm.Kinematics(arms)
    kin.compute(np.zeros(arms.dof))
    J, points, joints = kin.jacobian, kin.points, kin.joint_positions
    assert J.flags.f_contiguous and not J.flags.writeable and J.dtype == np.float64
    assert points.shape == (3, arms.num_points) and joints.shape == (3, arms.dof + 1)
    with pytest.raises(ValueError):
        points[0, 0] = 1.0
    before = np.array(points)
    q = np.full(arms.dof, 0.3)
    kin.compute(q)
    assert not np.array_equal(points, before)  # the same array, now at q
    copies = varm.kinematics(arms, q)
    assert np.array_equal(copies[0], points) and np.array_equal(copies[1], J)
    assert not np.shares_memory(copies[1], kin.jacobian)
    # The stretched-out planar arm (q = 0) lies along x, the end-point at the sum of the lengths.
    kin.compute(np.zeros(arms.dof))
    assert np.allclose(joints[1:], 0.0) and np.isclose(joints[0, -1], sum(l.length for l in arms.chain.links))
    assert np.array_equal(points[:, -1], joints[:, -1])
    # Integers and lists are converted; a view outlives the name of its Kinematics.
    kin.compute(list(range(arms.dof)))
    assert np.array_equal(points, varm.kinematics(arms, np.arange(arms.dof, dtype=np.float64))[0])
    view = kin.jacobian
    del kin, J, points, joints
    gc.collect()
    assert np.array_equal(view, varm.kinematics(arms, np.arange(arms.dof, dtype=np.float64))[1])


def test_joint_forces_are_eq_4():
    arms = spatial_arms()
    kin = varm.Kinematics(arms)
    kin.compute(np.linspace(-0.5, 0.5, arms.dof))
    F = np.random.default_rng(12).normal(size=arms.rows)
    assert np.allclose(kin.joint_forces(F), kin.jacobian.T @ F, rtol=0, atol=1e-12)


# --- the class API gives what varm.solve gives --------------------------------

CASES = {varm.IkCase.Redundant: "redundant", varm.IkCase.OverConstrained: "over-constrained",
         varm.IkCase.Exact: "exact", varm.IkCase.Singular: "singular"}
REQUESTS = [ROOT / "examples" / "fig3c.yaml"] + sorted(DATA.glob("*_request.yaml"))


@pytest.mark.parametrize("request_file", REQUESTS, ids=[p.stem for p in REQUESTS])
def test_kinematics_and_solver_give_exactly_what_solve_gives(request_file):
    expected = varm.solve(request_file)
    request = varm.load_solve_request(request_file)
    arms = request.arms
    kin = varm.Kinematics(arms)
    kin.compute(request.q)
    solver = varm.Solver(arms, request.solver)
    result = solver.solve(kin.jacobian, request.weights, request.dx, request.u)
    assert np.array_equal(kin.jacobian, expected["jacobian"])
    assert np.array_equal(result.dq, expected["dq"]) and np.array_equal(result.dx, expected["dx"])
    assert result.rank == expected["rank"] and CASES[result.ik_case] == expected["case"]
    assert result.clamped == expected["clamped"] and result.step_scale == expected["step_scale"]
    # The answer's points are task coordinates per point; their x, y (, z) are the kinematics' points.
    d = 2 if arms.chain.is_planar else 3
    assert np.array_equal(expected["points"][:, :d], kin.points[:d].T)
    if "tau" in expected:
        assert np.array_equal(kin.joint_forces(request.force), expected["tau"])
    dq, dx = np.empty(arms.dof), np.empty(arms.rows)
    assert solver.solve_into(kin.jacobian, request.weights, request.dx, dq, dx, request.u) == expected["rank"]
    assert np.array_equal(dq, expected["dq"]) and np.array_equal(dx, expected["dx"])


def test_the_panda_request_has_a_force_and_a_null_space_vector():
    request = varm.load_solve_request(DATA / "panda_force_request.yaml")
    assert request.force.size == request.arms.rows and np.any(request.u != 0)
    assert request.arms.chain.dof == 7 and not request.arms.chain.is_planar
