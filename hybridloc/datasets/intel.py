"""The Intel Research Lab data: the raw bag joined with the gmapping-corrected CARMEN log.

The data come as a raw bag (13,631 scans with ipc stamps, raw odometry) and a gmapping-corrected
CARMEN log (910 ``FLASER`` scans with corrected poses but relative stamps and re-based odometry).
:func:`build_intel` joins them (:mod:`hybridloc.datasets.groundtruth`) into a :class:`RealLog`
with dense ground truth; :func:`import_intel` writes that as one sequence (``hybridloc import
--corrected-log``). See ``docs/real_data.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hybridloc.datasets.groundtruth import (
    DEFAULT_ROT_WEIGHT_M_PER_RAD,
    clean_odometry,
    dense_ground_truth,
    match_scans,
)
from hybridloc.errors import LogFormatError
from hybridloc.formats.carmen import NO_RETURN_CARMEN_M, flaser_angles, read_carmen
from hybridloc.formats.convert import LogFrames, existing_log, write_frames
from hybridloc.formats.rosbag import read_bag
from hybridloc.geometry import poses_at
from hybridloc.sensors import LidarSpec

__all__ = ["RealLog", "build_intel", "intel_frames", "import_intel"]


@dataclass
class RealLog:
    """A raw log joined with its corrected key frames (arrays ready for a hybridloc sequence).

    Attributes:
        stamps: (N,) ipc stamps of the raw scans (s); ranges: (N, B) float32.
        odom: (N, 3) raw odometry at the scan stamps; gt: (N, 3) dense ground truth;
        gt_inside: (N,) bool, false for scans extrapolated beyond the first/last key frame.
        key_idx: (K,) indices of the key (corrected) scans, sorted; key_poses: (K, 3) their corrected poses.
        lidar: the LidarSpec used; meta: provenance for the sequence header.
        angle_min: (N,) angle of beam 0 of each scan (rad) where it varies (ranges padded with NaN), or None.
    """

    stamps: np.ndarray
    ranges: np.ndarray
    odom: np.ndarray
    gt: np.ndarray
    gt_inside: np.ndarray
    key_idx: np.ndarray
    key_poses: np.ndarray
    lidar: LidarSpec
    meta: dict = field(default_factory=dict)
    angle_min: np.ndarray | None = None


def build_intel(bag_path, corrected_log_path, angle_increment_rad: float | None = None,
                range_max_m: float | None = None,
                rot_weight_m_per_rad: float = DEFAULT_ROT_WEIGHT_M_PER_RAD, clean_odom: bool = False,
                progress: bool = False) -> RealLog:
    """Join a raw bag with a gmapping-corrected CARMEN log (e.g. the Intel Research Lab data).

    Args:
        bag_path: raw bag (scans with ipc stamps, raw odometry).
        corrected_log_path: corrected CARMEN log whose FLASER poses are the ground truth.
        angle_increment_rad: beam step to record in the LidarSpec. None: the corrected log's
            FLASER convention (pi/180 for 180 beams, the geometry gmapping used to correct the
            poses), which the bag's own header (pi/179) contradicts; see docs/real_data.md.
        range_max_m: "no return" threshold; None: the smaller of the bag's range_max and 81.83 m.
        rot_weight_m_per_rad: see :func:`~hybridloc.datasets.groundtruth.dense_ground_truth`.
        clean_odom: drop out-of-order odometry messages first (:func:`~.groundtruth.clean_odometry`). Off by default:
            on the Intel data it drops 234 of 26,915 messages but makes the dense ground truth
            slightly worse on the relations (0.0437 m against 0.0424 m).
    """
    bag = read_bag(bag_path, progress=progress)
    if bag.lidar is None or bag.odom_stamps.size == 0:
        raise LogFormatError(f"{bag_path}: needs a LaserScan and an Odometry topic")
    clog = read_carmen(corrected_log_path, kinds=("FLASER",))
    arr = clog.laser_arrays("FLASER")
    if arr["ranges"].shape[0] == 0:
        raise LogFormatError(f"{corrected_log_path}: no FLASER lines")
    if arr["ranges"].shape[1] != bag.lidar.num_beams:
        raise LogFormatError(f"{corrected_log_path}: FLASER has {arr['ranges'].shape[1]} beams, the bag's scans "
                             f"{bag.lidar.num_beams}")
    idx = match_scans(arr["ranges"], bag.ranges)
    order = np.argsort(idx, kind="stable")
    if np.any(np.diff(idx[order]) == 0):
        raise LogFormatError(f"{corrected_log_path}: two corrected scans match the same raw scan")
    key_idx, key_poses = idx[order], arr["laser_poses"][order]
    ot, op = clean_odometry(bag.odom_stamps, bag.odom_poses) if clean_odom else (bag.odom_stamps, bag.odom_poses)
    odom = poses_at(ot, op, bag.scan_stamps)
    gt, inside = dense_ground_truth(key_idx, key_poses, odom, bag.scan_stamps, rot_weight_m_per_rad)
    a0, da = flaser_angles(bag.lidar.num_beams)
    if angle_increment_rad is not None:
        da = float(angle_increment_rad)
    rmax = min(bag.lidar.range_max_m, NO_RETURN_CARMEN_M) if range_max_m is None else float(range_max_m)
    lidar = LidarSpec(num_beams=bag.lidar.num_beams, angle_min_rad=a0, angle_increment_rad=da,
                      range_min_m=bag.lidar.range_min_m, range_max_m=rmax, mount_pose=bag.lidar.mount_pose,
                      rate_hz=bag.lidar.rate_hz)
    meta = {
        "source": "real",
        "bag": str(bag_path),
        "corrected_log": str(corrected_log_path),
        "gt": "dense: corrected key frames + raw odometry, correction distributed along the path",
        "num_key_frames": int(key_idx.shape[0]),
        "gt_inside_first_last": [int(key_idx[0]), int(key_idx[-1])],
        "bag_angle_increment_rad": float(bag.lidar.angle_increment_rad),
        "rot_weight_m_per_rad": float(rot_weight_m_per_rad),
        "odom_messages_dropped_out_of_order": int(bag.odom_stamps.shape[0] - ot.shape[0]),
    }
    return RealLog(bag.scan_stamps, bag.ranges, odom, gt, inside, key_idx, key_poses, lidar, meta)


def intel_frames(rl: RealLog, keyframes_only: bool = False) -> LogFrames:
    """The frames of a joined log (Intel's, or one from relations): every scan with its dense ground
    truth, or with ``keyframes_only`` only the key scans with their corrected poses (``meta`` records which)."""
    sel = rl.key_idx if keyframes_only else np.arange(rl.stamps.shape[0])
    g = rl.key_poses if keyframes_only else rl.gt[sel]
    meta = dict(rl.meta, keyframes_only=bool(keyframes_only))
    a0 = None if rl.angle_min is None else rl.angle_min[sel]
    return LogFrames(rl.stamps[sel], rl.ranges[sel], rl.odom[sel], g, rl.lidar, meta=meta, angle_min=a0)


def import_intel(bag_path, corrected_log_path, out_path, keyframes_only: bool = False, map_yaml=None,
                 angle_increment_rad: float | None = None, progress: bool = False):
    """Join a raw bag with a corrected CARMEN log (:func:`build_intel`) and write one sequence at
    ``out_path`` (:func:`intel_frames`); returns its :class:`~hybridloc.formats.sequence.SequenceReader`."""
    bag_path = existing_log(bag_path)
    rl = build_intel(bag_path, corrected_log_path, angle_increment_rad=angle_increment_rad, progress=progress)
    return write_frames(out_path, intel_frames(rl, keyframes_only), map_yaml, progress)
