"""Robot logs -> hybridloc sequences: one CARMEN log or ROS bag becomes one sequence (conversion only).

* :func:`carmen_frames`: one frame per ``laser_kind`` line (sorted by ipc stamp); odometry is the
  robot pose the laser line carries; with ``corrected=True`` the laser pose (first pose triple) is
  the ground truth (gmapping-corrected logs), otherwise there is none.
* :func:`bag_frames`: one frame per LaserScan; odometry interpolated at the scan stamps
  (:func:`hybridloc.geometry.poses_at`); images (if the bag has an image topic) are the nearest
  within ``image_tolerance_s`` (frames without one are dropped). Scans whose beam count or start
  angle varies keep each message's ``angle_min`` (``LogFrames.angle_min``, a version-2 sequence)
  and are padded to the largest beam count with NaN (no return).
* :func:`write_frames` writes such :class:`LogFrames` as a sequence; :func:`import_log` does all of it.

Joining a bag with a corrected log (dense ground truth for every scan) is a dataset builder, not a
format: :func:`hybridloc.datasets.import_intel`.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hybridloc.errors import LogFormatError
from hybridloc.formats.sequence import SequenceReader, SequenceWriter, read_sequence
from hybridloc.geometry import poses_at
from hybridloc.sensors import CameraSpec, LidarSpec

__all__ = ["LogFrames", "is_bag", "existing_log", "carmen_frames", "bag_frames", "write_frames", "import_log"]


@dataclass
class LogFrames:
    """The frames of one log in the canonical layout, ready for :func:`write_frames`.

    Attributes:
        times: (F,) stamps (s), non-decreasing; ranges: (F, B) float32 (m); odom: (F, 3) odometry poses.
        gt: (F, 3) ground-truth poses or None; images: (F, H, W, 3) uint8 RGB or None.
        lidar: the LidarSpec; camera: the CameraSpec (with images) or None; meta: provenance for the header.
        angle_min: (F,) angle of beam 0 of each frame (rad), or None (every frame the LidarSpec's).
    """

    times: np.ndarray
    ranges: np.ndarray
    odom: np.ndarray
    gt: np.ndarray | None
    lidar: LidarSpec
    camera: CameraSpec | None = None
    images: np.ndarray | None = None
    meta: dict = field(default_factory=dict)
    angle_min: np.ndarray | None = None


def is_bag(path) -> bool:
    """True if ``path`` is a ROS 2 bag folder (with ``metadata.yaml``), a ``.bag``/``.db3``/``.mcap``
    file, or a file that starts with the ROS 1 bag magic ``#ROSBAG V2.0``; else (e.g. a CARMEN log) False."""
    p = Path(path)
    if p.is_dir():
        return (p / "metadata.yaml").is_file()
    if p.suffix in (".bag", ".db3", ".mcap"):
        return True
    try:
        with open(p, "rb") as f:
            return f.read(13) == b"#ROSBAG V2.0\n"
    except OSError:
        return False


def existing_log(path) -> Path:
    """``path`` as a Path; LogFormatError naming it if there is nothing there."""
    p = Path(path)
    if not p.exists():
        raise LogFormatError(f"{p}: log or bag not found")
    return p


def carmen_frames(log_path, laser_kind: str = "FLASER", corrected: bool = False, strict: bool = True,
                  angle_increment_rad: float | None = None) -> LogFrames:
    """Frames of a CARMEN log (see the module docstring); ``angle_increment_rad`` overrides the beam step."""
    from hybridloc.formats.carmen import read_carmen

    clog = read_carmen(log_path, strict=strict)
    if not clog.laser(laser_kind):
        raise LogFormatError(f"{log_path}: no {laser_kind} lines")
    arr = clog.laser_arrays(laser_kind)
    order = np.argsort(arr["stamps"], kind="stable")
    t, r = arr["stamps"][order], arr["ranges"][order]
    o = arr["robot_poses"][order]
    if np.any(~np.isfinite(o)):
        raise LogFormatError(f"{log_path}: {laser_kind} lines carry no robot pose; cannot give odometry")
    g = arr["laser_poses"][order] if corrected else None
    lidar = clog.lidar_spec(laser_kind)
    if angle_increment_rad is not None:
        lidar = dataclasses.replace(lidar, angle_increment_rad=float(angle_increment_rad))
    meta = {"source": "real", "carmen_log": str(log_path), "laser_kind": laser_kind,
            "corrected": bool(corrected), "skipped_lines": len(clog.skipped)}
    return LogFrames(t, r, o, g, lidar, meta=meta)


def bag_frames(log_path, scan_topic: str | None = None, odom_topic: str | None = None,
               image_topic: str | None = None, camera_hfov_rad: float | None = None,
               image_tolerance_s: float = 0.05, progress: bool = False) -> LogFrames:
    """Frames of a ROS bag (see the module docstring); odometry from ``/odom`` or else the
    ``odom -> base_link`` tf; ``camera_hfov_rad`` is recorded in the CameraSpec of an image topic."""
    from hybridloc.formats.rosbag import read_bag

    bag = read_bag(log_path, scan_topic, odom_topic, image_topic, progress=progress)
    if bag.lidar is None:
        raise LogFormatError(f"{log_path}: no sensor_msgs/LaserScan topic (topics: {bag.topics})")
    if bag.odom_stamps.size == 0:
        if ("odom", "base_link") not in bag.tf:
            raise LogFormatError(f"{log_path}: no nav_msgs/Odometry topic and no odom->base_link tf")
        bag.odom_stamps, bag.odom_poses = bag.tf[("odom", "base_link")]
    t, r = bag.scan_stamps, bag.ranges
    o = poses_at(bag.odom_stamps, bag.odom_poses, t)
    frames = LogFrames(t, r, o, None, bag.lidar, meta={"source": "real", "bag": str(log_path)},
                       angle_min=bag.scan_angle_min)
    if bag.scan_num_beams is not None:
        frames.meta["beams_per_scan"] = sorted(int(b) for b in set(bag.scan_num_beams.tolist()))
    if bag.images is None:
        return frames
    j = np.clip(np.searchsorted(bag.image_stamps, t), 1, max(1, bag.image_stamps.size - 1))
    cand = np.stack([j - 1, np.minimum(j, bag.image_stamps.size - 1)], -1)
    d = np.abs(bag.image_stamps[cand] - t[:, None])
    best = cand[np.arange(t.size), np.argmin(d, axis=1)]
    keep = d.min(axis=1) <= image_tolerance_s
    if not keep.any():
        raise LogFormatError(f"{log_path}: no image within {image_tolerance_s} s of any scan")
    frames.times, frames.ranges, frames.odom = t[keep], r[keep], o[keep]
    if frames.angle_min is not None:
        frames.angle_min = frames.angle_min[keep]
    frames.images = bag.images[best[keep]]
    h, w = frames.images.shape[1:3]
    frames.camera = CameraSpec(width_px=w, height_px=h,
                               **({} if camera_hfov_rad is None else {"hfov_rad": camera_hfov_rad}))
    frames.meta["dropped_scans_without_image"] = int((~keep).sum())
    return frames


def write_frames(out_path, frames: LogFrames, map_yaml=None, progress: bool = False) -> SequenceReader:
    """Write ``frames`` as a sequence at ``out_path`` (atomically, one frame at a time); returns its reader.

    ``map_yaml``: the map_server YAML the sequence belongs to (stored in the header), or None.
    """
    f = frames
    with SequenceWriter(out_path, f.lidar, f.camera, map_yaml, f.meta) as w:
        it = range(len(f.times))
        if progress:
            from tqdm import tqdm

            it = tqdm(it, desc=f"write {Path(out_path).name}", unit="frame")
        for i in it:
            w.append(f.times[i], f.ranges[i], f.odom[i], None if f.gt is None else f.gt[i],
                     None if f.images is None else f.images[i], None if f.angle_min is None else f.angle_min[i])
    return read_sequence(out_path)


def import_log(log_path, out_path, map_yaml=None, laser_kind: str = "FLASER", corrected: bool = False,
               strict: bool = True, scan_topic: str | None = None, odom_topic: str | None = None,
               image_topic: str | None = None, camera_hfov_rad: float | None = None,
               image_tolerance_s: float = 0.05, angle_increment_rad: float | None = None,
               progress: bool = False) -> SequenceReader:
    """Turn a CARMEN log or a ROS bag into a hybridloc sequence at ``out_path``; returns its reader.

    A bag (:func:`is_bag`) goes through :func:`bag_frames` (the topic, camera and image arguments),
    anything else through :func:`carmen_frames` (``laser_kind``, ``corrected``, ``strict``,
    ``angle_increment_rad``; the bag path does not use the latter).
    """
    log_path = existing_log(log_path)
    if is_bag(log_path):
        frames = bag_frames(log_path, scan_topic, odom_topic, image_topic, camera_hfov_rad, image_tolerance_s,
                            progress)
    else:
        frames = carmen_frames(log_path, laser_kind, corrected, strict, angle_increment_rad)
    return write_frames(out_path, frames, map_yaml, progress)
