"""CARMEN log reader (and writer twin): ``FLASER``, ``RLASER``, ``ROBOTLASER1``, ``RAWLASER1..4``, ``ODOM``.

Line formats (CARMEN ``logger``; one message per line, fields separated by white space)::

    FLASER num_readings r_1 ... r_n  x y theta  odom_x odom_y odom_theta  ipc_timestamp ipc_hostname logger_timestamp
    RLASER  (same as FLASER, rear laser)
    ODOM x y theta tv rv accel  ipc_timestamp ipc_hostname logger_timestamp
    ROBOTLASER1 laser_type start_angle field_of_view angular_resolution maximum_range accuracy remission_mode
                num_readings r_1 ... r_n  num_remissions v_1 ... v_m
                laser_pose_x laser_pose_y laser_pose_theta robot_pose_x robot_pose_y robot_pose_theta
                laser_tv laser_rv forward_safety_dist side_safety_dist turn_axis
                ipc_timestamp ipc_hostname logger_timestamp
    RAWLASER1..4 laser_type start_angle field_of_view angular_resolution maximum_range accuracy remission_mode
                num_readings r_1 ... r_n  num_remissions v_1 ... v_m  ipc_timestamp ipc_hostname logger_timestamp

Beam geometry of the old ``FLASER``/``RLASER`` lines (which carry no angles): a 180° laser,
``start = -pi/2``, ``increment = pi / 180`` for 180/181 beams (``pi / 360`` for 360/361, and so on),
which is what gmapping's CARMEN reader assumes (``GMapping::CarmenConfiguration``): 180 beams
cover −90° … +89°. ``ROBOTLASER1``/``RAWLASER`` lines carry their own angles.

Corrected logs (e.g. gmapping's ``intel.gfs.log``): the first pose triple after the ranges of a
``FLASER`` line is the corrected pose; its ``ODOM`` lines are re-based after each correction and
are not raw odometry.

Error policy: with ``strict=True`` (the default) any malformed line of a known message type —
too few fields, a number that does not parse, a beam count that disagrees with the fields, a
truncated last line — raises :class:`~hybridloc.errors.LogFormatError` naming the file and
line number. With ``strict=False`` such lines are skipped with one warning each (logged) and
counted in :attr:`CarmenLog.skipped`. Unknown message types (``PARAM``, ``NEFF``, ``SYNC``, …)
and ``#`` comments are always ignored. Non-finite ranges are kept as NaN ("no return").
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hybridloc.errors import LogFormatError
from hybridloc.sensors import LidarSpec

__all__ = [
    "LaserRecord",
    "OdomRecord",
    "CarmenLog",
    "read_carmen",
    "write_carmen",
    "flaser_angles",
    "NO_RETURN_CARMEN_M",
]

log = logging.getLogger(__name__)

#: Ranges at or beyond this value mean "no return" in the Intel log (81.83 m is the SICK's code).
NO_RETURN_CARMEN_M = 81.83


def flaser_angles(num_readings: int) -> tuple[float, float]:
    """``(angle_min_rad, angle_increment_rad)`` that gmapping assumes for an old FLASER/RLASER line.

    A 180° laser starting at −90°; the step is ``pi / k`` with k = 180, 360, 540, 720, 1024 for
    that many (or one more) beams, else ``pi / 180``.
    """
    for k in (180, 360, 540, 720, 1024):
        if num_readings in (k, k + 1):
            return -math.pi / 2.0, math.pi / k
    return -math.pi / 2.0, math.pi / 180.0


@dataclass
class LaserRecord:
    """One laser message of a CARMEN log.

    Attributes:
        kind: message name (``FLASER``, ``RLASER``, ``ROBOTLASER1``, ``RAWLASER1`` …).
        ranges: (B,) float32 ranges (m); NaN where the log had a non-finite value.
        angle_min_rad, angle_increment_rad: beam geometry in the laser frame (rad).
        range_max_m: maximum range (m); ROBOTLASER1/RAWLASER give it, FLASER does not (NaN).
        laser_pose: (3,) laser pose in the world (the corrected pose in a corrected log) or None (RAWLASER).
        robot_pose: (3,) robot (odometry) pose or None (RAWLASER).
        stamp: ipc timestamp (s). logger_stamp: logger timestamp (s). host: ipc host name.
        line_no: 1-based line number in the file.
    """

    kind: str
    ranges: np.ndarray
    angle_min_rad: float
    angle_increment_rad: float
    range_max_m: float
    laser_pose: np.ndarray | None
    robot_pose: np.ndarray | None
    stamp: float
    logger_stamp: float
    host: str
    line_no: int


@dataclass
class OdomRecord:
    """One ``ODOM`` line: pose (3,) (m, m, rad), tv (m/s), rv (rad/s), accel (m/s²), stamps (s)."""

    pose: np.ndarray
    tv: float
    rv: float
    accel: float
    stamp: float
    logger_stamp: float
    host: str
    line_no: int


@dataclass
class CarmenLog:
    """The parsed content of a CARMEN log.

    Attributes:
        path: the file read.
        lasers: laser records in file order (all kinds; filter with :meth:`laser`).
        odom: ODOM records in file order.
        skipped: (line_no, reason) of the lines skipped with ``strict=False``.
    """

    path: Path
    lasers: list[LaserRecord] = field(default_factory=list)
    odom: list[OdomRecord] = field(default_factory=list)
    skipped: list[tuple[int, str]] = field(default_factory=list)

    def laser(self, kind: str = "FLASER") -> list[LaserRecord]:
        """Laser records of one kind (``FLASER`` by default), in file order."""
        return [r for r in self.lasers if r.kind == kind]

    def laser_arrays(self, kind: str = "FLASER") -> dict:
        """Bulk arrays of one laser kind: ``ranges`` (N, B) float32, ``stamps`` (N,), ``logger_stamps``
        (N,), ``laser_poses`` (N, 3), ``robot_poses`` (N, 3) (NaN rows where absent).

        Raises LogFormatError if the records of that kind differ in beam count.
        """
        recs = self.laser(kind)
        if not recs:
            return {
                "ranges": np.zeros((0, 0), np.float32), "stamps": np.zeros(0), "logger_stamps": np.zeros(0),
                "laser_poses": np.zeros((0, 3)), "robot_poses": np.zeros((0, 3)),
            }
        b = {r.ranges.shape[0] for r in recs}
        if len(b) != 1:
            raise LogFormatError(f"{self.path}: {kind} lines have different beam counts {sorted(b)}")
        nan3 = np.full(3, np.nan)
        return {
            "ranges": np.stack([r.ranges for r in recs]),
            "stamps": np.array([r.stamp for r in recs]),
            "logger_stamps": np.array([r.logger_stamp for r in recs]),
            "laser_poses": np.stack([nan3 if r.laser_pose is None else r.laser_pose for r in recs]),
            "robot_poses": np.stack([nan3 if r.robot_pose is None else r.robot_pose for r in recs]),
        }

    def odom_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """``(stamps (M,), poses (M, 3))`` of the ODOM lines."""
        if not self.odom:
            return np.zeros(0), np.zeros((0, 3))
        return np.array([o.stamp for o in self.odom]), np.stack([o.pose for o in self.odom])

    def lidar_spec(self, kind: str = "FLASER", range_max_m: float = NO_RETURN_CARMEN_M,
                   range_min_m: float = 0.0) -> LidarSpec:
        """A LidarSpec for the records of ``kind`` (geometry of the first record).

        ``range_max_m`` is used where the line gives none (FLASER/RLASER); for the Intel data a
        range of 81.83 m or more is "no return", which ``range_max_m = 81.83`` expresses.
        """
        recs = self.laser(kind)
        if not recs:
            raise LogFormatError(f"{self.path}: no {kind} lines")
        r = recs[0]
        rmax = r.range_max_m if math.isfinite(r.range_max_m) and r.range_max_m > range_min_m else range_max_m
        return LidarSpec(num_beams=r.ranges.shape[0], angle_min_rad=r.angle_min_rad,
                         angle_increment_rad=r.angle_increment_rad, range_min_m=range_min_m,
                         range_max_m=float(rmax), rate_hz=0.0)


class _Bad(Exception):
    pass


def _f(tok: str, what: str) -> float:
    try:
        return float(tok)
    except ValueError:
        raise _Bad(f"field '{what}' is not a number: {tok!r}") from None


def _i(tok: str, what: str) -> int:
    try:
        v = int(tok)
    except ValueError:
        raise _Bad(f"field '{what}' is not an integer: {tok!r}") from None
    if v < 0:
        raise _Bad(f"field '{what}' is negative: {v}")
    return v


def _ranges(toks: list[str], start: int, n: int) -> np.ndarray:
    if len(toks) < start + n:
        raise _Bad(f"expected {n} range readings, line has only {max(0, len(toks) - start)} fields left")
    try:
        r = np.array(toks[start:start + n], dtype=np.float64)
    except ValueError:
        bad = next(t for t in toks[start:start + n] if not _isnum(t))
        raise _Bad(f"range reading is not a number: {bad!r}") from None
    r[~np.isfinite(r)] = np.nan
    return r.astype(np.float32)


def _isnum(t: str) -> bool:
    try:
        float(t)
        return True
    except ValueError:
        return False


def _pose(toks: list[str], i: int, what: str) -> np.ndarray:
    p = np.array([_f(toks[i], what + ".x"), _f(toks[i + 1], what + ".y"), _f(toks[i + 2], what + ".theta")])
    if not np.all(np.isfinite(p)):
        raise _Bad(f"field '{what}' is not finite: {p.tolist()}")
    return p


def _tail(toks: list[str], i: int, kind: str) -> tuple[float, str, float]:
    """ipc_timestamp ipc_hostname logger_timestamp starting at index i (exactly 3 fields left)."""
    if len(toks) - i != 3:
        raise _Bad(f"{kind}: expected 3 trailing fields (ipc_timestamp ipc_hostname logger_timestamp), "
                   f"got {len(toks) - i}")
    ts = _f(toks[i], "ipc_timestamp")
    lts = _f(toks[i + 2], "logger_timestamp")
    if not (math.isfinite(ts) and math.isfinite(lts)):
        raise _Bad("timestamp is not finite")
    return ts, toks[i + 1], lts


def _parse_flaser(toks, line_no):
    n = _i(toks[1], "num_readings") if len(toks) > 1 else None
    if n is None:
        raise _Bad("missing num_readings")
    r = _ranges(toks, 2, n)
    i = 2 + n
    if len(toks) < i + 6:
        raise _Bad(f"expected the pose x y theta odom_x odom_y odom_theta after {n} ranges")
    lp = _pose(toks, i, "x y theta")
    rp = _pose(toks, i + 3, "odom")
    ts, host, lts = _tail(toks, i + 6, toks[0])
    a0, da = flaser_angles(n)
    return LaserRecord(toks[0], r, a0, da, float("nan"), lp, rp, ts, lts, host, line_no)


def _parse_raw_header(toks):
    if len(toks) < 9:
        raise _Bad("expected laser_type start_angle field_of_view angular_resolution maximum_range accuracy "
                   "remission_mode num_readings")
    a0 = _f(toks[2], "start_angle")
    res = _f(toks[4], "angular_resolution")
    rmax = _f(toks[5], "maximum_range")
    if not (math.isfinite(a0) and math.isfinite(res) and res != 0):
        raise _Bad(f"bad beam geometry start_angle={toks[2]} angular_resolution={toks[4]}")
    n = _i(toks[8], "num_readings")
    r = _ranges(toks, 9, n)
    i = 9 + n
    if len(toks) <= i:
        raise _Bad("missing num_remissions")
    m = _i(toks[i], "num_remissions")
    i += 1 + m
    if len(toks) < i:
        raise _Bad(f"expected {m} remission values")
    return a0, res, rmax, r, i


def _parse_robotlaser(toks, line_no):
    a0, res, rmax, r, i = _parse_raw_header(toks)
    if len(toks) < i + 11:
        raise _Bad("expected laser_pose robot_pose laser_tv laser_rv forward_safety_dist side_safety_dist "
                   "turn_axis after the remissions")
    lp = _pose(toks, i, "laser_pose")
    rp = _pose(toks, i + 3, "robot_pose")
    for k in range(5):
        _f(toks[i + 6 + k], "laser_tv/rv/safety/turn_axis")
    ts, host, lts = _tail(toks, i + 11, toks[0])
    return LaserRecord(toks[0], r, a0, res, rmax, lp, rp, ts, lts, host, line_no)


def _parse_rawlaser(toks, line_no):
    a0, res, rmax, r, i = _parse_raw_header(toks)
    ts, host, lts = _tail(toks, i, toks[0])
    return LaserRecord(toks[0], r, a0, res, rmax, None, None, ts, lts, host, line_no)


def _parse_odom(toks, line_no):
    if len(toks) != 10:
        raise _Bad(f"ODOM: expected 10 fields (ODOM x y theta tv rv accel ipc_timestamp ipc_hostname "
                   f"logger_timestamp), got {len(toks)}")
    p = _pose(toks, 1, "x y theta")
    tv, rv, acc = (_f(toks[4], "tv"), _f(toks[5], "rv"), _f(toks[6], "accel"))
    ts, host, lts = _tail(toks, 7, "ODOM")
    return OdomRecord(p, tv, rv, acc, ts, lts, host, line_no)


_PARSERS = {
    "FLASER": _parse_flaser,
    "RLASER": _parse_flaser,
    "ROBOTLASER1": _parse_robotlaser,
    "ROBOTLASER2": _parse_robotlaser,
    "RAWLASER1": _parse_rawlaser,
    "RAWLASER2": _parse_rawlaser,
    "RAWLASER3": _parse_rawlaser,
    "RAWLASER4": _parse_rawlaser,
    "ODOM": _parse_odom,
}


def read_carmen(path, strict: bool = True, kinds: tuple[str, ...] | None = None) -> CarmenLog:
    """Parse a CARMEN log file.

    Args:
        path: the ``.log`` file (plain text).
        strict: raise LogFormatError on the first malformed line (default); else skip it with a warning.
        kinds: message names to parse (default: all of FLASER, RLASER, ROBOTLASER1/2, RAWLASER1-4, ODOM);
            other lines are ignored without being checked.

    Returns:
        A :class:`CarmenLog`.

    Raises:
        LogFormatError naming ``path:line`` and the field at fault; LogFormatError if the file is
        missing or not text.
    """
    path = Path(path)
    if not path.is_file():
        raise LogFormatError(f"{path}: CARMEN log not found")
    want = set(_PARSERS) if kinds is None else set(kinds)
    out = CarmenLog(path)
    try:
        fh = open(path, encoding="utf-8", errors="strict")
    except OSError as e:
        raise LogFormatError(f"{path}: cannot open ({e.strerror})") from None
    with fh:
        try:
            for line_no, line in enumerate(fh, start=1):
                toks = line.split()
                if not toks or toks[0].startswith("#") or toks[0] not in want:
                    continue
                try:
                    rec = _PARSERS[toks[0]](toks, line_no)
                except (_Bad, IndexError) as e:
                    msg = str(e) if isinstance(e, _Bad) else "line ends early"
                    if not line.endswith("\n"):
                        msg += " (truncated last line)"
                    if strict:
                        raise LogFormatError(f"{path}:{line_no}: malformed {toks[0]} line: {msg}") from None
                    log.warning("%s:%d: skipping malformed %s line: %s", path, line_no, toks[0], msg)
                    out.skipped.append((line_no, msg))
                    continue
                (out.odom if isinstance(rec, OdomRecord) else out.lasers).append(rec)
        except UnicodeDecodeError:
            raise LogFormatError(f"{path}: not a text CARMEN log (undecodable bytes near line "
                                 f"{len(out.lasers) + len(out.odom) + 1})") from None
    return out


def _fmt(v: float) -> str:
    return f"{v:.6g}" if abs(v) < 1e5 else f"{v:.6f}"


def write_carmen(path, lasers: list[LaserRecord], odom: list[OdomRecord] = ()) -> Path:
    """Write FLASER/RLASER and ODOM records as a CARMEN log (atomically), merged by ipc stamp.

    ROBOTLASER/RAWLASER records are written as FLASER lines (their geometry is then the FLASER
    convention of :func:`flaser_angles`). NaN ranges are written as ``nan``.
    """
    from hybridloc.io_utils import atomic_write_text

    items = []
    for r in lasers:
        kind = r.kind if r.kind in ("FLASER", "RLASER") else "FLASER"
        lp = r.laser_pose if r.laser_pose is not None else np.zeros(3)
        rp = r.robot_pose if r.robot_pose is not None else lp
        rs = " ".join(_fmt(float(v)) for v in r.ranges)
        ps = " ".join(_fmt(float(v)) for v in (*lp, *rp))
        items.append((r.stamp, f"{kind} {r.ranges.shape[0]} {rs} {ps} {r.stamp:.6f} {r.host} {r.logger_stamp:.6f}"))
    for o in odom:
        ps = " ".join(_fmt(float(v)) for v in (*o.pose, o.tv, o.rv, o.accel))
        items.append((o.stamp, f"ODOM {ps} {o.stamp:.6f} {o.host} {o.logger_stamp:.6f}"))
    items.sort(key=lambda t: t[0])
    return atomic_write_text(path, "".join(s + "\n" for _, s in items))
