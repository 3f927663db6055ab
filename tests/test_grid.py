"""OccupancyGrid: world <-> cell, free space, distance field, sampling, ray casting in metres."""

import numpy as np
import pytest

from hybridloc.cli.main import main as cli_main
from hybridloc.grid import OccupancyGrid, load_map


def test_world_cell_conversion_follows_origin():
    # 2 x 2 cells of 0.5 m, origin (-1, 2); row 0 at the bottom: top row occupied, free
    g = OccupancyGrid(np.array([[-1, -1], [100, 0]]), 0.5, (-1.0, 2.0, 0.0))
    # origin (-1, 2), 0.5 m cells: (x=-0.9, y=2.6) is cell (0, 1), the top-left pixel (value 0 = occupied)
    np.testing.assert_array_equal(g.world_to_cell([[-0.9, 2.6], [-0.1, 2.1], [-1.1, 2.0]]),
                                  [[0, 1], [1, 0], [-1, 0]])
    np.testing.assert_allclose(g.cell_to_world([[0, 1]]), [[-0.75, 2.75]])
    assert g.occupied_mask[1, 0] and g.free_mask[1, 1]
    np.testing.assert_array_equal(g.is_free([[-0.4, 2.6], [-0.9, 2.6], [50.0, 50.0]]), [True, False, False])



def test_is_free_kernel_matches_reference(rng, lab_map_path):
    """The numba is_free against its NumPy twin: random points on and off the map, cell borders, the map's
    edges, probabilities around free_thresh, NaN and inf; any leading shape."""
    g = load_map(lab_map_path)
    x0, y0, x1, y1 = g.bounds
    pts = np.column_stack([rng.uniform(x0 - 2, x1 + 2, 20000), rng.uniform(y0 - 2, y1 + 2, 20000)])
    edges = np.array([[x0, y0], [x1, y1], [x1 - 1e-9, y1 - 1e-9], [x0 - 1e-12, y0], [np.nan, y0], [x0, np.inf],
                      [-np.inf, -np.inf], [1e300, 1e300]])
    grid_pts = g.cell_to_world(np.argwhere(np.ones((g.height, g.width)))[:, ::-1]) - g.resolution / 2  # corners
    pts = np.vstack([pts, edges, grid_pts])
    with np.errstate(invalid="ignore"):  # the reference casts 1e300 cells to int64
        np.testing.assert_array_equal(g.is_free(pts), g.is_free_reference(pts))
    assert g.is_free(pts).any() and not g.is_free(pts).all()
    assert g.is_free(pts.reshape(-1, 4, 2)[:10]).shape == (10, 4)
    prob = OccupancyGrid(np.array([[19, 20, 21, -1, 0, 100]]), 1.0, (0.0, 0.0, 0.0), free_thresh=0.2)
    np.testing.assert_array_equal(prob.is_free([[0.5, 0.5], [1.5, 0.5], [2.5, 0.5], [3.5, 0.5], [4.5, 0.5],
                                                [5.5, 0.5]]), [True, True, False, False, True, False])


def test_distance_field_hand_values(grid5):
    d = grid5.distance_field()
    assert d[2, 2] == 0.0
    assert d[0, 0] == pytest.approx(np.sqrt(8.0))
    assert d[4, 2] == pytest.approx(2.0)
    assert grid5.distance_field() is d  # cached
    np.testing.assert_allclose(grid5.distance_at([[0.5, 2.5], [9.0, 9.0]]), [2.0, np.inf])


def test_sample_free_poses_lie_in_free_space(rng, lab_map_path):
    g = load_map(lab_map_path)
    p = g.sample_free_poses(5000, rng, clearance_m=0.3)
    assert p.shape == (5000, 3)
    assert g.is_free(p[:, :2]).all()
    assert (g.distance_at(p[:, :2]) >= 0.3 - g.resolution).all()
    assert np.all(p[:, 2] > -np.pi) and np.all(p[:, 2] <= np.pi)
    q = g.sample_free_poses(10, np.random.default_rng(3))
    np.testing.assert_array_equal(q, g.sample_free_poses(10, np.random.default_rng(3)))


def brute_force_ray(grid, origin, angle, max_range, step_cells=1 / 200):
    """March in tiny steps and stop at the first occupied cell (reference for the DDA kernel)."""
    step = step_cells * grid.resolution
    d = np.array([np.cos(angle), np.sin(angle)])
    occ = grid.occupied_mask
    n = int(max_range / step) + 1
    ts = np.arange(n) * step
    pts = origin[None, :] + ts[:, None] * d[None, :]
    cells = grid.world_to_cell(pts)
    inb = grid.in_bounds(cells)
    hit = np.zeros(n, dtype=bool)
    hit[inb] = occ[cells[inb, 1], cells[inb, 0]]
    if hit.any():
        return ts[np.argmax(hit)]
    return max_range


def test_raycast_matches_brute_force(rng, lab_map_path):
    g = load_map(lab_map_path)
    x0, y0, x1, y1 = g.bounds
    n = 400
    # origins anywhere in and around the map: inside free space, inside obstacles, and off the map
    origins = np.column_stack([rng.uniform(x0 - 2, x1 + 2, n), rng.uniform(y0 - 2, y1 + 2, n)])
    occ_cells = np.argwhere(g.occupied_mask)[rng.integers(0, int(g.occupied_mask.sum()), 50)]
    origins[:50] = g.cell_to_world(occ_cells[:, ::-1])  # rays from inside obstacles
    angles = rng.uniform(-np.pi, np.pi, n)
    angles[60:70] = [0, np.pi / 2, np.pi, -np.pi / 2, np.pi / 4, 0, np.pi, np.pi / 2, -np.pi / 2, 3 * np.pi / 4]
    got = g.raycast(origins, angles, 12.0)
    ref = np.array([brute_force_ray(g, o, a, 12.0) for o, a in zip(origins, angles)])
    assert np.all(np.abs(got - ref) <= g.resolution), np.max(np.abs(got - ref))
    assert np.all(got[:50] == 0.0)  # documented: a ray starting in an obstacle has range 0
    off = ~g.in_bounds(g.world_to_cell(origins))
    assert off.sum() > 50 and (got[off] < 12.0).any()  # rays from off the map can enter it and hit walls


def test_raycast_poses_matches_raycast(rng, lab_map_path):
    g = load_map(lab_map_path)
    poses = np.column_stack([g.sample_free_poses(20, rng)])
    beams = np.linspace(-np.pi, np.pi, 36, endpoint=False)
    fan = g.raycast_poses(poses, beams, 8.0)
    flat = g.raycast(np.repeat(poses[:, :2], 36, axis=0), (poses[:, 2:3] + beams[None]).ravel(), 8.0)
    np.testing.assert_allclose(fan.ravel(), flat)
    assert fan.max() <= 8.0 and fan.min() > 0


def test_raycast_leaving_the_map_returns_max_range():
    g = OccupancyGrid(np.zeros((10, 10), dtype=np.int16), 0.1)
    np.testing.assert_array_equal(g.raycast([[0.5, 0.5], [np.nan, 0.5]], [0.3, 0.0], 5.0), [5.0, 5.0])


def test_cli_map_info_json(capsys, lab_map_path):
    import json

    assert cli_main(["map", "info", str(lab_map_path), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert (info["width_cells"], info["height_cells"]) == (240, 160)
    assert info["width_m"] == pytest.approx(12.0) and info["height_m"] == pytest.approx(8.0)
    g = load_map(lab_map_path)
    assert info["free_area_m2"] == pytest.approx(g.free_mask.sum() * 0.0025)


def test_cli_map_show_writes_png(tmp_path, lab_map_path):
    out = tmp_path / "m.png"
    assert cli_main(["map", "show", str(lab_map_path), "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
