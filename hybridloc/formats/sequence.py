"""The hybridloc sequence format: one recorded run of a robot (scans, images, odometry, ground truth).

On-disk layout (documented in ``docs/sequence_format.md``)::

    SEQ/                      a directory; its name is the sequence name
      sequence.yaml           header, written LAST: format, version, frame count, sensors, map, arrays
      times.npy               (F,)       float64  time stamps (s), non-decreasing
      ranges.npy              (F, B)     float32  LiDAR ranges (m); NaN / inf / out of range = no return
      odom.npy                (F, 3)     float64  cumulative odometry pose (x, y, theta) in the odom frame
      gt.npy                  (F, 3)     float64  ground-truth pose in the map frame   [optional]
      images.npy              (F, H, W, 3) uint8  RGB camera frames                    [optional]

Every array is a plain NumPy ``.npy`` file (format 1.0), so the reader memory-maps it and frames
stream lazily. The header lists each array's file, dtype, shape, byte size and CRC-32, so a
truncated or tampered file is refused. The writer fills a hidden ``.SEQ.*.partial`` directory
and renames it into place only when the ``with`` block exits cleanly
(:func:`hybridloc.io_utils.atomic_dir`); a writer killed by a signal therefore leaves no
directory that reads as a sequence.

A dataset is a folder of sequences plus ``split.yaml`` (``train:``, ``val:``, ``test:`` lists of
sequence names).
"""

from __future__ import annotations

import contextlib
import math
import os
import zlib
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from hybridloc.errors import HybridlocError, InputError, SequenceError
from hybridloc.io_utils import atomic_dir, atomic_write_text
from hybridloc.sensors import CameraSpec, LidarSpec, Scan

__all__ = [
    "FORMAT_NAME",
    "FORMAT_VERSION",
    "HEADER_NAME",
    "SPLIT_NAME",
    "Frame",
    "SequenceWriter",
    "SequenceReader",
    "read_sequence",
    "write_sequence",
    "is_sequence_dir",
    "Dataset",
    "write_dataset_split",
]

FORMAT_NAME = "hybridloc-sequence"
FORMAT_VERSION = 1
HEADER_NAME = "sequence.yaml"
SPLIT_NAME = "split.yaml"
SPLITS = ("train", "val", "test")

_NPY_HEADER_BYTES = 256  # fixed .npy header size (magic + len + padded dict), multiple of 64


# ---------------------------------------------------------------------------------------- frame
@dataclass
class Frame:
    """One time step of a sequence.

    Attributes:
        index: frame number in the sequence (0-based).
        t: time stamp (s).
        scan: the LiDAR scan (ranges float32 (B,), geometry from the sequence's LidarSpec).
        image: (H, W, 3) uint8 RGB, or None when the sequence has no camera.
        odom: (3,) float64 cumulative odometry pose (x, y, theta) in the odometry frame.
        gt: (3,) float64 ground-truth pose in the map frame, or None when unknown.
    """

    index: int
    t: float
    scan: Scan
    image: np.ndarray | None
    odom: np.ndarray
    gt: np.ndarray | None


# ---------------------------------------------------------------------------------------- helpers
def _plain(obj, where: str):
    """Convert ``obj`` to plain YAML-safe Python (numpy scalars/arrays -> numbers/lists)."""
    if isinstance(obj, dict):
        return {str(k): _plain(v, f"{where}.{k}") for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v, where) for v in obj]
    if isinstance(obj, np.ndarray):
        return _plain(obj.tolist(), where)
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, Path):
        return str(obj)
    if obj is None or isinstance(obj, (bool, int, float, str)):
        return obj
    raise InputError(f"{where}: value of type {type(obj).__name__} cannot be stored in a sequence header")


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


# ---------------------------------------------------------------------------------------- writer
class SequenceWriter:
    """Write one sequence atomically; use as a context manager.

    ::

        with SequenceWriter(path, lidar, camera, map_yaml, meta={"world": "hotel"}) as w:
            for ...:
                w.append(t, ranges, odom, gt=gt, image=image)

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
        self.meta = _plain(dict(meta or {}), f"{path}: meta")
        self._ctx = None
        self._tmp: Path | None = None
        self._streams: dict[str, _ArrayStream] = {}
        self._has_gt: bool | None = None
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

    def append(self, t: float, ranges, odom, gt=None, image=None) -> None:
        """Append one frame.

        Args:
            t: time stamp (s), finite and not smaller than the previous one.
            ranges: (B,) ranges (m); stored as float32.
            odom: (3,) cumulative odometry pose.
            gt: (3,) ground-truth pose or None; either every frame has one or none has.
            image: (H, W, 3) uint8 RGB matching the camera; required iff the sequence has a camera.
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
        self._streams["times"].write(np.array([t]))
        self._streams["ranges"].write(r.reshape(1, -1))
        self._streams["odom"].write(o.reshape(1, 3))
        if g is not None:
            self._streams["gt"].write(g.reshape(1, 3))
        if img is not None:
            self._streams["images"].write(img[None])
        self._last_t = t
        self.n += 1

    def extend(self, times, ranges, odom, gt=None, images=None) -> None:
        """Append F frames at once: times (F,), ranges (F, B), odom (F, 3), gt (F, 3), images (F, H, W, 3)."""
        ts = np.asarray(times, dtype=np.float64).reshape(-1)
        F = ts.shape[0]
        for name, a in (("ranges", ranges), ("odom", odom), ("gt", gt), ("images", images)):
            if a is not None and len(a) != F:
                raise InputError(f"{self.path}: extend: {name} has {len(a)} rows but times has {F}")
        for i in range(F):
            self.append(ts[i], ranges[i], odom[i], None if gt is None else gt[i],
                        None if images is None else images[i])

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
            "version": FORMAT_VERSION,
            "name": self.path.name,
            "num_frames": int(self.n),
            "lidar": _plain(self.lidar.to_dict(), "lidar"),
            "camera": None if self.camera is None else _plain(self.camera.to_dict(), "camera"),
            "map": self.map_rel,
            "has_gt": bool(self._has_gt),
            "arrays": arrays,
            "meta": self.meta,
        }
        # the header goes last: its presence marks the directory complete
        atomic_write_text(self._tmp / HEADER_NAME, yaml.safe_dump(header, sort_keys=False))


def write_sequence(path, lidar: LidarSpec, camera: CameraSpec | None, map_yaml, times, ranges, odom,
                   gt=None, images=None, meta: dict | None = None) -> Path:
    """Write a whole sequence from arrays (see :class:`SequenceWriter`); returns ``path``."""
    with SequenceWriter(path, lidar, camera, map_yaml, meta) as w:
        w.extend(times, ranges, odom, gt, images)
    return Path(path)


def is_sequence_dir(path) -> bool:
    """True if ``path`` is a directory holding a sequence header (cheap; does not validate)."""
    p = Path(path)
    return p.is_dir() and not p.name.startswith(".") and (p / HEADER_NAME).is_file()


# ---------------------------------------------------------------------------------------- reader
class SequenceReader:
    """Read a sequence lazily (arrays are memory-mapped; frames are built on access).

    Attributes:
        path: the sequence directory; name: its name.
        lidar: LidarSpec; camera: CameraSpec or None.
        map_path: absolute Path of the map YAML, or None.
        meta: the free-form metadata dict.
        times (F,), odom (F, 3), gt (F, 3) or None, ranges (F, B) float32, images (F, H, W, 3) uint8 or None:
            read-only memory maps.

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
        if h.get("version") != FORMAT_VERSION:
            raise SequenceError(f"{hp}: unsupported format version {h.get('version')!r} "
                                f"(this reader knows {FORMAT_VERSION})")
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
                 "images": self.images}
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


# ---------------------------------------------------------------------------------------- dataset
def write_dataset_split(path, train: Sequence[str] = (), val: Sequence[str] = (), test: Sequence[str] = (),
                        meta: dict | None = None) -> Path:
    """Write ``path/split.yaml`` atomically with the train / val / test sequence names.

    A name may appear in one split only. ``meta`` (optional) is stored under ``meta:``.
    """
    path = Path(path)
    splits = {"train": [str(n) for n in train], "val": [str(n) for n in val], "test": [str(n) for n in test]}
    seen: dict[str, str] = {}
    for s, names in splits.items():
        for n in names:
            if n in seen:
                raise InputError(f"{path / SPLIT_NAME}: sequence '{n}' is in both '{seen[n]}' and '{s}'")
            seen[n] = s
    doc = dict(splits)
    if meta:
        doc["meta"] = _plain(dict(meta), f"{path / SPLIT_NAME}: meta")
    return atomic_write_text(path / SPLIT_NAME, yaml.safe_dump(doc, sort_keys=False))


class Dataset:
    """A folder of sequences plus ``split.yaml`` {train: [names], val: [...], test: [...]}.

    Raises SequenceError naming the folder if it or its split file is missing or malformed, or
    if the split names a sequence that is not there.
    """

    def __init__(self, path):
        self.path = Path(path)
        if not self.path.is_dir():
            raise SequenceError(f"{self.path}: dataset folder not found")
        sp = self.path / SPLIT_NAME
        if not sp.is_file():
            raise SequenceError(f"{self.path}: no {SPLIT_NAME} (not a dataset, or writing was cut off)")
        try:
            doc = yaml.safe_load(sp.read_text()) or {}
        except (yaml.YAMLError, UnicodeDecodeError, OSError) as e:
            raise SequenceError(f"{sp}: unreadable split file ({type(e).__name__})") from None
        if not isinstance(doc, dict):
            raise SequenceError(f"{sp}: expected a mapping with train/val/test lists")
        self._splits: dict[str, list[str]] = {}
        for s in SPLITS:
            names = doc.get(s) or []
            if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
                raise SequenceError(f"{sp}: field '{s}' must be a list of sequence names")
            self._splits[s] = names
        self.meta = dict(doc.get("meta") or {})
        for s, names in self._splits.items():
            for n in names:
                if not is_sequence_dir(self.path / n):
                    raise SequenceError(f"{sp}: split '{s}' names sequence '{n}', which is missing or "
                                        f"incomplete in {self.path}")

    def split_names(self, split: str) -> list[str]:
        """Sequence names of ``split`` ('train', 'val', 'test' or 'all')."""
        if split == "all":
            return [n for s in SPLITS for n in self._splits[s]]
        if split not in SPLITS:
            raise InputError(f"{self.path}: unknown split {split!r}; expected one of {SPLITS} or 'all'")
        return list(self._splits[split])

    def sequences(self, split: str) -> list[SequenceReader]:
        """Readers for the sequences of ``split`` (opened now, so errors show up here)."""
        return [SequenceReader(self.path / n) for n in self.split_names(split)]

    def num_frames(self, split: str) -> int:
        """Total frames of ``split`` (reads the headers only through the readers)."""
        return sum(len(s) for s in self.sequences(split))

    def __repr__(self) -> str:
        n = {s: len(v) for s, v in self._splits.items()}
        return f"Dataset({str(self.path)!r}, {n})"
