"""The one grid walk and the ray-casting kernels, held to their NumPy references (cell units)."""

import math

import numpy as np
import pytest

from hybridloc import raycast
from hybridloc.grid import load_map

AXIS_ANGLES = [0.0, np.pi / 2, np.pi, -np.pi, -np.pi / 2, np.pi / 4, -3 * np.pi / 4]


def assert_walks_equal(x, y, dx, dy, t0, t_max):
    got = raycast.walk_cells(x, y, dx, dy, t0, t_max)
    ref = raycast.walk_reference(x, y, dx, dy, t0, t_max)
    for name, g, r in zip(("t", "ix", "iy", "side"), got, ref):
        assert g.shape == r.shape and g.tobytes() == r.tobytes(), (name, x, y, dx, dy, t0, t_max)
    return got


def test_walk_hand_example_along_x():
    t, ix, iy, side = assert_walks_equal(0.5, 0.25, 1.0, 0.0, 0.0, 3.0)
    np.testing.assert_array_equal(t, [0.0, 0.5, 1.5, 2.5])
    np.testing.assert_array_equal(ix, [0, 1, 2, 3])
    np.testing.assert_array_equal(iy, [0, 0, 0, 0])
    np.testing.assert_array_equal(side, [-1, 0, 0, 0])


def test_walk_corner_steps_in_y_first():
    d = math.sqrt(0.5)
    t, ix, iy, side = assert_walks_equal(0.5, 0.5, d, d, 0.0, 2.0)
    # both boundaries at t = 0.5 / d: y first, then x at the same distance
    assert t[1] == t[2] == 0.5 / d
    np.testing.assert_array_equal(np.column_stack([ix, iy])[:3], [[0, 0], [0, 1], [1, 1]])
    np.testing.assert_array_equal(side[1:3], [1, 0])


@pytest.mark.parametrize("angle", AXIS_ANGLES)
def test_walk_axis_aligned_and_pi(angle):
    dx, dy = math.cos(angle), math.sin(angle)
    t, ix, iy, _ = assert_walks_equal(3.3, -2.7, dx, dy, 0.0, 20.0)
    step = np.abs(np.diff(ix)) + np.abs(np.diff(iy))
    assert np.all(step == 1)  # one cell at a time, never diagonally
    if abs(dy) <= raycast.ZERO_DIR:  # |sin(+-pi)| = 1.2e-16: the ray never leaves its row
        assert np.all(iy == iy[0]) and len(t) == 21


def test_walk_zero_length_is_the_start_cell():
    t, ix, iy, side = assert_walks_equal(-4.5, 7.25, 0.6, 0.8, 0.0, 0.0)
    np.testing.assert_array_equal(np.column_stack([t, ix, iy, side]), [[0.0, -5, 7, -1]])


def test_walk_shorter_than_its_start_distance_is_the_start_cell():
    t, ix, iy, _ = assert_walks_equal(0.5, 0.5, 1.0, 0.0, 3.0, -10.0)
    np.testing.assert_array_equal(np.column_stack([t, ix, iy]), [[3.0, 0, 0]])


def test_walk_on_a_cell_boundary_going_down():
    t, ix, _, _ = assert_walks_equal(2.0, 0.5, -1.0, 0.0, 0.0, 2.0)
    np.testing.assert_array_equal(t, [0.0, 0.0, 1.0, 2.0])  # x = 2 is cell 2; the walk leaves it at t = 0
    np.testing.assert_array_equal(ix, [2, 1, 0, -1])


def test_walk_kernel_equals_reference_on_random_rays(rng):
    n = 3000
    xy = rng.uniform(-60, 60, (n, 2))
    xy[: n // 4] = np.round(xy[: n // 4])  # on cell corners
    angles = rng.uniform(-np.pi, np.pi, n)
    angles[: n // 5] = rng.choice(AXIS_ANGLES, n // 5)
    t0 = np.where(rng.random(n) < 0.5, 0.0, rng.uniform(0, 3, n))
    t_max = rng.uniform(0, 80, n)
    for (x, y), a, s, m in zip(xy, angles, t0, t_max):
        t, ix, iy, side = assert_walks_equal(x, y, math.cos(a), math.sin(a), s, m)
        # independent check: every crossing lies on the boundary of the cell it enters
        px, py = x + math.cos(a) * (t[1:] - s), y + math.sin(a) * (t[1:] - s)
        bx = np.where(math.cos(a) > 0, ix[1:], ix[1:] + 1)
        by = np.where(math.sin(a) > 0, iy[1:], iy[1:] + 1)
        err = np.where(side[1:] == 0, np.abs(px - bx), np.abs(py - by))
        assert np.all(err < 1e-8), err.max()
        assert np.all(np.diff(t) >= 0) and (len(t) == 1 or t[-1] <= m)


@pytest.fixture
def lab(lab_map_path):
    return load_map(lab_map_path)


def random_rays(rng, g, n):
    """Cell-unit starts in, around and on the edge of the map, angles with axis-aligned and +-pi cases."""
    W, H = g.width, g.height
    cells = np.column_stack([rng.uniform(-40, W + 40, n), rng.uniform(-40, H + 40, n)])
    k = n // 8
    cells[:k, 0] = rng.choice([0.0, float(W)], k)  # on the left / right edge
    cells[k:2 * k, 1] = rng.choice([0.0, float(H)], k)
    cells[2 * k:3 * k] = rng.integers(0, [W + 1, H + 1], (k, 2))  # cell corners
    occ = np.argwhere(g.occupied_mask)[rng.integers(0, int(g.occupied_mask.sum()), k)]
    cells[3 * k:4 * k] = occ[:, ::-1] + 0.5  # inside obstacles
    angles = rng.uniform(-np.pi, np.pi, n)
    angles[4 * k:5 * k] = rng.choice(AXIS_ANGLES, k)
    cells[-3:] = [[np.nan, 5.0], [5.0, np.inf], [5.0, 5.0]]
    angles[-1] = np.nan
    return np.ascontiguousarray(cells), angles


@pytest.mark.parametrize("t_max", [0.0, 7.5, 240.0, 5000.0])
def test_cast_rays_kernels_equal_reference(rng, lab, t_max):
    cells, angles = random_rays(rng, lab, 4000)
    ref = raycast.cast_rays_reference(cells, angles, t_max, lab.occupied_u8)
    for fn in (raycast.cast_rays_serial, raycast.cast_rays_parallel):
        got = fn(cells, angles, t_max, lab.occupied_u8)
        assert got.tobytes() == ref.tobytes(), np.nonzero(got != ref)[0][:5]
    assert np.all(ref[3 * 500:4 * 500] == 0.0)  # starts inside obstacles
    assert np.all(ref[-3:] == t_max)  # non-finite input


def test_cast_fans_kernels_equal_reference(rng, lab):
    cells, theta = random_rays(rng, lab, 300)
    beams = np.linspace(-np.pi, np.pi, 37)
    ref = raycast.cast_fans_reference(cells, theta, beams, 200.0, lab.occupied_u8)
    for fn in (raycast.cast_fans_serial, raycast.cast_fans_parallel):
        assert fn(cells, theta, beams, 200.0, lab.occupied_u8).tobytes() == ref.tobytes()


def test_serial_parallel_switch_gives_the_same_ranges(rng, lab):
    cells, angles = random_rays(rng, lab, raycast.PARALLEL_MIN_RAYS + 10)
    np.testing.assert_array_equal(raycast.cast_rays(cells, angles, 240.0, lab.occupied_u8),
                                  raycast.cast_rays_serial(cells, angles, 240.0, lab.occupied_u8))


def test_ray_from_off_the_map_enters_it_and_one_missing_it_returns_t_max():
    occ = np.zeros((5, 5), np.uint8)
    occ[2, 2] = 1
    cells = np.array([[-3.0, 2.5], [-3.0, 10.0], [2.5, -4.0], [7.0, 7.0]])
    angles = np.array([0.0, 0.0, np.pi / 2, -3 * np.pi / 4])
    got = raycast.cast_rays(cells, angles, 20.0, occ)
    np.testing.assert_allclose(got, [5.0, 20.0, 6.0, math.hypot(4.0, 4.0)], atol=1e-8)
    np.testing.assert_array_equal(got, raycast.cast_rays_reference(cells, angles, 20.0, occ))


def test_empty_input():
    occ = np.zeros((3, 3), np.uint8)
    assert raycast.cast_rays(np.zeros((0, 2)), np.zeros(0), 5.0, occ).shape == (0,)
    assert raycast.cast_rays_reference(np.zeros((0, 2)), np.zeros(0), 5.0, occ).shape == (0,)
    assert raycast.cast_fans(np.zeros((2, 2)), np.zeros(2), np.zeros(0), 5.0, occ).shape == (2, 0)
