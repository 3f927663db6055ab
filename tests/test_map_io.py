"""Map files in map_server format: hand-written images read to the expected cells, round trips, clear errors."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from hybridloc.cli.main import main as cli_main
from hybridloc.errors import MapError
from hybridloc.grid import OccupancyGrid, load_map
from hybridloc.map_io import cells_to_image, image_to_cells, value_lut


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


def test_value_lut_hand_values():
    lut = value_lut("trinary", 0, 0.65, 0.196)
    # occ = (255 - p) / 255: p = 0 -> 1.0 occupied; 89 -> 0.651 occupied; 90 -> 0.647 unknown; 205 unknown; 254 free
    assert [lut[p] for p in (0, 89, 90, 205, 254)] == [100, 100, -1, -1, 0]
    assert value_lut("raw", 1, 0.65, 0.196)[255 - 42] == 42  # negate first, then the pixel itself


def test_image_and_cells_round_trip_without_files(rng):
    data = rng.choice([-1, 0, 100], size=(7, 9)).astype(np.int16)
    img = cells_to_image(data, "trinary", 0, 0.65, 0.196)
    np.testing.assert_array_equal(img[-1], np.where(data[0] == 0, 254, np.where(data[0] == 100, 0, 205)))
    np.testing.assert_array_equal(image_to_cells(img, "trinary", 0, 0.65, 0.196), data)
    with pytest.raises(MapError, match="cannot be written"):
        cells_to_image(np.array([[50]], np.int16), "trinary", 0, 0.65, 0.196)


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
