"""ROS map_server map files: the YAML fields, and map image <-> cell values.

Reading follows ROS 1 map_server's ``image_loader``: the pixel value is the mean of the colour
channels (alpha ignored), ``negate: 1`` inverts it, ``occ = (255 - v) / 255``; trinary: occupied
if ``occ > occupied_thresh``, free if ``occ < free_thresh``, else unknown; scale: in between
becomes ``1 + 98 * (occ - free) / (occupied - free)``; raw: the value is the pixel itself
(0..100, anything else unknown). Writing picks, for every cell value, a pixel that reads back to
it (map_saver's 254 free / 0 occupied / 205 unknown where they do).

The image's first row is the top of the map (largest y); cell arrays here have row 0 at the
bottom, as :class:`hybridloc.grid.OccupancyGrid` stores them. This module works on arrays and
YAML fields only; :func:`hybridloc.grid.load_map` builds the grid from them.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import yaml

from hybridloc.errors import MapError

__all__ = ["MODES", "value_lut", "image_to_cells", "cells_to_image", "read_map_yaml", "read_map_image",
           "write_map"]

MODES = ("trinary", "scale", "raw")
_SAVER_PIXELS = {0: 254, 100: 0, -1: 205}  # map_saver's free / occupied / unknown pixels


def _cv2():
    import cv2  # local: keeps `import hybridloc.grid` light

    return cv2


def value_lut(mode: str, negate: int, occupied_thresh: float, free_thresh: float) -> np.ndarray:
    """(256,) int16: the cell value map_server gives each 8-bit pixel value."""
    v = np.arange(256, dtype=np.float64)
    if negate:
        v = 255.0 - v
    if mode == "raw":
        out = np.where(v <= 100, v, -1)
        return out.astype(np.int16)
    occ = (255.0 - v) / 255.0
    out = np.full(256, -1.0)
    out[occ > occupied_thresh] = 100
    out[occ < free_thresh] = 0
    if mode == "scale":
        mid = (occ <= occupied_thresh) & (occ >= free_thresh)
        out[mid] = 1 + 98 * (occ[mid] - free_thresh) / (occupied_thresh - free_thresh)
    return np.rint(out).astype(np.int16)


def image_to_cells(image, mode: str, negate: int, occupied_thresh: float, free_thresh: float) -> np.ndarray:
    """Grey image (H, W) uint8, first row at the top -> cell values (H, W) int16, row 0 at the bottom."""
    return value_lut(mode, negate, occupied_thresh, free_thresh)[np.asarray(image)[::-1]]


def cells_to_image(data, mode: str, negate: int, occupied_thresh: float, free_thresh: float,
                   where: str = "map") -> np.ndarray:
    """Cell values (H, W) int16 (row 0 at the bottom) -> (H, W) uint8 image that map_server reads back.

    Raises MapError (naming ``where``) for a value the mode and thresholds cannot express.
    """
    lut = value_lut(mode, negate, occupied_thresh, free_thresh)
    values = np.unique(data)
    pix_for = {}
    for v in values.tolist():
        hits = np.nonzero(lut == v)[0]
        if hits.size == 0:
            raise MapError(f"{where}: cell value {v} cannot be written in mode {mode!r} "
                           f"with thresholds ({free_thresh}, {occupied_thresh})")
        pref = _SAVER_PIXELS.get(v)
        if negate and pref is not None:
            pref = 255 - pref
        pix_for[v] = pref if pref is not None and lut[pref] == v else int(hits[len(hits) // 2])
    table = np.zeros(values.max() - values.min() + 1, dtype=np.uint8)
    for v, p in pix_for.items():
        table[v - values.min()] = p
    img = table[data - values.min()]
    return np.ascontiguousarray(img[::-1])


def read_map_yaml(yaml_path) -> dict:
    """The fields of a map YAML with map_server's defaults filled in (mode, thresholds, negate).

    Checks that the file parses to a mapping with 'image', 'resolution' and 'origin', that 'image'
    is a file name and 'mode' one of MODES; the numbers are checked by OccupancyGrid. Raises
    MapError naming the file and field.
    """
    yaml_path = Path(yaml_path)
    if not yaml_path.is_file():
        raise MapError(f"{yaml_path}: map YAML file not found")
    try:
        meta = yaml.safe_load(yaml_path.read_text())
    except (yaml.YAMLError, UnicodeDecodeError) as e:
        first = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise MapError(f"{yaml_path}: malformed YAML ({first})") from None
    if not isinstance(meta, dict):
        raise MapError(f"{yaml_path}: expected a YAML mapping with 'image', 'resolution', 'origin'")
    for key in ("image", "resolution", "origin"):
        if key not in meta:
            raise MapError(f"{yaml_path}: missing field '{key}'")
    if not isinstance(meta["image"], str) or not meta["image"]:
        raise MapError(f"{yaml_path}: field 'image' must be a file name, got {meta['image']!r}")
    mode = meta.get("mode", "trinary")
    if mode not in MODES:
        raise MapError(f"{yaml_path}: field 'mode' must be one of {MODES}, got {mode!r}")
    return {**meta, "mode": mode, "occupied_thresh": meta.get("occupied_thresh", 0.65),
            "free_thresh": meta.get("free_thresh", 0.196), "negate": meta.get("negate", 0)}


def read_map_image(yaml_path, image: str) -> np.ndarray:
    """The (H, W) uint8 grey image named by field 'image' of ``yaml_path`` (relative to its folder)."""
    yaml_path = Path(yaml_path)
    img_path = Path(image)
    if not img_path.is_absolute():
        img_path = yaml_path.parent / img_path
    if not img_path.is_file():
        raise MapError(f"{yaml_path}: field 'image' names {img_path}, which does not exist")
    cv2 = _cv2()
    raw = cv2.imread(os.fspath(img_path), cv2.IMREAD_UNCHANGED)
    if raw is None:
        raise MapError(f"{img_path}: not a readable greyscale image (field 'image' of {yaml_path})")
    if raw.dtype != np.uint8:
        raise MapError(f"{img_path}: expected an 8-bit image, got {raw.dtype}")
    if raw.ndim == 3:
        ch = raw.shape[2]
        raw = raw[..., : (3 if ch >= 3 else 1)].astype(np.float64).mean(axis=2)
        raw = np.rint(raw).astype(np.uint8)
    return raw


def write_map(yaml_path, image_name: str, image, meta: dict) -> Path:
    """Write the image (format from the name's suffix, ``.pgm`` default) and the YAML, each atomically.

    ``meta`` holds the YAML fields after 'image' (mode, resolution, origin, negate, thresholds).
    """
    from hybridloc.io_utils import atomic_write_bytes

    yaml_path = Path(yaml_path)
    ext = Path(image_name).suffix.lower() or ".pgm"
    ok, buf = _cv2().imencode(ext, image)
    if not ok:
        raise MapError(f"{yaml_path}: cannot encode image as {ext}")
    atomic_write_bytes(yaml_path.parent / image_name, buf.tobytes())
    atomic_write_bytes(yaml_path, yaml.safe_dump({"image": image_name, **meta}, sort_keys=False).encode())
    return yaml_path
