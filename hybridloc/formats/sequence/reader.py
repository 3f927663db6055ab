"""Sequence reader: :class:`SequenceReader` (memory-mapped, lazy frames, checked against the header)."""

from __future__ import annotations

import math
import zlib
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import yaml

from hybridloc.errors import HybridlocError, InputError, SequenceError
from hybridloc.formats.sequence.header import FORMAT_NAME, FORMAT_VERSIONS, HEADER_NAME, Frame
from hybridloc.geometry import as_poses, compose, inverse
from hybridloc.sensors import CameraSpec, LidarSpec, Scan

__all__ = ["SequenceReader", "read_sequence", "fold_angle_offsets"]


class SequenceReader:
    """Read a sequence lazily (arrays are memory-mapped; frames are built on access).

    Attributes:
        path: the sequence directory; name: its name.
        lidar: LidarSpec; camera: CameraSpec or None.
        map_path: absolute Path of the map YAML, or None.
        meta: the free-form metadata dict.
        times (F,), odom (F, 3), gt (F, 3) or None, ranges (F, B) float32, images (F, H, W, 3) uint8 or None:
            read-only memory maps.
        angle_min: (F,) float64 angle of beam 0 of each frame (rad), or None where every frame uses
            ``lidar.angle_min_rad`` (a version-1 sequence).

    Raises:
        SequenceError (naming the path) if the directory is missing, was not completely written,
        or an array does not match the header (truncated, wrong shape, wrong size).
    """

    def __init__(self, path):
        self.path = Path(path)
        p = self.path
        if not p.exists():
            raise SequenceError(f"{p}: sequence not found")
        if not p.is_dir():
            raise SequenceError(f"{p}: not a sequence directory")
        hp = p / HEADER_NAME
        for parent in p.resolve().parents:
            if parent.name.startswith(".") and parent.name.endswith(".partial"):
                raise SequenceError(f"{p}: lies inside {parent}, an unfinished (cut off) dataset write")
        if not hp.is_file():
            hint = " (a '.partial' directory is a write that was cut off)" if p.name.endswith(".partial") else ""
            raise SequenceError(f"{p}: incomplete sequence: no {HEADER_NAME} (writing was cut off or this is "
                                f"not a sequence){hint}")
        try:
            h = yaml.safe_load(hp.read_text())
        except (yaml.YAMLError, UnicodeDecodeError, OSError) as e:
            raise SequenceError(f"{hp}: unreadable sequence header ({type(e).__name__})") from None
        if not isinstance(h, dict) or h.get("format") != FORMAT_NAME:
            raise SequenceError(f"{hp}: not a {FORMAT_NAME} header")
        if h.get("version") not in FORMAT_VERSIONS:
            raise SequenceError(f"{hp}: unsupported format version {h.get('version')!r} "
                                f"(this reader knows {', '.join(map(str, FORMAT_VERSIONS))})")
        if bool(h.get("angle_min_per_frame")) != (h.get("version") == 2):
            raise SequenceError(f"{hp}: a version-2 header and angle_min_per_frame: true go together")
        try:
            self.num_frames = int(h["num_frames"])
            self.lidar = LidarSpec.from_dict(h["lidar"])
            self.camera = None if h.get("camera") is None else CameraSpec.from_dict(h["camera"])
            arrays = dict(h["arrays"])
        except (KeyError, TypeError, ValueError, HybridlocError) as e:
            raise SequenceError(f"{hp}: malformed header field ({e})") from None
        self.header = h
        self.name = p.name
        self.meta = dict(h.get("meta") or {})
        m = h.get("map")
        self.map_path = None if m is None else (p / m).resolve()
        F, B = self.num_frames, self.lidar.num_beams
        expect = {"times": ((F,), "<f8"), "ranges": ((F, B), "<f4"), "odom": ((F, 3), "<f8")}
        if h.get("has_gt"):
            expect["gt"] = ((F, 3), "<f8")
        if self.camera is not None:
            expect["images"] = ((F, *self.camera.shape), "|u1")
        if h.get("angle_min_per_frame"):
            expect["angle_min"] = ((F,), "<f8")
        missing = sorted(set(expect) - set(arrays))
        if missing:
            raise SequenceError(f"{hp}: header lists no array(s) {missing}")
        self._arrays_meta = arrays
        loaded = {}
        for name, (shape, dt) in expect.items():
            loaded[name] = self._open(name, arrays[name], shape, dt)
        self.times = loaded["times"]
        self.ranges = loaded["ranges"]
        self.odom = loaded["odom"]
        self.gt = loaded.get("gt")
        self.images = loaded.get("images")
        self.angle_min = loaded.get("angle_min")

    def _open(self, name: str, meta: dict, shape: tuple, dtype: str) -> np.ndarray:
        if not isinstance(meta, dict):
            raise SequenceError(f"{self.path / HEADER_NAME}: entry of array '{name}' is not a mapping")
        f = self.path / str(meta.get("file", f"{name}.npy"))
        if not f.is_file():
            raise SequenceError(f"{f}: array '{name}' is missing (sequence {self.path})")
        try:
            want = tuple(int(s) for s in meta.get("shape", ()))
        except (TypeError, ValueError):
            raise SequenceError(f"{self.path / HEADER_NAME}: array '{name}' has a malformed shape "
                                f"{meta.get('shape')!r}") from None
        if want != tuple(shape):
            raise SequenceError(f"{self.path / HEADER_NAME}: array '{name}' has shape {want} in the header, "
                                f"expected {tuple(shape)}")
        nbytes = int(math.prod(shape) * np.dtype(dtype).itemsize)
        try:
            a = np.load(f, mmap_mode="r", allow_pickle=False)
        except Exception as e:  # noqa: BLE001 - a damaged .npy header raises ValueError, SyntaxError, TokenError...
            raise SequenceError(f"{f}: corrupt or truncated array '{name}' ({type(e).__name__}: {e})") from None
        if a.shape != tuple(shape) or a.dtype != np.dtype(dtype):
            raise SequenceError(f"{f}: array '{name}' is {a.dtype} {a.shape}, header says {dtype} {tuple(shape)}")
        size = f.stat().st_size
        if isinstance(a, np.memmap):
            if size != a.offset + nbytes:
                raise SequenceError(f"{f}: array '{name}' has {size} bytes on disk, expected "
                                    f"{a.offset + nbytes} (truncated or padded)")
        return a

    # -- frames
    def __len__(self) -> int:
        return self.num_frames

    def __getitem__(self, i) -> Frame:
        if isinstance(i, (bool, np.bool_)) or not isinstance(i, (int, np.integer)):
            raise InputError(f"{self.path}: frame index must be an integer, got {type(i).__name__}")
        F = self.num_frames
        j = int(i) + F if int(i) < 0 else int(i)
        if not 0 <= j < F:
            raise IndexError(f"{self.path}: frame {i} out of range (0..{F - 1})")
        t = float(self.times[j])
        scan = Scan.from_spec(np.array(self.ranges[j]), self.lidar, stamp=t)
        if self.angle_min is not None:
            scan.angle_min = float(self.angle_min[j])
        return Frame(
            index=j,
            t=t,
            scan=scan,
            image=None if self.images is None else np.array(self.images[j]),
            odom=np.array(self.odom[j], dtype=np.float64),
            gt=None if self.gt is None else np.array(self.gt[j], dtype=np.float64),
        )

    def __iter__(self) -> Iterator[Frame]:
        for i in range(self.num_frames):
            yield self[i]

    def verify(self) -> None:
        """Recompute every array's CRC-32 and compare with the header (reads all data); SequenceError if not."""
        names = {"times": self.times, "ranges": self.ranges, "odom": self.odom, "gt": self.gt,
                 "images": self.images, "angle_min": self.angle_min}
        for name, a in names.items():
            if a is None:
                continue
            want = self._arrays_meta[name].get("crc32")
            if want is None:
                continue
            crc = 0
            flat = a.reshape(a.shape[0], -1) if a.ndim > 1 else a.reshape(-1, 1)
            step = max(1, (64 << 20) // max(1, flat.shape[1] * a.dtype.itemsize))
            for k in range(0, flat.shape[0], step):
                crc = zlib.crc32(np.ascontiguousarray(flat[k:k + step]).tobytes(), crc)
            if f"{crc:08x}" != str(want):
                raise SequenceError(f"{self.path}: array '{name}' fails its checksum (corrupt data)")

    def __repr__(self) -> str:
        cam = "no camera" if self.camera is None else f"{self.camera.width_px}x{self.camera.height_px}"
        return f"SequenceReader({str(self.path)!r}, {self.num_frames} frames, {self.lidar.num_beams} beams, {cam})"


def read_sequence(path) -> SequenceReader:
    """Same as ``SequenceReader(path)``."""
    return SequenceReader(path)


def fold_angle_offsets(poses, angle_min, lidar: LidarSpec) -> np.ndarray:
    """Robot poses (F, 3) at which a scan with ``lidar.angle_min_rad`` equals each frame's scan.

    A frame whose beam 0 is at ``angle_min[i]`` (version-2 sequences) is the same set of rays as a
    scan with the LidarSpec's start angle from a sensor turned by δ = angle_min[i] − angle_min_rad:
    p' = p ⊕ m_δ ⊕ ⊖m with m the mount pose and m_δ = m turned by δ. Tools that take one LidarSpec
    for all scans (map building, ray casting) then see every beam at its own angle.

    Args:
        poses: (F, 3) robot poses; angle_min: (F,) per-frame start angles (rad); lidar: the sequence's spec.
    """
    p = as_poses(poses).reshape(-1, 3)
    d = np.asarray(angle_min, dtype=np.float64).reshape(-1) - lidar.angle_min_rad
    m = np.asarray(lidar.mount_pose, dtype=np.float64)
    md = np.column_stack([np.full_like(d, m[0]), np.full_like(d, m[1]), m[2] + d])
    return compose(compose(p, md), inverse(m))
