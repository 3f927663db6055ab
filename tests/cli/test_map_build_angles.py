"""``hybridloc map build`` on a version-2 sequence: scans whose start angle alternates draw one wall."""

import numpy as np

from hybridloc.cli.main import main
from hybridloc.formats.sequence import write_sequence
from hybridloc.grid import load_map


def test_alternating_start_angles_draw_the_same_wall(tmp_path):
    from hybridloc.sensors import LidarSpec

    # a robot at the origin; a wall at x = 15 m seen at 40..68 deg (grazing), start angle 40 or 42 deg:
    # read at the first scan's angles, the 42-deg scans would put the wall up to 1.6 m farther out
    lidar = LidarSpec(num_beams=8, angle_min_rad=np.deg2rad(40), angle_increment_rad=np.deg2rad(4.0),
                      range_min_m=0.1, range_max_m=80.0)
    a0 = np.deg2rad(np.where(np.arange(20) % 2 == 0, 40.0, 42.0))
    ang = a0[:, None] + np.deg2rad(4.0) * np.arange(8)[None, :]
    ranges = (15.0 / np.cos(ang)).astype(np.float32)
    gt = np.zeros((20, 3))
    seq = write_sequence(tmp_path / "s", lidar, None, None, np.arange(20.0), ranges, gt, gt, angle_min=a0)
    out = tmp_path / "m.yaml"
    assert main(["map", "build", "--sequence", str(seq), "--resolution", "0.05", "--max-usable-range", "60",
                 "--out", str(out)]) == 0
    g = load_map(out)
    occ = np.argwhere(g.occupied_mask)
    x = g.origin[0] + (occ[:, 1] + 0.5) * g.resolution
    assert occ.shape[0] == 16 and np.all(np.abs(x - 15.0) <= 0.05)  # 16 points on one wall, not two


def test_png_image_format_gives_the_same_cells(tmp_path):
    from hybridloc.sensors import LidarSpec

    lidar = LidarSpec(num_beams=8, angle_min_rad=-0.5, angle_increment_rad=0.1, range_min_m=0.1, range_max_m=20.0)
    ranges = np.full((5, 8), 4.0, np.float32)
    gt = np.column_stack([np.linspace(0, 1, 5), np.zeros(5), np.zeros(5)])
    seq = write_sequence(tmp_path / "s", lidar, None, None, np.arange(5.0), ranges, gt, gt)
    for fmt in ("pgm", "png"):
        assert main(["map", "build", "--sequence", str(seq), "--out", str(tmp_path / fmt / "m.yaml"),
                     "--image-format", fmt]) == 0
    assert (tmp_path / "png" / "m.png").is_file() and not (tmp_path / "png" / "m.pgm").exists()
    a, b = load_map(tmp_path / "pgm" / "m.yaml"), load_map(tmp_path / "png" / "m.yaml")
    assert a.occupied_mask.sum() > 0
    assert np.array_equal(a.occupied_mask, b.occupied_mask) and np.array_equal(a.free_mask, b.free_mask)
