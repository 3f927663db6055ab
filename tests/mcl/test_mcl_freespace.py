"""Free space on big maps: the grid's cached free-cell index behind init_uniform and uniform injection.

The index replaces a scan of the whole grid per call (np.nonzero of the free mask) with a lookup built
once per map and clearance; the draws are the same, draw for draw, as the old full-scan sampler.
"""

import math

import numpy as np
import pytest
from scipy.stats import chi2

from hybridloc.errors import MapError
from hybridloc.geometry import wrap_angle
from hybridloc.grid import OccupancyGrid, load_map
from hybridloc.mcl import AugmentedParams, MCLParams, MonteCarloLocalizer
from hybridloc.mcl.initialization import clip_wrap, uniform_free_poses


def full_scan_sample(grid, n, rng, clearance_m=0.0):
    """The sampler before the index (a copy of the old OccupancyGrid.sample_free_poses, with the drawn cells in
    row-major order as the sampler gives them since): reference."""
    mask = grid.free_mask
    if clearance_m > 0:
        mask = mask & (grid.distance_field() >= clearance_m)
    iy, ix = np.nonzero(mask)
    k = np.sort(rng.integers(0, ix.size, size=int(n)))
    xy = np.stack([ix[k], iy[k]], axis=-1) + rng.random((int(n), 2))
    xy = xy * grid.resolution + np.asarray(grid.origin[:2])
    theta = np.pi - rng.random(int(n)) * 2.0 * np.pi
    return np.column_stack([xy, theta])


def tiny_grid():
    """4 x 3 cells at 0.5 m, origin (1, -1): values 0 and 10 are free (<= 19.6), -1 / 50 unknown, 100 occupied."""
    d = np.array([[0, 100, 10, -1],
                  [50, 0, 0, 100],
                  [0, -1, 100, 19]], dtype=np.int16)
    return OccupancyGrid(d, 0.5, (1.0, -1.0, 0.0), source="tiny.yaml")


def test_index_lists_the_free_cells_row_major():
    g = tiny_grid()
    idx = g.free_cell_index()
    # free cells (iy, ix): (0,0) (0,2) (1,1) (1,2) (2,0) (2,3) -> iy * 4 + ix
    np.testing.assert_array_equal(idx, [0, 2, 5, 6, 8, 11])
    assert idx.dtype == np.int32 and not idx.flags.writeable
    assert g.free_cell_index() is idx  # built once
    # clearance: every free cell but one has an occupied cell 1 cell (0.5 m) away; (iy=2, ix=0) is 2 cells
    # (1.0 m) from the occupied (2, 2)
    np.testing.assert_array_equal(g.free_cell_index(0.7), [8])
    np.testing.assert_array_equal(g.free_cell_index(0.5), idx)
    assert g.free_cell_index(5.0).size == 0


@pytest.mark.parametrize("clearance_m", [0.0, 0.3])
def test_same_draws_as_the_full_scan_sampler(lab_map_path, clearance_m):
    g = load_map(lab_map_path)
    for seed in (0, 1, 2):
        new = g.sample_free_poses(777, np.random.default_rng(seed), clearance_m)
        old = full_scan_sample(g, 777, np.random.default_rng(seed), clearance_m)
        np.testing.assert_array_equal(new, old)


def test_init_uniform_same_particles_as_before(lab_map_path):
    g = load_map(lab_map_path)
    loc = MonteCarloLocalizer(g, MCLParams(n_particles=1000), np.random.default_rng(9))
    loc.init_uniform()
    old = full_scan_sample(g, 1000, np.random.default_rng(9), MCLParams().init_clearance_m)
    old[:, 2] = wrap_angle(old[:, 2])  # as the localizer's _set does to any set
    np.testing.assert_array_equal(loc.poses, old)


def test_uniform_over_the_free_cells_chi_square():
    g = tiny_grid()
    n = 60_000
    p = g.sample_free_poses(n, np.random.default_rng(4))
    assert g.is_free(p[:, :2]).all()
    cells = g.world_to_cell(p[:, :2])
    counts = np.bincount(cells[:, 1] * g.width + cells[:, 0], minlength=g.data.size)
    free = g.free_cell_index()
    assert counts.sum() == counts[free].sum() == n  # nothing outside the six free cells
    expected = n / free.size
    stat = float(((counts[free] - expected) ** 2 / expected).sum())
    assert stat < chi2.ppf(0.999, df=free.size - 1), (counts[free], stat)
    # within a cell the offset is uniform too: the mean offset is half a cell in x and y
    off = (p[:, :2] - np.asarray(g.origin[:2])) / g.resolution - cells
    np.testing.assert_allclose(off.mean(axis=0), [0.5, 0.5], atol=0.01)
    assert np.all(p[:, 2] > -math.pi) and np.all(p[:, 2] <= math.pi)


def test_no_per_call_scan_of_the_map(lab_map_path, monkeypatch):
    """Once the index is built, init_uniform, uniform injection and is_free never touch the full mask."""
    g = load_map(lab_map_path)
    g.free_cell_index(0.1)
    g.free_cell_index(0.0)
    monkeypatch.setattr(OccupancyGrid, "free_mask", property(lambda self: pytest.fail("full free mask built")))
    p = MCLParams(n_particles=500, augmented=AugmentedParams(enabled=True, clearance_m=0.1))
    loc = MonteCarloLocalizer(g, p, np.random.default_rng(0))
    loc.init_uniform()
    assert g.is_free(loc.poses[:, :2]).all()
    loc.augmented.log_w_slow, loc.augmented.log_w_fast = 0.0, -1.0  # injection probability 0.5 (capped)
    loc.resample()
    assert loc.estimate().flags.count("injected") == 1 and g.is_free(loc.poses[:, :2]).all()


def test_is_free_looks_up_only_the_given_points(lab_map_path):
    g = load_map(lab_map_path)
    rng = np.random.default_rng(3)
    x0, y0, x1, y1 = g.bounds
    pts = np.column_stack([rng.uniform(x0 - 1, x1 + 1, 3000), rng.uniform(y0 - 1, y1 + 1, 3000)])
    pts[:3] = [[np.nan, 1.0], [np.inf, 0.0], [x0, y0]]
    c = g.world_to_cell(pts)
    ok = g.in_bounds(c)
    want = np.zeros(len(pts), dtype=bool)
    want[ok] = g.free_mask[c[ok, 1], c[ok, 0]]
    np.testing.assert_array_equal(g.is_free(pts), want)
    assert want.any() and not want.all() and not g.is_free(pts[:2]).any()


def test_clearance_falls_back_to_any_free_cell():
    g = tiny_grid()
    p = uniform_free_poses(g, np.random.default_rng(0), 200, clearance_m=5.0)  # no cell is 5 m from walls
    assert g.is_free(p[:, :2]).all()


def test_map_without_free_cells_is_a_clear_error():
    g = OccupancyGrid(np.full((4, 6), 100, dtype=np.int16), 0.1, source="walls.yaml")
    loc = MonteCarloLocalizer(g, MCLParams(n_particles=10), np.random.default_rng(0))
    with pytest.raises(MapError, match=r"walls\.yaml \(6 x 4 cells\): no free cell"):
        loc.init_uniform()
    with pytest.raises(MapError, match="no free cells"):
        g.sample_free_poses(3, np.random.default_rng(0))


def test_clip_wrap_is_numpy_clip_and_wrap_angle_bit_for_bit(rng):
    """The propose step's one-pass clip and wrap gives the bits of np.clip and geometry.wrap_angle."""
    p = np.column_stack([rng.uniform(-5, 15, 5000), rng.uniform(-5, 15, 5000), rng.uniform(-20, 20, 5000)])
    p[:6, 2] = [math.pi, -math.pi, 0.0, 3 * math.pi, -3 * math.pi, 1e-300]
    lo, hi = np.array([0.0, 1.0]), np.array([10.0, 9.5])
    want = p.copy()
    want[:, :2] = np.clip(want[:, :2], lo, hi)
    want[:, 2] = wrap_angle(want[:, 2])
    clip_wrap(p, lo, hi)
    np.testing.assert_array_equal(p, want)
    assert p[0, 2] == math.pi and p[1, 2] == math.pi  # (-π, π]: -π maps to π
