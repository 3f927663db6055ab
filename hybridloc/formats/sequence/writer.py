"""Sequence writer: :class:`SequenceWriter` (atomic, streaming) and :func:`write_sequence` (from arrays).

The arrays are streamed into ``.npy`` files with a fixed-size header that is rewritten with the
final shape at close; the writer fills a hidden ``.SEQ.*.partial`` directory and renames it into
place only when the ``with`` block exits cleanly (:func:`hybridloc.io_utils.atomic_dir`).
"""

from __future__ import annotations

import contextlib
import math
import os
import zlib
from pathlib import Path

import numpy as np
import yaml

from hybridloc.errors import InputError, SequenceError
from hybridloc.formats.sequence.header import FORMAT_NAME, FORMAT_VERSION, FORMAT_VERSIONS, HEADER_NAME, yaml_safe
from hybridloc.io_utils import atomic_dir, atomic_write_text
from hybridloc.sensors import CameraSpec, LidarSpec

__all__ = ["SequenceWriter", "write_sequence"]

_NPY_HEADER_BYTES = 256  # fixed .npy header size (magic + len + padded dict), multiple of 64


def _npy_header(dtype: np.dtype, shape: tuple[int, ...]) -> bytes:
    """A .npy format-1.0 header of exactly ``_NPY_HEADER_BYTES`` bytes."""
    descr = np.lib.format.dtype_to_descr(dtype)
    d = f"{{'descr': {descr!r}, 'fortran_order': False, 'shape': {shape!r}, }}"
    body_len = _NPY_HEADER_BYTES - 10  # magic(6) + version(2) + uint16 length(2)
    if len(d) + 1 > body_len:
        raise InputError(f"array shape {shape} too large for the sequence format")
    body = d + " " * (body_len - len(d) - 1) + "\n"
    return b"\x93NUMPY\x01\x00" + body_len.to_bytes(2, "little") + body.encode("latin1")


class _ArrayStream:
    """Append rows of a fixed dtype / row shape to a .npy file whose header is rewritten at close."""

    def __init__(self, path: Path, dtype, row_shape: tuple[int, ...]):
        self.path = path
        self.dtype = np.dtype(dtype)
        self.row_shape = tuple(int(s) for s in row_shape)
        self.n = 0
        self.crc = 0
        self.f = open(path, "wb")  # closed in finish()/abort()
        self.f.write(_npy_header(self.dtype, (0, *self.row_shape)))

    def write(self, rows: np.ndarray) -> None:
        rows = np.ascontiguousarray(rows, dtype=self.dtype)
        b = rows.tobytes()
        self.crc = zlib.crc32(b, self.crc)
        self.f.write(b)
        self.n += rows.shape[0]

    def finish(self) -> dict:
        shape = (self.n, *self.row_shape)
        self.f.seek(0)
        self.f.write(_npy_header(self.dtype, shape))
        self.f.flush()
        os.fsync(self.f.fileno())
        self.f.close()
        return {
            "file": self.path.name,
            "dtype": self.dtype.str,
            "shape": list(shape),
            "nbytes": int(math.prod(shape) * self.dtype.itemsize),
            "crc32": f"{self.crc:08x}",
        }

    def abort(self) -> None:
        with contextlib.suppress(OSError):
            self.f.close()


def _map_rel(map_yaml, final_dir: Path) -> str | None:
    if map_yaml is None:
        return None
    m = Path(map_yaml)
    if not m.is_absolute():
        m = Path.cwd() / m
    return Path(os.path.relpath(os.path.abspath(m), os.path.abspath(final_dir))).as_posix()


class SequenceWriter:
    """Write one sequence atomically; use as a context manager.

    ::

        with SequenceWriter(path, lidar, camera, map_yaml, meta={"world": "hotel"}) as w:
            for ...:
                w.append(t, ranges, odom, gt=gt, image=image)

    A sensor whose beam 0 moves from scan to scan (e.g. an interlaced SICK, whose start angle
    steps by a quarter degree) passes ``angle_min=`` to every ``append``: the sequence then stores
    ``angle_min.npy`` (F,) and says version 2; shorter scans are padded to B beams with NaN (no
    return) by the caller.

    The sequence appears at ``path`` only when the block exits without an exception (an existing
    sequence at ``path`` is replaced then). On an exception, or if the process is killed, nothing
    readable is left at ``path``.

    Args:
        path: the sequence directory to create (its name is the sequence name).
        lidar: the LiDAR description (B = ``lidar.num_beams`` ranges per frame).
        camera: the camera description, or None for a sequence without images.
        map_yaml: map_server YAML the sequence belongs to, or None; stored relative to ``path``.
        meta: free-form YAML-safe metadata (world, seed, trajectory pattern, noise parameters...).
    """

    def __init__(self, path, lidar: LidarSpec, camera: CameraSpec | None = None, map_yaml=None,
                 meta: dict | None = None):
        if not isinstance(lidar, LidarSpec):
            raise InputError(f"{path}: lidar must be a LidarSpec, got {type(lidar).__name__}")
        if camera is not None and not isinstance(camera, CameraSpec):
            raise InputError(f"{path}: camera must be a CameraSpec or None, got {type(camera).__name__}")
        self.path = Path(path)
        if not self.path.name or self.path.name.startswith("."):
            raise InputError(f"{path}: a sequence name must not be empty or start with '.'")
        self.lidar = lidar
        self.camera = camera
        self.map_rel = _map_rel(map_yaml, self.path)
        self.meta = yaml_safe(dict(meta or {}), f"{path}: meta")
        self._ctx = None
        self._tmp: Path | None = None
        self._streams: dict[str, _ArrayStream] = {}
        self._has_gt: bool | None = None
        self._has_angle: bool | None = None
        self._last_t = -math.inf
        self.n = 0

    # -- context
    def __enter__(self) -> SequenceWriter:
        self._ctx = atomic_dir(self.path)
        self._tmp = self._ctx.__enter__()
        B = self.lidar.num_beams
        self._streams = {
            "times": _ArrayStream(self._tmp / "times.npy", np.float64, ()),
            "ranges": _ArrayStream(self._tmp / "ranges.npy", np.float32, (B,)),
            "odom": _ArrayStream(self._tmp / "odom.npy", np.float64, (3,)),
        }
        if self.camera is not None:
            self._streams["images"] = _ArrayStream(self._tmp / "images.npy", np.uint8, self.camera.shape)
        return self

    def __exit__(self, exc_type, exc, tb):
        if self._ctx is None:
            return False
        try:
            if exc_type is None:
                self._finish()
        except BaseException as e:
            for s in self._streams.values():
                s.abort()
            self._ctx.__exit__(type(e), e, e.__traceback__)
            self._ctx = None
            raise
        if exc_type is not None:
            for s in self._streams.values():
                s.abort()
        ctx, self._ctx = self._ctx, None
        return ctx.__exit__(exc_type, exc, tb)

    # -- appending
    def _check_open(self):
        if self._ctx is None:
            raise SequenceError(f"{self.path}: SequenceWriter used outside its 'with' block")

    def append(self, t: float, ranges, odom, gt=None, image=None, angle_min=None) -> None:
        """Append one frame.

        Args:
            t: time stamp (s), finite and not smaller than the previous one.
            ranges: (B,) ranges (m); stored as float32.
            odom: (3,) cumulative odometry pose.
            gt: (3,) ground-truth pose or None; either every frame has one or none has.
            image: (H, W, 3) uint8 RGB matching the camera; required iff the sequence has a camera.
            angle_min: angle of this frame's beam 0 (rad) or None (the LidarSpec's); either every
                frame has one or none has.
        """
        self._check_open()
        where = f"{self.path}: frame {self.n}"
        try:
            t = float(t)
        except (TypeError, ValueError):
            raise InputError(f"{where}: time stamp must be a number, got {t!r}") from None
        if not math.isfinite(t):
            raise InputError(f"{where}: time stamp must be finite, got {t}")
        if t < self._last_t:
            raise InputError(f"{where}: time stamp {t} is earlier than the previous one ({self._last_t})")
        r = np.asarray(ranges)
        if r.shape != (self.lidar.num_beams,) or not np.issubdtype(r.dtype, np.number):
            raise InputError(f"{where}: ranges must be {self.lidar.num_beams} numbers, got shape {r.shape} "
                             f"dtype {r.dtype}")
        o = self._pose(odom, f"{where}: odom")
        g = None
        if (gt is not None) != bool(self._has_gt) and self._has_gt is not None:
            raise InputError(f"{where}: gt given for some frames but not others")
        if gt is not None:
            g = self._pose(gt, f"{where}: gt")
        a0 = None
        if (angle_min is not None) != bool(self._has_angle) and self._has_angle is not None:
            raise InputError(f"{where}: angle_min given for some frames but not others")
        if angle_min is not None:
            try:
                a0 = float(angle_min)
            except (TypeError, ValueError):
                raise InputError(f"{where}: angle_min must be a number, got {angle_min!r}") from None
            if not math.isfinite(a0):
                raise InputError(f"{where}: angle_min must be finite, got {a0}")
        img = None
        if self.camera is not None:
            if image is None:
                raise InputError(f"{where}: the sequence has a camera, so every frame needs an image")
            img = np.asarray(image)
            if img.shape != self.camera.shape or img.dtype != np.uint8:
                raise InputError(f"{where}: image must be uint8 {self.camera.shape}, got {img.dtype} {img.shape}")
        elif image is not None:
            raise InputError(f"{where}: image given but the sequence has no camera (camera=None)")
        if self._has_gt is None:
            self._has_gt = g is not None
            if g is not None:
                self._streams["gt"] = _ArrayStream(self._tmp / "gt.npy", np.float64, (3,))
        if self._has_angle is None:
            self._has_angle = a0 is not None
            if a0 is not None:
                self._streams["angle_min"] = _ArrayStream(self._tmp / "angle_min.npy", np.float64, ())
        self._streams["times"].write(np.array([t]))
        self._streams["ranges"].write(r.reshape(1, -1))
        self._streams["odom"].write(o.reshape(1, 3))
        if g is not None:
            self._streams["gt"].write(g.reshape(1, 3))
        if img is not None:
            self._streams["images"].write(img[None])
        if a0 is not None:
            self._streams["angle_min"].write(np.array([a0]))
        self._last_t = t
        self.n += 1

    def extend(self, times, ranges, odom, gt=None, images=None, angle_min=None) -> None:
        """Append F frames at once: times (F,), ranges (F, B), odom (F, 3), gt (F, 3), images (F, H, W, 3),
        angle_min (F,)."""
        ts = np.asarray(times, dtype=np.float64).reshape(-1)
        F = ts.shape[0]
        for name, a in (("ranges", ranges), ("odom", odom), ("gt", gt), ("images", images), ("angle_min", angle_min)):
            if a is not None and len(a) != F:
                raise InputError(f"{self.path}: extend: {name} has {len(a)} rows but times has {F}")
        for i in range(F):
            self.append(ts[i], ranges[i], odom[i], None if gt is None else gt[i],
                        None if images is None else images[i], None if angle_min is None else angle_min[i])

    @staticmethod
    def _pose(p, where: str) -> np.ndarray:
        try:
            a = np.asarray(p, dtype=np.float64) if np.asarray(p).dtype != object else None
        except (TypeError, ValueError):  # e.g. a string
            a = None
        if a is None or a.shape != (3,):
            raise InputError(f"{where}: expected a pose (x, y, theta) of shape (3,), got {np.shape(p)}")
        if not np.all(np.isfinite(a)):
            raise InputError(f"{where}: pose must be finite, got {a.tolist()}")
        return a

    def _finish(self) -> None:
        if self.n == 0:
            raise SequenceError(f"{self.path}: no frames were appended; refusing to write an empty sequence")
        arrays = {name: s.finish() for name, s in self._streams.items()}
        header = {
            "format": FORMAT_NAME,
            "version": FORMAT_VERSIONS[-1] if self._has_angle else FORMAT_VERSION,
            "name": self.path.name,
            "num_frames": int(self.n),
            "lidar": yaml_safe(self.lidar.to_dict(), "lidar"),
            "camera": None if self.camera is None else yaml_safe(self.camera.to_dict(), "camera"),
            "map": self.map_rel,
            "has_gt": bool(self._has_gt),
            **({"angle_min_per_frame": True} if self._has_angle else {}),
            "arrays": arrays,
            "meta": self.meta,
        }
        # the header goes last: its presence marks the directory complete
        atomic_write_text(self._tmp / HEADER_NAME, yaml.safe_dump(header, sort_keys=False))


def write_sequence(path, lidar: LidarSpec, camera: CameraSpec | None, map_yaml, times, ranges, odom,
                   gt=None, images=None, meta: dict | None = None, angle_min=None) -> Path:
    """Write a whole sequence from arrays (see :class:`SequenceWriter`); returns ``path``."""
    with SequenceWriter(path, lidar, camera, map_yaml, meta) as w:
        w.extend(times, ranges, odom, gt, images, angle_min)
    return Path(path)
