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
counted in :attr:`CarmenLog.skipped`. Unknown message types (``NEFF``, ``SYNC``, …) and ``#``
comments are always ignored. Non-finite ranges are kept as NaN ("no return").

``PARAM name value ...`` lines are kept in :attr:`CarmenLog.params`. Two of them set the maximum
range of the old laser lines: ``robot_front_laser_max`` (m) for ``FLASER`` and
``robot_rear_laser_max`` for ``RLASER``. Readings at or beyond it are no-returns: it becomes each
record's ``range_max_m`` and the LidarSpec's ``range_max_m`` (rounded to float32 like the ranges,
so a reading of exactly that value compares as ``>=`` it). Without them FLASER/RLASER keep
:data:`NO_RETURN_CARMEN_M`. The line parsers live in :mod:`hybridloc.formats.carmen_lines`.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hybridloc.errors import LogFormatError
from hybridloc.formats.carmen_lines import (
    PARSERS,
    BadLine,
    LaserRecord,
    OdomRecord,
    ParamRecord,
    flaser_angles,
    parse_param,
)
from hybridloc.sensors import LidarSpec

__all__ = [
    "LaserRecord",
    "OdomRecord",
    "ParamRecord",
    "CarmenLog",
    "LASER_MAX_PARAMS",
    "read_carmen",
    "write_carmen",
    "flaser_angles",
    "NO_RETURN_CARMEN_M",
]

log = logging.getLogger(__name__)

#: Ranges at or beyond this value mean "no return" in the Intel log (81.83 m is the SICK's code).
NO_RETURN_CARMEN_M = 81.83

#: PARAM that gives the maximum range (m) of each old laser line kind.
LASER_MAX_PARAMS = {"FLASER": "robot_front_laser_max", "RLASER": "robot_rear_laser_max"}


@dataclass
class CarmenLog:
    """The parsed content of a CARMEN log.

    Attributes:
        path: the file read.
        lasers: laser records in file order (all kinds; filter with :meth:`laser`).
        odom: ODOM records in file order.
        skipped: (line_no, reason) of the lines skipped with ``strict=False``.
        params: the ``PARAM`` lines, name -> :class:`ParamRecord` (the last one of a name wins).
    """

    path: Path
    lasers: list[LaserRecord] = field(default_factory=list)
    odom: list[OdomRecord] = field(default_factory=list)
    skipped: list[tuple[int, str]] = field(default_factory=list)
    params: dict[str, ParamRecord] = field(default_factory=dict)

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

        ``range_max_m`` is used where neither the line nor a ``PARAM robot_front_laser_max`` /
        ``robot_rear_laser_max`` gives one (FLASER/RLASER); for the Intel data a range of 81.83 m
        or more is "no return", which ``range_max_m = 81.83`` expresses.
        """
        recs = self.laser(kind)
        if not recs:
            raise LogFormatError(f"{self.path}: no {kind} lines")
        r = recs[0]
        rmax = r.range_max_m if math.isfinite(r.range_max_m) and r.range_max_m > range_min_m else range_max_m
        return LidarSpec(num_beams=r.ranges.shape[0], angle_min_rad=r.angle_min_rad,
                         angle_increment_rad=r.angle_increment_rad, range_min_m=range_min_m,
                         range_max_m=float(rmax), rate_hz=0.0)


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
    want = set(PARSERS) if kinds is None else set(kinds)
    out = CarmenLog(path)
    try:
        fh = open(path, encoding="utf-8", errors="strict")
    except OSError as e:
        raise LogFormatError(f"{path}: cannot open ({e.strerror})") from None
    with fh:
        try:
            for line_no, line in enumerate(fh, start=1):
                toks = line.split()
                if toks and toks[0] == "PARAM":
                    rec = parse_param(toks, line_no)
                    if rec is not None:
                        out.params[rec.name] = rec
                    continue
                if not toks or toks[0].startswith("#") or toks[0] not in want:
                    continue
                try:
                    rec = PARSERS[toks[0]](toks, line_no)
                except (BadLine, IndexError) as e:
                    msg = str(e) if isinstance(e, BadLine) else "line ends early"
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
    _apply_laser_max(out, strict)
    return out


def _apply_laser_max(clog: CarmenLog, strict: bool) -> None:
    """Set ``range_max_m`` of the FLASER/RLASER records from their PARAM (see the module docstring)."""
    for kind, name in LASER_MAX_PARAMS.items():
        p = clog.params.get(name)
        if p is None:
            continue
        try:
            v = float(p.value)
        except ValueError:
            v = float("nan")
        if not (math.isfinite(v) and v > 0):
            msg = f"PARAM {name}: expected a positive range in metres, got {p.value!r}"
            if strict:
                raise LogFormatError(f"{clog.path}:{p.line_no}: {msg}")
            log.warning("%s:%d: ignoring %s", clog.path, p.line_no, msg)
            clog.skipped.append((p.line_no, msg))
            continue
        v32 = float(np.float32(v))
        for r in clog.lasers:
            if r.kind == kind:
                r.range_max_m = v32


def _fmt(v: float) -> str:
    return f"{v:.6g}" if abs(v) < 1e5 else f"{v:.6f}"


def write_carmen(path, lasers: list[LaserRecord], odom: list[OdomRecord] = (), params: dict | None = None) -> Path:
    """Write FLASER/RLASER and ODOM records as a CARMEN log (atomically), merged by ipc stamp.

    ROBOTLASER/RAWLASER records are written as FLASER lines (their geometry is then the FLASER
    convention of :func:`flaser_angles`). NaN ranges are written as ``nan``. ``params`` (name ->
    value) are written first as ``PARAM name value`` lines (e.g. ``robot_front_laser_max``).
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
    head = [f"PARAM {k} {v} 0.000000 hybridloc 0.000000" for k, v in (params or {}).items()]
    return atomic_write_text(path, "".join(s + "\n" for s in head + [s for _, s in items]))
