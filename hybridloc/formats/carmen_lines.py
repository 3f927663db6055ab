"""CARMEN log lines: the record types and one parser per message (used by :mod:`hybridloc.formats.carmen`).

Each parser takes the white-space tokens of one line and its 1-based number and returns a record,
or raises :class:`BadLine` with the field at fault (the reader adds the file and line).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["LaserRecord", "OdomRecord", "ParamRecord", "BadLine", "PARSERS", "flaser_angles", "parse_param"]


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
        range_max_m: maximum range (m); ROBOTLASER1/RAWLASER give it, FLASER/RLASER only through a
            ``PARAM robot_front_laser_max`` / ``robot_rear_laser_max`` (else NaN).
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
class ParamRecord:
    """One ``PARAM name value ...`` line: the parameter's name and value (as written) and its line."""

    name: str
    value: str
    line_no: int


class BadLine(Exception):
    """A malformed line of a known message type (the message names the field)."""


def _f(tok: str, what: str) -> float:
    try:
        return float(tok)
    except ValueError:
        raise BadLine(f"field '{what}' is not a number: {tok!r}") from None


def _i(tok: str, what: str) -> int:
    try:
        v = int(tok)
    except ValueError:
        raise BadLine(f"field '{what}' is not an integer: {tok!r}") from None
    if v < 0:
        raise BadLine(f"field '{what}' is negative: {v}")
    return v


def _ranges(toks: list[str], start: int, n: int) -> np.ndarray:
    if len(toks) < start + n:
        raise BadLine(f"expected {n} range readings, line has only {max(0, len(toks) - start)} fields left")
    try:
        r = np.array(toks[start:start + n], dtype=np.float64)
    except ValueError:
        bad = next(t for t in toks[start:start + n] if not _isnum(t))
        raise BadLine(f"range reading is not a number: {bad!r}") from None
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
        raise BadLine(f"field '{what}' is not finite: {p.tolist()}")
    return p


def _tail(toks: list[str], i: int, kind: str) -> tuple[float, str, float]:
    """ipc_timestamp ipc_hostname logger_timestamp starting at index i (exactly 3 fields left)."""
    if len(toks) - i != 3:
        raise BadLine(f"{kind}: expected 3 trailing fields (ipc_timestamp ipc_hostname logger_timestamp), "
                   f"got {len(toks) - i}")
    ts = _f(toks[i], "ipc_timestamp")
    lts = _f(toks[i + 2], "logger_timestamp")
    if not (math.isfinite(ts) and math.isfinite(lts)):
        raise BadLine("timestamp is not finite")
    return ts, toks[i + 1], lts


def _parse_flaser(toks, line_no):
    n = _i(toks[1], "num_readings") if len(toks) > 1 else None
    if n is None:
        raise BadLine("missing num_readings")
    r = _ranges(toks, 2, n)
    i = 2 + n
    if len(toks) < i + 6:
        raise BadLine(f"expected the pose x y theta odom_x odom_y odom_theta after {n} ranges")
    lp = _pose(toks, i, "x y theta")
    rp = _pose(toks, i + 3, "odom")
    ts, host, lts = _tail(toks, i + 6, toks[0])
    a0, da = flaser_angles(n)
    return LaserRecord(toks[0], r, a0, da, float("nan"), lp, rp, ts, lts, host, line_no)


def _parse_raw_header(toks):
    if len(toks) < 9:
        raise BadLine("expected laser_type start_angle field_of_view angular_resolution maximum_range accuracy "
                   "remission_mode num_readings")
    a0 = _f(toks[2], "start_angle")
    res = _f(toks[4], "angular_resolution")
    rmax = _f(toks[5], "maximum_range")
    if not (math.isfinite(a0) and math.isfinite(res) and res != 0):
        raise BadLine(f"bad beam geometry start_angle={toks[2]} angular_resolution={toks[4]}")
    n = _i(toks[8], "num_readings")
    r = _ranges(toks, 9, n)
    i = 9 + n
    if len(toks) <= i:
        raise BadLine("missing num_remissions")
    m = _i(toks[i], "num_remissions")
    i += 1 + m
    if len(toks) < i:
        raise BadLine(f"expected {m} remission values")
    return a0, res, rmax, r, i


def _parse_robotlaser(toks, line_no):
    a0, res, rmax, r, i = _parse_raw_header(toks)
    if len(toks) < i + 11:
        raise BadLine("expected laser_pose robot_pose laser_tv laser_rv forward_safety_dist side_safety_dist "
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
        raise BadLine(f"ODOM: expected 10 fields (ODOM x y theta tv rv accel ipc_timestamp ipc_hostname "
                   f"logger_timestamp), got {len(toks)}")
    p = _pose(toks, 1, "x y theta")
    tv, rv, acc = (_f(toks[4], "tv"), _f(toks[5], "rv"), _f(toks[6], "accel"))
    ts, host, lts = _tail(toks, 7, "ODOM")
    return OdomRecord(p, tv, rv, acc, ts, lts, host, line_no)


PARSERS = {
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


def parse_param(toks: list[str], line_no: int) -> ParamRecord | None:
    """``PARAM name value [ipc_timestamp ipc_hostname logger_timestamp]``; None if the line has no value."""
    if len(toks) < 3:
        return None
    return ParamRecord(toks[1], toks[2], line_no)
