"""hybridloc bench globalloc: the tiled building map, the simulated run, and a tiny end-to-end run."""

import math

import numpy as np

from hybridloc.bench import globalloc
from hybridloc.cli.main import build_parser
from hybridloc.geometry import relative
from hybridloc.sensors import LidarSpec


def test_tiled_map_covers_the_size_and_no_two_tiles_are_the_same():
    grid, (nx, ny) = globalloc.tiled_map("lab_small", (20.0, 10.0), seed=1)
    assert grid.size_m[0] >= 20.0 and grid.size_m[1] >= 10.0 and nx * ny >= 4
    th, tw = grid.height // ny, grid.width // nx
    assert (th * ny, tw * nx) == grid.data.shape
    tiles = [grid.data[j * th:(j + 1) * th, i * tw:(i + 1) * tw] for j in range(ny) for i in range(nx)]
    assert all(not np.array_equal(a, b) for k, a in enumerate(tiles) for b in tiles[k + 1:])
    assert grid.free_cell_index().size > 0.2 * grid.data.size
    again, _ = globalloc.tiled_map("lab_small", (20.0, 10.0), seed=1)
    np.testing.assert_array_equal(again.data, grid.data)


def test_simulated_run_stays_in_free_space():
    grid, _ = globalloc.tiled_map("lab_small", (20.0, 10.0), seed=0)
    lidar = LidarSpec(num_beams=360, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 360,
                      range_min_m=0.1, range_max_m=globalloc.RANGE_MAX_M)
    gt, odom, ranges = globalloc.simulate_run(grid, lidar, 60, np.random.default_rng(2))
    assert gt.shape == odom.shape == (60, 3) and ranges.shape == (60, 360) and ranges.dtype == np.float32
    assert grid.is_free(gt[:, :2]).all() and (grid.distance_at(gt[:, :2]) >= 0.3 - 1e-9).all()
    steps = np.hypot(*np.diff(gt[:, :2], axis=0).T)
    assert np.all((steps < 1e-9) | (np.abs(steps - globalloc.STEP_M) < 1e-9)) and (steps > 0).sum() > 20
    for k in (5, 30):  # odometry: the true step with 2 % / 0.01 rad noise
        d_true, d_odom = relative(gt[k], gt[k + 1]), relative(odom[k], odom[k + 1])
        assert abs(d_odom[0] - d_true[0]) <= 0.1 * globalloc.STEP_M and abs(d_odom[2] - d_true[2]) < 0.05
    assert 0.0 <= ranges.min() and ranges.max() <= globalloc.RANGE_MAX_M and (ranges < 11.9).mean() > 0.5


def test_tiny_run_prints_every_figure(capsys):
    args = build_parser().parse_args(["bench", "globalloc", "--map", "lab_small", "--size-m", "20", "10",
                                      "--particles", "3000", "1000", "--global-particles", "5000",
                                      "--global-steps", "15"])
    assert args.func is globalloc.run and args.func(args) == 0
    out = capsys.readouterr().out
    mb = {s: float(out.split(f"likelihood field {s:>7}: built in")[1].split("s,")[1].split("MB")[0])
          for s in ("float32", "uint16", "uint8")}
    assert mb["float32"] > 0
    assert abs(mb["uint16"] - mb["float32"] / 2) < 0.1 and abs(mb["uint8"] - mb["float32"] / 4) < 0.1
    for n in ("3,000", "1,000"):
        assert f"float32 N = {n:>9}: update" in out and f"uint16 N = {n:>9}: update" in out
    assert "filter state at N = 3,000: 0.2 MB" in out  # 3000 x (3 + 1 + 3) x 8 bytes
    assert "init_uniform of 5,000 particles" in out
    assert ("converged at step" in out) != ("did NOT converge within 15 steps" in out)
