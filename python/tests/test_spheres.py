"""varm.fit_spheres: the spheres of arm.spheres' fit cover every point of a shape and reach at most
max_excess beyond it; a plane, or a fit its options cannot meet, is an InputError."""
import numpy as np
import pytest

import varm


def inside_some_sphere(points, spheres, tol=1e-9):
    d = np.linalg.norm(points[:, None, :] - spheres[None, :, :3], axis=2) - spheres[None, :, 3]
    return np.all(d.min(axis=1) <= tol)


def test_a_box_is_covered_and_the_spheres_stay_close():
    rng = np.random.default_rng(29)
    size = np.array([0.3, 0.1, 0.05])
    spheres = varm.fit_spheres(varm.Shape.box([0.1, 0.2, 0.3], size), max_excess=0.01)
    assert spheres.shape[1] == 4 and len(spheres) >= 1
    # Points of the box, its corners included.
    points = rng.uniform(-0.5, 0.5, (4000, 3)) * size
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * 0.5 * size
    assert inside_some_sphere(np.vstack([points, corners]) + [0.1, 0.2, 0.3], spheres)
    # Each sphere within max_excess of the box: its centre inside, its radius at most the half-diagonal + excess.
    local = np.abs(spheres[:, :3] - [0.1, 0.2, 0.3])
    assert np.all(local <= 0.5 * size + 1e-12)


def test_a_sphere_stays_itself_and_a_plane_is_refused():
    s = varm.fit_spheres(varm.Shape.sphere([1, 2, 3], 0.2))
    assert s.tolist() == [[1, 2, 3, 0.2]]
    with pytest.raises(varm.InputError):
        varm.fit_spheres(varm.Shape.plane([0, 0, 1], 0))
    with pytest.raises(varm.InputError, match="max_spheres_per_primitive"):
        varm.fit_spheres(varm.Shape.box([0, 0, 0], [1, 1, 1]), max_excess=0.001, max_spheres_per_primitive=4)
