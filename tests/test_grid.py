from pathlib import Path

import numpy as np
import pytest
import yaml

from hybridloc.cli.main import main as cli_main
from hybridloc.errors import MapError
from hybridloc.grid import OccupancyGrid, load_map


def write_pgm(path: Path, pixels: np.ndarray) -> None:
    """Binary PGM (P5) written by hand, no library involved."""
    h, w = pixels.shape
    path.write_bytes(f"P5\n{w} {h}\n255\n".encode() + np.asarray(pixels, dtype=np.uint8).tobytes())


def write_yaml(path: Path, **fields) -> None:
    base = {"image": "m.pgm", "resolution": 0.5, "origin": [-1.0, 2.0, 0.0], "negate": 0,
            "occupied_thresh": 0.65, "free_thresh": 0.196}
    base.update(fields)
    path.write_text(yaml.safe_dump({k: v for k, v in base.items() if v is not None}))


PIX = np.array([[0, 255], [128, 200]], dtype=np.uint8)  # image row 0 = top of the map


@pytest.mark.parametrize(
    "fields, expected_top, expected_bottom",
    [
        # trinary: occ = (255 - p) / 255 -> 0: 1.0 occ, 255: 0.0 free, 128: 0.498 unknown, 200: 0.216 unknown
        ({}, [100, 0], [-1, -1]),
        # negate: p -> 255 - p first: 0 -> free, 255 -> occupied, 128 -> 0.502 unknown, 200 -> 0.784 occupied
        ({"negate": 1}, [0, 100], [-1, 100]),
        # scale: in between -> 1 + 98 (occ - 0.196) / (0.65 - 0.196): 128 -> 66.2 -> 66, 200 -> 5.25 -> 5
        ({"mode": "scale"}, [100, 0], [66, 5]),
        # raw: the pixel itself, > 100 unknown
        ({"mode": "raw"}, [0, -1], [-1, -1]),
    ],
)
def test_hand_written_map_reads_expected_cells(tmp_path, fields, expected_top, expected_bottom):
    write_pgm(tmp_path / "m.pgm", PIX)
    write_yaml(tmp_path / "m.yaml", **fields)
    g = load_map(tmp_path / "m.yaml")
    # data[iy, ix] with iy = 0 at the bottom: the image's last row
    np.testing.assert_array_equal(g.data[1], expected_top)
    np.testing.assert_array_equal(g.data[0], expected_bottom)
    assert g.resolution == 0.5 and g.origin == (-1.0, 2.0, 0.0)


def test_world_cell_conversion_follows_origin(tmp_path):
    write_pgm(tmp_path / "m.pgm", PIX)
    write_yaml(tmp_path / "m.yaml")
    g = load_map(tmp_path / "m.yaml")
    # origin (-1, 2), 0.5 m cells: (x=-0.9, y=2.6) is cell (0, 1), the top-left pixel (value 0 = occupied)
    np.testing.assert_array_equal(g.world_to_cell([[-0.9, 2.6], [-0.1, 2.1], [-1.1, 2.0]]),
                                  [[0, 1], [1, 0], [-1, 0]])
    np.testing.assert_allclose(g.cell_to_world([[0, 1]]), [[-0.75, 2.75]])
    assert g.occupied_mask[1, 0] and g.free_mask[1, 1]
    np.testing.assert_array_equal(g.is_free([[-0.4, 2.6], [-0.9, 2.6], [50.0, 50.0]]), [True, False, False])


@pytest.mark.parametrize("mode", ["trinary", "scale"])
def test_round_trip_identical(tmp_path, rng, mode):
    choices = [-1, 0, 100] if mode == "trinary" else [0, 100, 3, 17, 50, 66, 97]
    data = rng.choice(choices, size=(37, 53)).astype(np.int16)
    g = OccupancyGrid(data, 0.05, (-3.25, 4.5, 0.0), negate=0, occupied_thresh=0.7, free_thresh=0.2, mode=mode)
    g.save(tmp_path / "rt.yaml")
    h = load_map(tmp_path / "rt.yaml")
    np.testing.assert_array_equal(h.data, g.data)
    for f in ("resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"):
        assert getattr(h, f) == getattr(g, f), f
    assert yaml.safe_load((tmp_path / "rt.yaml").read_text())["image"] == "rt.pgm"


def test_round_trip_png_and_negate(tmp_path, rng):
    data = rng.choice([-1, 0, 100], size=(20, 30)).astype(np.int16)
    g = OccupancyGrid(data, 0.1, (0.0, 0.0, 0.0), negate=1)
    g.save(tmp_path / "n.yaml", image_name="n.png")
    h = load_map(tmp_path / "n.yaml")
    np.testing.assert_array_equal(h.data, data)
    assert h.negate == 1


def test_saved_trinary_uses_map_saver_pixels(tmp_path):
    g = OccupancyGrid(np.array([[0, 100, -1]], dtype=np.int16), 0.05)
    np.testing.assert_array_equal(g.to_image(), [[254, 0, 205]])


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


def test_rotated_origin_refused(tmp_path):
    write_pgm(tmp_path / "m.pgm", PIX)
    write_yaml(tmp_path / "m.yaml", origin=[0.0, 0.0, 0.5])
    with pytest.raises(MapError, match="yaw"):
        load_map(tmp_path / "m.yaml")


MALFORMED = {
    "malformed_yaml": ("image: [unclosed\n", None, "malformed YAML"),
    "missing_image": (None, {"image": "nope.pgm"}, "does not exist"),
    "unknown_mode": (None, {"mode": "fancy"}, "'mode'"),
    "zero_resolution": (None, {"resolution": 0}, "'resolution'"),
    "negative_resolution": (None, {"resolution": -0.05}, "'resolution'"),
    "thresholds_out_of_order": (None, {"occupied_thresh": 0.1, "free_thresh": 0.5}, "out of order"),
    "image_not_readable": (None, {"image": "garbage.pgm"}, "not a readable greyscale image"),
    "missing_resolution": (None, {"resolution": None}, "'resolution'"),
}


@pytest.mark.parametrize("case", sorted(MALFORMED))
def test_malformed_maps_give_one_clear_line(tmp_path, capsys, case):
    text, fields, needle = MALFORMED[case]
    write_pgm(tmp_path / "m.pgm", PIX)
    (tmp_path / "garbage.pgm").write_bytes(b"this is not an image at all")
    y = tmp_path / "m.yaml"
    if text is not None:
        y.write_text(text)
    else:
        write_yaml(y, **fields)
    with pytest.raises(MapError, match=needle):
        load_map(y)
    assert cli_main(["map", "info", str(y)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(y.name) in err[0] and needle.strip("'") in err[0]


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
