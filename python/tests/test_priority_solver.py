"""PrioritySolver: strict levels against numpy's recursive pseudo-inverse step, hard bounds, one level = Solver."""
import numpy as np
import pytest

import varm
from support import ROOT


def pinv(A):
    """numpy's SVD pseudo-inverse with the solver's thresholds: 1e-9 relative and 1e-9 absolute (a level
    whose rows the levels above already span has A = J_k N of rounding noise only, rank 0)."""
    U, s, Vt = np.linalg.svd(A, full_matrices=False)
    keep = s > max(1e-9 * (s[0] if s.size else 0.0), 1e-9)
    return (Vt[keep].T / s[keep]) @ U[:, keep].T


def reference(J, dx, levels):
    """The recursive prioritised step (unit weights) by SVD."""
    m = J.shape[1]
    dq, N = np.zeros(m), np.eye(m)
    for level in sorted(set(levels)):
        rows = [i for i, l in enumerate(levels) if l == level]
        A = J[rows] @ N
        dq = dq + pinv(A) @ (dx[rows] - J[rows] @ dq)
        N = N - pinv(A) @ A
    return dq


@pytest.mark.parametrize("seed", range(20))
def test_levels_are_the_recursive_prioritised_step(seed):
    rng = np.random.default_rng(seed)
    m, r = 7, 9
    J = rng.normal(size=(r, m))
    dx = rng.uniform(-1, 1, r)
    levels = list(rng.integers(1, 4, r))
    s = varm.PrioritySolver(m, levels)
    res = s.solve(J, np.ones(r), dx)
    np.testing.assert_allclose(res.dq, reference(J, dx, levels), atol=1e-9)
    np.testing.assert_allclose(res.dx, J @ res.dq, atol=1e-12)
    assert [l.level for l in res.levels if not l.null_space_vector] == sorted(set(levels))


def test_one_level_is_the_solver_bit_for_bit():
    rng = np.random.default_rng(1)
    J = rng.normal(size=(3, 6))
    w, dx, u = rng.uniform(0.5, 2, 3), rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 6)
    a = varm.Solver(3, 6).solve(J, w, dx, u)
    b = varm.PrioritySolver(6, [1, 1, 1]).solve(J, w, dx, u)
    assert np.array_equal(a.dq, b.dq) and np.array_equal(a.dx, b.dx)
    assert a.rank == b.rank and a.ik_case == b.ik_case


@pytest.mark.parametrize("mode", [varm.LimitMode.Hard, varm.LimitMode.Hold, varm.LimitMode.Clamp])
def test_bounds_hold(mode):
    rng = np.random.default_rng(2)
    reached = 0
    for _ in range(200):
        J = rng.normal(size=(4, 6))
        lower, upper = -rng.uniform(0, 0.3, 6), rng.uniform(0, 0.3, 6)
        s = varm.PrioritySolver(6, [1, 1, 2, 2], varm.SolverOptions(limits=mode))
        res = s.solve(J, np.ones(4), rng.uniform(-1, 1, 4), lower=lower, upper=upper)
        assert np.all(res.dq >= lower) and np.all(res.dq <= upper)
        reached += bool(np.any(res.saturated != 0))
    assert reached > 50  # the bounds were reached


def test_step_bounds_from_the_chain_limits():
    chain = varm.Chain.from_urdf(str(ROOT / "robots" / "panda.urdf"), "panda_link0", "panda_hand_tcp")
    q = np.zeros(7)
    lower, upper = varm.step_bounds(chain, q)
    assert np.all(lower <= 0) and np.all(upper >= 0)
    assert np.all(np.isfinite(lower)) and np.all(np.isfinite(upper))
    slow_lower, slow_upper = varm.step_bounds(chain, q, 0.001)
    assert np.all(slow_upper <= upper) and np.all(slow_upper < 0.01)  # Panda joints: at most 2.61 rad/s


def test_bad_arguments_are_value_errors():
    with pytest.raises(ValueError, match="levels"):
        varm.PrioritySolver(3, [1, 0])
    s = varm.PrioritySolver(3, [1, 1])
    with pytest.raises(ValueError):
        s.solve(np.ones((2, 2)), np.ones(2), np.ones(2))
    with pytest.raises(ValueError, match="bounds"):
        s.solve(np.eye(2, 3), np.ones(2), np.ones(2), lower=np.ones(3))


@pytest.mark.parametrize("field, value", [("rank_tolerance", -1.0), ("rank_tolerance", 2.0),
                                          ("absolute_tolerance", -1.0), ("max_step_norm", 0.0)])
def test_solver_options_out_of_range_are_refused(field, value):
    # The C++ solvers only assert these ranges; the bindings check them as the file readers do.
    o = varm.SolverOptions()
    setattr(o, field, value)
    with pytest.raises(varm.InputError, match="solver." + field):
        varm.PrioritySolver(3, [1, 1], o)
    with pytest.raises(varm.InputError, match="solver." + field):
        varm.Solver(2, 3, o)
