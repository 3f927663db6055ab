"""hybridloc bench search: one scan's place on the whole lab map, printed as shares of the scans searched."""

import math
import re

import numpy as np

from hybridloc.cli.main import main as cli_main
from hybridloc.formats import SequenceWriter
from hybridloc.formats.sequence import write_dataset_split
from hybridloc.geometry import compose
from hybridloc.grid import load_map
from hybridloc.sensors import LidarSpec

LIDAR = LidarSpec(num_beams=180, angle_min_rad=-math.pi / 2, angle_increment_rad=math.pi / 180, range_max_m=10.0)


def _dataset(root, map_path, frames=30):
    """One test sequence in the lab: ray-cast 180-degree scans (1 cm noise) along an arc from (1, 1, 0)."""
    grid = load_map(map_path)
    poses = [np.array([1.0, 1.0, 0.0])]
    for _ in range(frames - 1):
        poses.append(compose(poses[-1], np.array([0.15, 0.0, 0.04])))
    gt = np.array(poses)
    assert grid.is_free(gt[:, :2]).all()
    ranges = grid.raycast_poses(gt, LIDAR.angles, LIDAR.range_max_m)
    ranges += np.random.default_rng(0).normal(0.0, 0.01, ranges.shape)
    with SequenceWriter(root / "s0", LIDAR, None, map_path) as w:
        for k in range(frames):
            w.append(k / 8.0, ranges[k].astype(np.float32), gt[k], gt=gt[k])
    write_dataset_split(root, test=["s0"])
    return root


def test_bench_search_finds_the_lab_scans_and_prints_the_shares(tmp_path, capsys, lab_map_path):
    data = _dataset(tmp_path / "lab", lab_map_path)
    assert cli_main(["bench", "search", "--data", str(data), "--scans", "8", "--seed", "0"]) == 0
    out = capsys.readouterr().out
    assert re.search(r"s0: 8 scans, \d+ lattice positions x 72 headings \(0.2 m\)", out)
    best = float(re.search(r"the best place: ([0-9.]+)", out).group(1))
    among = float(re.search(r"among the 5 places: ([0-9.]+)", out).group(1))
    assert among >= best >= 0.75, out  # ray-cast scans in a map without look-alikes
    assert re.search(r"named by the scan \(best beats the runner-up by 0.3 per beam\): [0-9.]+", out)


def test_bench_search_refuses_no_scans(tmp_path, capsys, lab_map_path):
    data = _dataset(tmp_path / "lab", lab_map_path, frames=3)
    assert cli_main(["bench", "search", "--data", str(data), "--scans", "0"]) != 0
    assert "--scans must be >= 1, got 0" in capsys.readouterr().err
