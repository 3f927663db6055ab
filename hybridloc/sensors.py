"""Sensor descriptions and the Scan contract (DESIGN.md section 3).

A :class:`LidarSpec` describes a 2D LiDAR (beam geometry, range limits, mounting pose on the
robot). A :class:`Scan` is one LaserScan-like measurement. A range that is NaN, ±inf,
``<= range_min`` or ``>= range_max`` is "no return".
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from hybridloc.errors import ConfigError, InputError

__all__ = ["LidarSpec", "Scan", "CameraSpec", "valid_returns", "check_scan", "as_scan", "as_odometry", "ODOM_MAX_M"]

#: |x|, |y| of an odometry pose beyond this (m) make it invalid: float64 steps lose precision there.
ODOM_MAX_M = 1e9


@dataclass(frozen=True)
class LidarSpec:
    """Geometry of a 2D LiDAR.

    Defaults are the paper's SLAMTEC RPLiDAR A1M8: 360°, 0.313° steps (1150 beams), 12 m range,
    8 Hz.

    Attributes:
        num_beams: B, beams per scan.
        angle_min_rad: angle of beam 0 in the sensor frame (rad).
        angle_increment_rad: angle between consecutive beams (rad).
        range_min_m / range_max_m: valid range interval (m); outside it is "no return".
        mount_pose: (x, y, theta) of the sensor in the robot (base) frame (m, m, rad).
        rate_hz: scan rate.
    """

    num_beams: int = 1150
    angle_min_rad: float = -np.pi
    angle_increment_rad: float = 2.0 * np.pi / 1150
    range_min_m: float = 0.15
    range_max_m: float = 12.0
    mount_pose: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rate_hz: float = 8.0

    def __post_init__(self):
        if int(self.num_beams) <= 0:
            raise ConfigError(f"lidar.num_beams must be > 0, got {self.num_beams}")
        if not (np.isfinite(self.range_max_m) and self.range_max_m > self.range_min_m >= 0):
            raise ConfigError(
                f"lidar.range_min_m/range_max_m must satisfy 0 <= min < max, got "
                f"{self.range_min_m}, {self.range_max_m}"
            )
        if not np.isfinite(self.angle_increment_rad) or self.angle_increment_rad == 0:
            raise ConfigError(f"lidar.angle_increment_rad must be finite and non-zero, got "
                              f"{self.angle_increment_rad}")
        if len(self.mount_pose) != 3 or not np.all(np.isfinite(self.mount_pose)):
            raise ConfigError(f"lidar.mount_pose must be 3 finite numbers, got {self.mount_pose}")
        object.__setattr__(self, "num_beams", int(self.num_beams))
        object.__setattr__(self, "mount_pose", tuple(float(v) for v in self.mount_pose))

    @property
    def angles(self) -> np.ndarray:
        """Beam angles (B,) in the sensor frame (rad)."""
        return self.angle_min_rad + self.angle_increment_rad * np.arange(self.num_beams)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["mount_pose"] = list(self.mount_pose)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> LidarSpec:
        if not isinstance(d, dict):
            raise ConfigError(f"lidar: expected a mapping of fields, got {type(d).__name__}")
        try:
            return cls(**{k: (tuple(v) if k == "mount_pose" else v) for k, v in d.items()})
        except (TypeError, ValueError) as e:
            raise ConfigError(f"lidar: {e}") from None


@dataclass(frozen=True)
class CameraSpec:
    """A pinhole RGB camera. Defaults: 320 × 240 px, about 69° horizontal field of view.

    Attributes:
        width_px, height_px: image size.
        hfov_rad: horizontal field of view (rad).
        height_m: optical centre above the floor (m).
        mount_pose: (x, y, theta) of the camera in the robot frame.
    """

    width_px: int = 320
    height_px: int = 240
    hfov_rad: float = float(np.deg2rad(69.0))
    height_m: float = 1.0
    mount_pose: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self):
        if int(self.width_px) <= 0 or int(self.height_px) <= 0:
            raise ConfigError(f"camera width_px/height_px must be > 0, got {self.width_px}x{self.height_px}")
        if not 0 < self.hfov_rad < np.pi:
            raise ConfigError(f"camera.hfov_rad must be in (0, pi), got {self.hfov_rad}")
        object.__setattr__(self, "width_px", int(self.width_px))
        object.__setattr__(self, "height_px", int(self.height_px))
        object.__setattr__(self, "mount_pose", tuple(float(v) for v in self.mount_pose))

    @property
    def shape(self) -> tuple[int, int, int]:
        """Image shape (H, W, 3)."""
        return (self.height_px, self.width_px, 3)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["mount_pose"] = list(self.mount_pose)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> CameraSpec:
        if not isinstance(d, dict):
            raise ConfigError(f"camera: expected a mapping of fields, got {type(d).__name__}")
        try:
            return cls(**{k: (tuple(v) if k == "mount_pose" else v) for k, v in d.items()})
        except (TypeError, ValueError) as e:
            raise ConfigError(f"camera: {e}") from None


def valid_returns(ranges: np.ndarray, range_min_m: float, range_max_m: float) -> np.ndarray:
    """Boolean mask of beams with a return: finite and strictly inside (range_min, range_max)."""
    r = np.asarray(ranges)
    with np.errstate(invalid="ignore"):
        return np.isfinite(r) & (r > range_min_m) & (r < range_max_m)


@dataclass
class Scan:
    """One 2D LiDAR measurement (a sensor_msgs/LaserScan without the ROS).

    Attributes:
        ranges: (B,) float32 ranges in metres; NaN/±inf/out-of-interval mean "no return".
        angle_min: angle of beam 0 (rad), angle_increment: step (rad).
        range_min, range_max: valid interval (m).
        stamp: time (s) or None.
    """

    ranges: np.ndarray
    angle_min: float
    angle_increment: float
    range_min: float
    range_max: float
    stamp: float | None = None
    _valid: np.ndarray | None = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        r = np.asarray(self.ranges)
        if r.ndim != 1 or r.size == 0:
            raise InputError(f"scan.ranges: expected a non-empty 1-D array, got shape {r.shape}")
        if not np.issubdtype(r.dtype, np.number) or np.issubdtype(r.dtype, np.complexfloating):
            raise InputError(f"scan.ranges: expected real numbers, got dtype {r.dtype}")
        self.ranges = r.astype(np.float32, copy=False)

    @classmethod
    def from_spec(cls, ranges, spec: LidarSpec, stamp: float | None = None) -> Scan:
        """Build a Scan for the sensor ``spec``; raise InputError if the beam count differs."""
        r = np.asarray(ranges)
        if r.ndim != 1 or r.shape[0] != spec.num_beams:
            raise InputError(f"scan.ranges: expected {spec.num_beams} beams for this sensor, got shape {r.shape}")
        return cls(r, spec.angle_min_rad, spec.angle_increment_rad, spec.range_min_m, spec.range_max_m, stamp)

    @property
    def num_beams(self) -> int:
        return int(self.ranges.shape[0])

    @property
    def angles(self) -> np.ndarray:
        """Beam angles (B,) in the sensor frame (rad)."""
        return self.angle_min + self.angle_increment * np.arange(self.num_beams)

    @property
    def valid(self) -> np.ndarray:
        """(B,) bool: beams with a return."""
        if self._valid is None:
            self._valid = valid_returns(self.ranges, self.range_min, self.range_max)
        return self._valid


def check_scan(scan, lidar: LidarSpec | None) -> Scan:
    """``scan`` itself if it is a :class:`Scan` with the beam count of ``lidar`` (any count without one).

    Raises InputError naming the field otherwise.
    """
    if not isinstance(scan, Scan):
        raise InputError(f"scan: expected a hybridloc.sensors.Scan, got {type(scan).__name__}")
    if lidar is not None and scan.num_beams != lidar.num_beams:
        raise InputError(f"scan.ranges: {scan.num_beams} beams, but this sensor has {lidar.num_beams} beams")
    return scan


def as_scan(scan, lidar: LidarSpec) -> Scan:
    """A :class:`Scan` from a Scan or from ranges (B,) of the sensor ``lidar`` (InputError on a mismatch)."""
    if isinstance(scan, Scan):
        return check_scan(scan, lidar)
    return Scan.from_spec(scan, lidar)


def as_odometry(odom) -> np.ndarray | None:
    """A cumulative odometry pose as a (3,) float64 array, or None when it is not usable (a NaN / inf
    entry, or |x| or |y| above :data:`ODOM_MAX_M`). Anything that is not 3 numbers is an InputError."""
    try:
        o = np.asarray(odom, dtype=np.float64) if odom is not None else None
    except (TypeError, ValueError):
        raise InputError(f"odom: expected 3 numbers (x, y, theta), got {odom!r:.80}") from None
    if o is None or o.shape != (3,):
        raise InputError(f"odom: expected a (3,) pose (x, y, theta), got {None if o is None else o.shape}")
    if not np.all(np.isfinite(o)) or np.max(np.abs(o[:2])) > ODOM_MAX_M:
        return None
    return o
