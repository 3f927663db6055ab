"""Real robot data: matching corrected scans to raw scans, odometry at scan stamps, dense ground truth.

The Intel Research Lab data come as a raw bag (13,631 scans with ipc stamps, raw odometry) and a
gmapping-corrected CARMEN log (910 ``FLASER`` scans with corrected poses but relative stamps and
re-based odometry). This module joins them:

1. :func:`match_scans` finds, for each corrected scan, the one raw scan with identical ranges
   (compared after rounding to the log's 0.01 m precision): that gives each corrected pose its
   ipc stamp and its raw odometry.
2. :func:`odom_at` interpolates the raw odometry at the scan stamps.
3. :func:`dense_ground_truth` gives every raw scan a ground-truth pose by following the raw
   odometry from the previous corrected key frame and distributing the correction that the next
   key frame reveals along the way (see its docstring).
4. :func:`build_intel` does all of it for a bag + corrected log, returning arrays ready for a
   hybridloc sequence; :func:`keyframe_holdout_error` measures the interpolation error on key
   frames that were left out.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import numpy as np

from hybridloc.errors import InputError, LogFormatError
from hybridloc.geometry import angle_diff, as_poses, compose, relative, wrap_angle

__all__ = [
    "match_scans",
    "odom_at",
    "clean_odometry",
    "dense_ground_truth",
    "RealLog",
    "build_intel",
    "keyframe_holdout_error",
    "DEFAULT_ROT_WEIGHT_M_PER_RAD",
    "import_log",
    "write_real_dataset",
]

log = logging.getLogger(__name__)

#: Weight of rotation against translation when distributing a correction along the path (m per rad).
DEFAULT_ROT_WEIGHT_M_PER_RAD = 0.5


def match_scans(key_ranges, raw_ranges, decimals: int = 2, no_return_m: float | None = 81.83) -> np.ndarray:
    """Index of the raw scan whose ranges equal each key scan's ranges.

    Args:
        key_ranges: (K, B) ranges of the key (e.g. corrected) scans (m).
        raw_ranges: (N, B) ranges of all raw scans (m).
        decimals: ranges are compared after rounding to this many decimals (CARMEN logs print 0.01 m).
        no_return_m: ranges at or above this (and non-finite ones) compare equal to each other
            (None: compare them as they are).

    Returns:
        (K,) int64 indices into raw_ranges.

    Raises:
        LogFormatError if a key scan matches no raw scan, or several raw scans that differ in
        nothing (ambiguous), naming the key scan indices.
    """
    kr = np.asarray(key_ranges, dtype=np.float64)
    rr = np.asarray(raw_ranges, dtype=np.float64)
    if kr.ndim != 2 or rr.ndim != 2 or kr.shape[1] != rr.shape[1]:
        raise InputError(f"match_scans: expected (K, B) and (N, B) ranges with the same B, got {kr.shape}, {rr.shape}")

    def canon(a):
        a = np.round(a, decimals)
        bad = ~np.isfinite(a)
        if no_return_m is not None:
            bad |= a >= no_return_m
        a[bad] = -1.0
        return a + 0.0  # -0.0 -> 0.0

    table: dict[bytes, list[int]] = {}
    for i, row in enumerate(canon(rr)):
        table.setdefault(row.tobytes(), []).append(i)
    out = np.empty(kr.shape[0], dtype=np.int64)
    missing, ambiguous = [], []
    for k, row in enumerate(canon(kr)):
        hits = table.get(row.tobytes(), [])
        if len(hits) == 1:
            out[k] = hits[0]
        elif not hits:
            missing.append(k)
        else:
            ambiguous.append(k)
    if missing or ambiguous:
        raise LogFormatError(
            f"match_scans: {len(missing)} key scan(s) match no raw scan (first: {missing[:5]}), "
            f"{len(ambiguous)} match several (first: {ambiguous[:5]})"
        )
    return out


def odom_at(odom_stamps, odom_poses, query) -> np.ndarray:
    """Odometry poses (K, 3) at stamps ``query`` (K,), linear interpolation (angle on the shorter arc).

    Queries before the first / after the last odometry stamp get the first / last pose.
    """
    t = np.asarray(odom_stamps, dtype=np.float64).reshape(-1)
    p = as_poses(odom_poses).reshape(-1, 3)
    q = np.asarray(query, dtype=np.float64).reshape(-1)
    if t.shape[0] != p.shape[0] or t.shape[0] == 0:
        raise InputError(f"odom_at: need matching non-empty stamps and poses, got {t.shape[0]} and {p.shape[0]}")
    if np.any(np.diff(t) < 0):
        raise InputError("odom_at: odometry stamps must be sorted ascending")
    j = np.clip(np.searchsorted(t, q, side="right"), 1, max(1, t.shape[0] - 1))
    if t.shape[0] == 1:
        return np.repeat(p, q.shape[0], axis=0)
    lo, hi = j - 1, j
    span = t[hi] - t[lo]
    a = np.clip(np.where(span > 0, (q - t[lo]) / np.where(span > 0, span, 1.0), 0.0), 0.0, 1.0)
    xy = p[lo, :2] + a[:, None] * (p[hi, :2] - p[lo, :2])
    th = wrap_angle(p[lo, 2] + a * angle_diff(p[hi, 2], p[lo, 2]))
    return np.column_stack([xy, th])


def clean_odometry(stamps, poses, spike_m: float = 0.1, max_rounds: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """Drop out-of-order odometry messages: ``(stamps (M',), poses (M', 3))``.

    The Intel bag's ``/odom`` carries receive (ipc) stamps that arrive in bursts, so about 1 % of
    the messages sit out of order: the pose jumps back by decimetres and forward again. A message
    k is such a spike if the path through it is longer than the direct step from k-1 to k+1 by
    more than ``spike_m`` (m); spikes are removed (repeatedly, up to ``max_rounds``).
    """
    t = np.asarray(stamps, dtype=np.float64).reshape(-1)
    p = as_poses(poses).reshape(-1, 3)
    keep = np.ones(t.shape[0], dtype=bool)
    for _ in range(max_rounds):
        idx = np.nonzero(keep)[0]
        if idx.size < 3:
            break
        q = p[idx]
        a, c, ac = relative(q[:-2], q[1:-1]), relative(q[1:-1], q[2:]), relative(q[:-2], q[2:])
        detour = np.hypot(a[:, 0], a[:, 1]) + np.hypot(c[:, 0], c[:, 1]) - np.hypot(ac[:, 0], ac[:, 1])
        spikes = np.nonzero(detour > spike_m)[0] + 1
        if spikes.size == 0:
            break
        keep[idx[spikes]] = False
    return t[keep], p[keep]


def _path_param(odom: np.ndarray, rot_weight: float) -> np.ndarray:
    """Cumulative motion s (N,) along odometry poses: Σ (‖Δxy‖ + w·|Δθ|)."""
    d = relative(odom[:-1], odom[1:]) if odom.shape[0] > 1 else np.zeros((0, 3))
    step = np.hypot(d[:, 0], d[:, 1]) + rot_weight * np.abs(d[:, 2])
    return np.concatenate([[0.0], np.cumsum(step)])


def dense_ground_truth(key_idx, key_poses, odom, stamps=None,
                       rot_weight_m_per_rad: float = DEFAULT_ROT_WEIGHT_M_PER_RAD) -> tuple[np.ndarray, np.ndarray]:
    """Ground truth for every scan from corrected key frames and raw odometry.

    For scans i between consecutive key frames a < b (scan indices) with corrected poses A, B and
    odometry poses o_a, o_i, o_b:

    * dead reckoning from A: P_i = A ⊕ (⊖o_a ⊕ o_i), so P_a = A;
    * the correction the next key frame reveals, in the frame of the predicted P_b:
      D = ⊖P_b ⊕ B (small: what odometry got wrong over the gap);
    * distribute it along the path: gt_i = P_i ⊕ (s_i · D), with s_i ∈ [0, 1] the fraction of the
      motion from a to i (translation + ``rot_weight_m_per_rad`` × rotation along the odometry;
      the time fraction when the robot did not move, if ``stamps`` are given, else 0). Scaling
      D = (dx, dy, dθ) componentwise is exact at both ends (gt_a = A, gt_b = B) and a
      first-order interpolation in between.

    Scans before the first / after the last key frame follow odometry from that key frame.

    Args:
        key_idx: (K,) indices of the key scans among the N scans, strictly increasing.
        key_poses: (K, 3) corrected poses of the key scans.
        odom: (N, 3) raw odometry pose at every scan.
        stamps: (N,) scan stamps (s), used only where the odometry shows no motion.
        rot_weight_m_per_rad: weight of rotation in the motion fraction.

    Returns:
        ``(gt (N, 3), inside (N,) bool)``; ``inside`` is false for the extrapolated scans before
        the first and after the last key frame.
    """
    ki = np.asarray(key_idx, dtype=np.int64).reshape(-1)
    kp = as_poses(key_poses).reshape(-1, 3)
    o = as_poses(odom).reshape(-1, 3)
    n = o.shape[0]
    if ki.shape[0] != kp.shape[0] or ki.shape[0] == 0:
        raise InputError(f"dense_ground_truth: {ki.shape[0]} key indices but {kp.shape[0]} key poses")
    if np.any(np.diff(ki) <= 0) or ki[0] < 0 or ki[-1] >= n:
        raise InputError("dense_ground_truth: key_idx must be strictly increasing indices into the scans")
    s_all = _path_param(o, rot_weight_m_per_rad)
    t_all = None if stamps is None else np.asarray(stamps, dtype=np.float64).reshape(-1)
    gt = np.empty((n, 3))
    inside = np.zeros(n, dtype=bool)
    # before the first / after the last key frame: odometry from that key frame
    gt[: ki[0] + 1] = compose(kp[0], relative(o[ki[0]], o[: ki[0] + 1]))
    gt[ki[-1]:] = compose(kp[-1], relative(o[ki[-1]], o[ki[-1]:]))
    for k in range(ki.shape[0] - 1):
        a, b = ki[k], ki[k + 1]
        seg = slice(a, b + 1)
        P = compose(kp[k], relative(o[a], o[seg]))  # (m, 3)
        D = relative(P[-1], kp[k + 1])
        ds = s_all[b] - s_all[a]
        if ds > 1e-9:
            frac = (s_all[seg] - s_all[a]) / ds
        elif t_all is not None and t_all[b] > t_all[a]:
            frac = (t_all[seg] - t_all[a]) / (t_all[b] - t_all[a])
        else:
            frac = np.zeros(b - a + 1)
        frac[-1] = 1.0
        gt[seg] = compose(P, frac[:, None] * D[None, :])
        inside[seg] = True
    gt[:, 2] = wrap_angle(gt[:, 2])
    return gt, inside


@dataclass
class RealLog:
    """A raw log joined with its corrected key frames (arrays ready for a hybridloc sequence).

    Attributes:
        stamps: (N,) ipc stamps of the raw scans (s); ranges: (N, B) float32.
        odom: (N, 3) raw odometry at the scan stamps; gt: (N, 3) dense ground truth;
        gt_inside: (N,) bool, false for scans extrapolated beyond the first/last key frame.
        key_idx: (K,) indices of the key (corrected) scans, sorted; key_poses: (K, 3) their corrected poses.
        lidar: the LidarSpec used; meta: provenance for the sequence header.
    """

    stamps: np.ndarray
    ranges: np.ndarray
    odom: np.ndarray
    gt: np.ndarray
    gt_inside: np.ndarray
    key_idx: np.ndarray
    key_poses: np.ndarray
    lidar: object
    meta: dict = field(default_factory=dict)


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
        rot_weight_m_per_rad: see :func:`dense_ground_truth`.
        clean_odom: drop out-of-order odometry messages first (:func:`clean_odometry`). Off by default:
            on the Intel data it drops 234 of 26,915 messages but makes the dense ground truth
            slightly worse on the relations (0.0437 m against 0.0424 m).
    """
    from hybridloc.formats.carmen import NO_RETURN_CARMEN_M, flaser_angles, read_carmen
    from hybridloc.formats.rosbag import read_bag
    from hybridloc.sensors import LidarSpec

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
    odom = odom_at(ot, op, bag.scan_stamps)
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


def keyframe_holdout_error(key_idx, key_poses, odom, stamps=None, every: int = 2,
                           rot_weight_m_per_rad: float = DEFAULT_ROT_WEIGHT_M_PER_RAD) -> dict:
    """Interpolation error on held-out key frames: keep every ``every``-th key frame, rebuild the
    dense ground truth, and compare it with the corrected poses of the key frames left out.

    Returns a dict with ``n`` held out, ``trans_mean_m``, ``trans_max_m``, ``rot_mean_deg``,
    ``rot_max_deg`` — an upper-bound-style estimate of the dense ground truth's error (the held-out
    frames sit in gaps ``every`` times longer than the real ones).
    """
    ki = np.asarray(key_idx)
    kp = as_poses(key_poses)
    keep = np.zeros(ki.shape[0], dtype=bool)
    keep[::every] = True
    keep[-1] = True
    gt, inside = dense_ground_truth(ki[keep], kp[keep], odom, stamps, rot_weight_m_per_rad)
    held = ~keep
    e = relative(kp[held], gt[ki[held]])
    tr = np.hypot(e[:, 0], e[:, 1])
    rot = np.rad2deg(np.abs(e[:, 2]))
    return {"n": int(held.sum()), "trans_mean_m": float(tr.mean()), "trans_max_m": float(tr.max()),
            "rot_mean_deg": float(rot.mean()), "rot_max_deg": float(rot.max())}


def _is_bag(path) -> bool:
    from pathlib import Path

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


def import_log(log_path, out_path, corrected_log=None, keyframes_only: bool = False, map_yaml=None,
               laser_kind: str = "FLASER", corrected: bool = False, strict: bool = True,
               scan_topic: str | None = None, odom_topic: str | None = None, image_topic: str | None = None,
               camera_hfov_rad: float | None = None, image_tolerance_s: float = 0.05,
               angle_increment_rad: float | None = None, progress: bool = False):
    """Turn a CARMEN log or a ROS bag into a hybridloc sequence at ``out_path``.

    * CARMEN log: one frame per ``laser_kind`` line (sorted by ipc stamp); odometry is the robot
      pose the laser line carries; with ``corrected=True`` the laser pose (first pose triple) is the
      ground truth (gmapping-corrected logs), otherwise there is none.
    * ROS bag: one frame per LaserScan; odometry interpolated at the scan stamps; images (if the
      bag has an image topic) are the nearest within ``image_tolerance_s`` (frames without one are
      dropped). With ``corrected_log`` the bag is joined with a corrected CARMEN log
      (:func:`build_intel`): dense ground truth for every scan, or only the matched key frames with
      ``keyframes_only``.

    Returns:
        the :class:`~hybridloc.formats.sequence.SequenceReader` of the written sequence.
    """
    from pathlib import Path

    from hybridloc.formats.sequence import SequenceWriter, read_sequence
    from hybridloc.sensors import CameraSpec

    log_path = Path(log_path)
    if not log_path.exists():
        raise LogFormatError(f"{log_path}: log or bag not found")
    images = None
    camera = None
    if _is_bag(log_path):
        if corrected_log is not None:
            rl = build_intel(log_path, corrected_log, angle_increment_rad=angle_increment_rad, progress=progress)
            sel = rl.key_idx if keyframes_only else np.arange(rl.stamps.shape[0])
            t, r, o = rl.stamps[sel], rl.ranges[sel], rl.odom[sel]
            g = rl.key_poses if keyframes_only else rl.gt[sel]
            lidar, meta = rl.lidar, dict(rl.meta, keyframes_only=bool(keyframes_only))
        else:
            from hybridloc.formats.rosbag import read_bag

            bag = read_bag(log_path, scan_topic, odom_topic, image_topic, progress=progress)
            if bag.lidar is None:
                raise LogFormatError(f"{log_path}: no sensor_msgs/LaserScan topic (topics: {bag.topics})")
            if bag.odom_stamps.size == 0:
                if ("odom", "base_link") in bag.tf:
                    bag.odom_stamps, bag.odom_poses = bag.tf[("odom", "base_link")]
                else:
                    raise LogFormatError(f"{log_path}: no nav_msgs/Odometry topic and no odom->base_link tf")
            t, r = bag.scan_stamps, bag.ranges
            o = odom_at(bag.odom_stamps, bag.odom_poses, t)
            g = None
            lidar = bag.lidar
            meta = {"source": "real", "bag": str(log_path)}
            if bag.images is not None:
                j = np.clip(np.searchsorted(bag.image_stamps, t), 1, max(1, bag.image_stamps.size - 1))
                cand = np.stack([j - 1, np.minimum(j, bag.image_stamps.size - 1)], -1)
                d = np.abs(bag.image_stamps[cand] - t[:, None])
                best = cand[np.arange(t.size), np.argmin(d, axis=1)]
                keep = d.min(axis=1) <= image_tolerance_s
                if not keep.any():
                    raise LogFormatError(f"{log_path}: no image within {image_tolerance_s} s of any scan")
                t, r, o = t[keep], r[keep], o[keep]
                images = bag.images[best[keep]]
                h, w = images.shape[1:3]
                camera = CameraSpec(width_px=w, height_px=h,
                                    **({} if camera_hfov_rad is None else {"hfov_rad": camera_hfov_rad}))
                meta["dropped_scans_without_image"] = int((~keep).sum())
    else:
        from hybridloc.formats.carmen import read_carmen

        clog = read_carmen(log_path, strict=strict)
        recs = clog.laser(laser_kind)
        if not recs:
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
            import dataclasses

            lidar = dataclasses.replace(lidar, angle_increment_rad=float(angle_increment_rad))
        meta = {"source": "real", "carmen_log": str(log_path), "laser_kind": laser_kind,
                "corrected": bool(corrected), "skipped_lines": len(clog.skipped)}
    with SequenceWriter(out_path, lidar, camera, map_yaml, meta) as w:
        it = range(len(t))
        if progress:
            from tqdm import tqdm

            it = tqdm(it, desc=f"write {Path(out_path).name}", unit="frame")
        for i in it:
            w.append(t[i], r[i], o[i], None if g is None else g[i], None if images is None else images[i])
    return read_sequence(out_path)


def write_real_dataset(rl: RealLog, out_dir, map_yaml=None, fractions=(0.6, 0.15, 0.25), name: str = "intel",
                       inside_only: bool = True, camera=None, render_seed: int = 0, lighting_every: int = 500):
    """Split a joined log in time into train / val / test sequences and write a dataset folder.

    The log is cut into consecutive blocks (first ``fractions[0]`` of the frames train, then val,
    then test), each written as a sequence ``<name>_<split>`` with the dense ground truth, plus
    ``split.yaml``. With ``inside_only`` the frames extrapolated beyond the first/last key frame
    are left out.

    With a :class:`~hybridloc.sensors.CameraSpec` ``camera`` (needs ``map_yaml``), every frame gets
    an image rendered from the map at its ground-truth pose by the simulator's renderer
    (:class:`hybridloc.sim.camera.Renderer`, appearance generated from the map, a new random lighting
    every ``lighting_every`` frames and pixel noise, all from ``render_seed``): the real scans and
    odometry with synthetic images, for the fusion mode on real data.

    Returns the :class:`~hybridloc.formats.sequence.Dataset`.
    """
    from pathlib import Path

    from hybridloc.formats.sequence import Dataset, write_dataset_split, write_sequence

    if len(fractions) != 3 or min(fractions) < 0 or not math.isclose(sum(fractions), 1.0, abs_tol=1e-9):
        raise InputError(f"write_real_dataset: fractions must be 3 numbers >= 0 summing to 1, got {fractions}")
    out_dir = Path(out_dir)
    renderer = None
    if camera is not None:
        if map_yaml is None:
            raise InputError("write_real_dataset: rendering images needs map_yaml")
        from hybridloc.sim.camera import CameraNoiseParams, Renderer, random_lighting
        from hybridloc.sim.worlds import load_world

        renderer = Renderer(load_world(str(map_yaml), seed=render_seed), camera)
        rng = np.random.default_rng(render_seed)
    idx = np.nonzero(rl.gt_inside)[0] if inside_only else np.arange(rl.stamps.shape[0])
    cuts = np.round(np.cumsum([0.0, *fractions]) * idx.shape[0]).astype(int)
    names = {}
    for k, split in enumerate(("train", "val", "test")):
        sel = idx[cuts[k]:cuts[k + 1]]
        if sel.size == 0:
            names[split] = []
            continue
        seq = f"{name}_{split}"
        images = None
        meta = dict(rl.meta, split=split, first_scan=int(sel[0]), last_scan=int(sel[-1]))
        if renderer is not None:
            noise = CameraNoiseParams()
            images = np.empty((sel.size, *camera.shape), np.uint8)
            for j, i in enumerate(sel):
                if j % max(1, int(lighting_every)) == 0:
                    light = random_lighting(rng)
                images[j] = renderer.render(rl.gt[i], light, noise=noise, rng=rng)
            meta["images"] = f"rendered from {map_yaml} at the ground-truth poses (render_seed {render_seed})"
        write_sequence(out_dir / seq, rl.lidar, camera, map_yaml, rl.stamps[sel], rl.ranges[sel], rl.odom[sel],
                       gt=rl.gt[sel], images=images, meta=meta)
        names[split] = [seq]
    write_dataset_split(out_dir, **names, meta={"source": rl.meta.get("bag", "real"), "fractions": list(fractions)})
    return Dataset(out_dir)
