"""Ground truth for every scan of a raw bag from a Kümmerle ``.relations`` file (``hybridloc groundtruth``).

A raw log with relations but no corrected log (ACES, FR079, the Freiburg clinic): the relations
and the raw odometry make a pose graph over the relation stamps (:mod:`~.relgraph`), solved by
robust least squares under a noise model fitted to the same relations (:mod:`~.holdout`,
:mod:`~.noisefit`, :mod:`~.graphsolve`). The solved nodes are the key frames of
:func:`~.groundtruth.dense_ground_truth`, which gives every other scan its pose along the raw
odometry (read at the fitted scan-odometry time offset), as for Intel's corrected key frames.
Its quality is measured on relations held out of the solve (k-fold, :func:`~.holdout.holdout_error`).

:func:`build_from_relations` returns a :class:`~.intel.RealLog`; :func:`import_relations` writes it
as a sequence with ground truth (``odom`` is the raw odometry at the scan stamps, as ``hybridloc
import`` writes it). Every input is checked before anything is written.
"""

from __future__ import annotations

import numpy as np

from hybridloc.datasets.graphsolve import have_gtsam, solve_gtsam, spanning_tree_init
from hybridloc.datasets.groundtruth import dense_ground_truth
from hybridloc.datasets.holdout import holdout_error, solve_relations
from hybridloc.datasets.intel import RealLog, intel_frames
from hybridloc.datasets.noisefit import edge_sigmas
from hybridloc.errors import ConfigError, LogFormatError
from hybridloc.formats.convert import existing_log, is_bag, write_frames
from hybridloc.formats.relations import read_relations, relation_error
from hybridloc.formats.rosbag import read_bag
from hybridloc.geometry import poses_at, wrap_angle

__all__ = ["SOLVERS", "bag_odometry", "build_from_relations", "import_relations"]

SOLVERS = ("scipy", "gtsam")


def bag_odometry(bag, bag_path) -> tuple[np.ndarray, np.ndarray]:
    """``(stamps (M,), poses (M, 3))`` of the bag's odometry: the Odometry topic, else the
    ``odom -> base_link`` transform on ``/tf``; LogFormatError naming the bag if it has neither."""
    if bag.odom_stamps.size:
        return bag.odom_stamps, bag.odom_poses
    if ("odom", "base_link") in bag.tf:
        return bag.tf[("odom", "base_link")]
    raise LogFormatError(f"{bag_path}: no nav_msgs/Odometry topic and no odom -> base_link on /tf (topics: "
                         f"{sorted(bag.topics)}); ground truth from relations needs the raw odometry")


def build_from_relations(bag_path, relations_path, tolerance_s: float = 0.001, max_odom_gap_s: float = 5.0,
                         folds: int = 10, seed: int = 0, solver: str = "scipy", time_offset: bool = True,
                         scan_topic: str | None = None, odom_topic: str | None = None,
                         progress: bool = False) -> RealLog:
    """Dense ground truth of a raw bag from its relations (see the module docstring).

    Args:
        bag_path: raw ROS bag (LaserScan + Odometry, or odom -> base_link on /tf).
        relations_path: ``.relations`` file (t1 t2 dx dy dz roll pitch yaw).
        tolerance_s: a relation stamp matches the nearest scan within this (s).
        max_odom_gap_s: no odometry edge across a gap between odometry messages longer than this (s).
        folds: k of the k-fold hold-out (0: no hold-out); seed: how the relations are dealt into folds.
        solver: ``"scipy"`` (always there) or ``"gtsam"`` (optional extra) for the final solve; the
            noise fit and the hold-out always use SciPy. With GTSAM the largest difference to the
            SciPy poses is recorded (``meta["solver_agreement"]``).
        time_offset: fit the scan-odometry time offset (else 0).
        scan_topic, odom_topic: topics to read (default: the first of each type).

    Returns:
        A :class:`~.intel.RealLog`: key frames = graph nodes, ``gt`` the dense ground truth, and
        ``meta`` with the graph, noise model, offset, hold-out and in-sample figures.

    Raises:
        LogFormatError naming the file: not a bag, no odometry, relations matching no scan, a
        graph that falls apart (the cut-off stamps listed); ConfigError for an unknown solver or
        ``"gtsam"`` without GTSAM installed.
    """
    if solver not in SOLVERS:
        raise ConfigError(f"solver must be one of {SOLVERS}, got {solver!r}")
    if solver == "gtsam" and not have_gtsam():
        raise ConfigError("solver 'gtsam' needs the optional gtsam package: pip install 'hybridloc[gtsam]'")
    bag_path = existing_log(bag_path)
    if not is_bag(bag_path):
        raise LogFormatError(f"{bag_path}: not a ROS bag; ground truth from relations reads a raw bag")
    rel = read_relations(relations_path)
    bag = read_bag(bag_path, scan_topic, odom_topic, progress=progress)
    if bag.lidar is None:
        raise LogFormatError(f"{bag_path}: no sensor_msgs/LaserScan topic (topics: {sorted(bag.topics)})")
    ot, op = bag_odometry(bag, bag_path)
    st = bag.scan_stamps
    where = f"{relations_path} (with {bag_path})"
    fit = solve_relations(st, ot, op, rel, tolerance_s, max_odom_gap_s, time_offset, None, where)
    g, x = fit.graph, fit.poses
    meta_solver: dict = {"solver": solver}
    if solver == "gtsam":
        sig = edge_sigmas(g, fit.model)
        xg, ginfo = solve_gtsam(g, spanning_tree_init(g, sig), sig, "cauchy", fit.model.kernel_width)
        d = xg - x
        meta_solver["solver_agreement"] = {"max_dxy_m": float(np.max(np.hypot(d[:, 0], d[:, 1]))),
                                           "max_dtheta_rad": float(np.max(np.abs(wrap_angle(d[:, 2])))),
                                           "gtsam_iterations": ginfo["iterations"]}
        x = xg
    held = None
    if folds:
        held = holdout_error(st, ot, op, rel, folds, seed, tolerance_s, max_odom_gap_s, time_offset, where, progress)
    gt, inside = dense_ground_truth(g.scan_idx, x, fit.odom, st)
    odom = poses_at(ot, op, st)
    meta = {
        "source": "real", "bag": str(bag_path), "relations": str(relations_path),
        "gt": "dense: pose graph over the relation stamps (raw odometry + relations, robust), raw odometry "
              "between the nodes, correction distributed along the path",
        "graph": g.meta, **meta_solver,
        "noise_model": fit.model.to_dict(), "odom_time_offset_s": float(fit.time_offset_s),
        "fit": {"vce_iterations": fit.info["vce"]["iterations"], "vce_converged": fit.info["vce"]["converged"],
                "paired_pairs": fit.info["paired_fit"]["pairs"]},
        "holdout": held,
        "in_sample": relation_error(st, gt, rel, tolerance_s).summary(),
        "raw_odometry": relation_error(st, odom, rel, tolerance_s).summary(),
        "num_key_frames": int(g.num_nodes), "gt_inside_first_last": [int(g.scan_idx[0]), int(g.scan_idx[-1])],
    }
    if bag.scan_num_beams is not None:
        meta["beams_per_scan"] = sorted(int(b) for b in set(bag.scan_num_beams.tolist()))
    return RealLog(st, bag.ranges, odom, gt, inside, g.scan_idx.copy(), x, bag.lidar, meta,
                   angle_min=bag.scan_angle_min)


def import_relations(bag_path, relations_path, out_path, keyframes_only: bool = False, map_yaml=None,
                     progress: bool = False, **kwargs):
    """:func:`build_from_relations` written as one sequence at ``out_path`` (every scan, or with
    ``keyframes_only`` the graph nodes with their solved poses); returns ``(reader, RealLog)``.
    ``kwargs`` go to :func:`build_from_relations`."""
    rl = build_from_relations(bag_path, relations_path, progress=progress, **kwargs)
    return write_frames(out_path, intel_frames(rl, keyframes_only), map_yaml, progress), rl
