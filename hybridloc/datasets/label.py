"""Self-labelling of a robot's own log by MCL: pseudo ground truth for fine-tuning (issue 17, item 2).

:func:`label_sequence` runs hybridloc's Monte Carlo localizer over a frame range of a sequence from a
known start, keeps the frames where the track is confident (:class:`LabelCriteria`) and writes them as a
dataset folder whose ``gt`` is the MCL estimate, so a pose network can be fine-tuned on a robot's own
log without external ground truth.

Usage (``hybridloc label``, the thin CLI over :func:`label_sequence`)::

    hybridloc label --sequence SEQ --map MAP.yaml --out OUT --start x,y,theta [--frames 0:0.6]
    hybridloc label --sequence SEQ --map MAP.yaml --out OUT --start-from-gt [--config CFG.yaml]
                    [--val-share 0.15] [--seed 0] [--every N] [--max-std-m 0.15] [--max-std-deg 5]
                    [--settle 20] [--quiet]

The start must be known: ``--start x,y,theta`` (m, m, rad in the map frame), or ``--start-from-gt``,
which reads the ground-truth pose of the FIRST selected frame and nothing else; that is the only use of
ground truth in labelling and it is optional (a robot that knows where it was switched on needs no
ground truth at all). A cold start (global localization, or a start pose from the network) is out of
scope. The filter is the shipped ``configs/mcl/default.yaml`` (or the ``mcl:`` section of ``--config``),
seeded by ``--seed``, started as N(start, diag(0.1 m, 0.1 m, 0.05 rad)²). ``--frames A:B`` selects
frames ``[A, B)``: a number written with a decimal point (``0.6``, ``1.0``) is a fraction of the
sequence's frames in [0, 1], one written with digits only (``0``, ``1200``) is a frame index; an empty
side is the start / end (``:0.5``). ``--every N`` writes every N-th confident frame (the filter still
runs on every frame), thinning near-duplicate neighbours.

A frame is kept (pseudo ground truth = the Estimate of that frame) only if all of these hold:

* the MCL ran a filter step on it (frames below the update thresholds ``motion.update_min_d_m`` /
  ``update_min_a_rad`` only carry the last estimate moved by odometry and are not labelled);
* at least ``settle_steps`` filter steps have run since the start (the start spread has converged);
* ``Estimate.status == 'tracking'`` (not lost, not recovering);
* position spread sqrt(max eigenvalue of cov[:2, :2]) <= ``max_std_m``;
* heading spread sqrt(cov[2, 2]) <= ``max_std_deg`` (in degrees);
* scan fit (``Estimate.fit``, mean per-beam log-likelihood at the estimate) >= the likelihood field's
  fit level for ``lost.fit_fraction`` (:meth:`~hybridloc.mcl.LikelihoodField.fit_level`, the level the
  lost detector of :mod:`hybridloc.mcl.lost` uses, here judged on every single step);
* ``Estimate.cluster_weight >= min_cluster_weight`` (one dominant hypothesis);
* no 'lost' verdict at or before the frame since the start (``stop_at_lost``);
* every filter step of the settle window (the first ``settle_steps + 1``) fits at or above the level
  (``clean_start``): the start must explain the first scans, or no frame of the track counts.

The last two guard against a wrong start. The default filter has no global recovery (augmented
injection off), and the fit level is loose (it is tuned so that real clutter does not read 'lost'), so a
filter started at a wrong pose may re-converge onto a wrong place that passes every per-frame test. On
maps/lab_small.yaml (300 simulated frames as in tests/datasets/test_label.py), five starts 3.7-11 m
off with wrong headings re-converged without the two rules and kept 156-248 frames with median errors of
2.7-6.9 m (500 particles); with ``stop_at_lost`` alone one still kept 127 frames 4.5 m off, and with 2000
particles another kept 93 frames 7.3 m off; with both rules those five and a start turned by 180 degrees
keep nothing (500 and 2000 particles, seeds 0 and 1). They remain local tests: a start 2.2 m off in the
parallel corridor with the right heading still kept 6-7 frames about 2 m off before the filter called
itself lost. The start pose must be right; the report's rejection counts and, where ground truth exists,
its label error are the check.

OUT is a dataset folder: ``<name>_train`` and ``<name>_val`` (the last ``val_share`` of the kept frames
in time; no val sequence when that share rounds to 0 frames) with the kept frames' times, ranges, odom,
images (where the source has them) and per-frame ``angle_min`` (version-2 sources), ``gt`` = the MCL
estimate, the map in the header; ``split.yaml``; and ``label.json`` (frames selected and kept, the
share, the criteria, the rejection counts, and, ONLY where the source has ground truth, the error of the
labels against it: a score of the labelling, never an input to it). OUT is written into a hidden folder
beside it and renamed into place, so it is either complete or absent; an existing OUT is replaced only
if it is an earlier label output (holds ``label.json``).
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from hybridloc.config import load_params, read_yaml
from hybridloc.errors import ConfigError, InputError, MapError
from hybridloc.formats.sequence import SequenceReader, SequenceWriter, write_dataset_split
from hybridloc.io_utils import atomic_dir, atomic_write_text
from hybridloc.mcl import MCLParams, MonteCarloLocalizer
from hybridloc.resources import resource_path
from hybridloc.stats import pose_errors

__all__ = ["LabelCriteria", "START_STD", "default_mcl_params", "parse_frames", "resolve_frames", "parse_start",
           "track", "confident", "label_sequence", "REPORT_NAME"]

#: Standard deviations (m, m, rad) of the Gaussian the filter starts from around the known start pose
#: (the same as ``hybridloc replay --method mcl``).
START_STD = (0.1, 0.1, 0.05)
#: The report written into OUT.
REPORT_NAME = "label.json"


@dataclass(frozen=True)
class LabelCriteria:
    """When a frame's MCL estimate is confident enough to be a label (see the module docstring).

    Attributes:
        max_std_m: largest position spread sqrt(max eig cov[:2, :2]) (m).
        max_std_deg: largest heading spread sqrt(cov[2, 2]) (degrees).
        min_cluster_weight: smallest share of the weight in the heaviest cluster (0..1).
        settle_steps: filter steps that must have run since the start before a frame counts.
        stop_at_lost: no frame at or after the first 'lost' verdict counts (the default filter has no
            global recovery; once lost it may re-converge on a wrong pose that passes every local test).
        clean_start: no frame counts unless every filter step of the settle window (the first
            ``settle_steps + 1``) has a scan fit at or above the level: the start must explain the scans.
    """

    max_std_m: float = 0.15
    max_std_deg: float = 5.0
    min_cluster_weight: float = 0.9
    settle_steps: int = 20
    stop_at_lost: bool = True
    clean_start: bool = True

    def __post_init__(self):
        for name in ("max_std_m", "max_std_deg"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ConfigError(f"criteria.{name}: must be a finite number > 0, got {v!r}")
        if not (isinstance(self.min_cluster_weight, (int, float)) and 0.0 <= self.min_cluster_weight <= 1.0):
            raise ConfigError(f"criteria.min_cluster_weight: must be in [0, 1], got {self.min_cluster_weight!r}")
        s = self.settle_steps
        if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 0:
            raise ConfigError(f"criteria.settle_steps: must be an integer >= 0, got {s!r}")


def default_mcl_params() -> MCLParams:
    """The ``mcl:`` section of the shipped ``configs/mcl/default.yaml``."""
    path = resource_path("configs", "mcl/default.yaml")
    return load_params(MCLParams, read_yaml(path).get("mcl") or {}, where=f"{path}: mcl")


def parse_frames(text: str | None) -> tuple:
    """``"A:B"`` -> (a, b): a float for a token with a decimal point or exponent (a fraction), an int for
    digits only (a frame index), None for an empty side. None or ``""`` -> (None, None) (every frame)."""
    if text is None or not str(text).strip():
        return None, None
    parts = str(text).split(":")
    if len(parts) != 2:
        raise InputError(f"--frames: expected A:B (fractions like 0:0.6 or indices like 100:900), got {text!r}")
    out = []
    for tok in (p.strip() for p in parts):
        if not tok:
            out.append(None)
            continue
        try:
            out.append(int(tok) if tok.lstrip("+-").isdigit() else float(tok))
        except ValueError:
            raise InputError(f"--frames: {tok!r} in {text!r} is not a number") from None
    return tuple(out)


def resolve_frames(frames, n_frames: int, where: str = "--frames") -> tuple[int, int]:
    """Frame range (a, b) (see :func:`parse_frames`) -> indices [start, stop) of a sequence of ``n_frames``.

    A float must be a fraction in [0, 1] (index round(f · n_frames)); an int an index in [0, n_frames].
    InputError (naming ``where`` and the frame count) if out of range or if the range is empty.
    """
    if frames is None:
        frames = (None, None)
    if len(frames) != 2:
        raise InputError(f"{where}: expected a pair (a, b), got {frames!r}")
    idx = []
    for v, default in zip(frames, (0, n_frames)):
        if v is None:
            idx.append(default)
        elif isinstance(v, (bool, np.bool_)):
            raise InputError(f"{where}: {v!r} is not a frame index or fraction")
        elif isinstance(v, (int, np.integer)):
            if not 0 <= int(v) <= n_frames:
                raise InputError(f"{where}: index {v} is out of range (the sequence has {n_frames} frames)")
            idx.append(int(v))
        elif isinstance(v, (float, np.floating)):
            if not (math.isfinite(v) and 0.0 <= v <= 1.0):
                raise InputError(f"{where}: fraction {v} is outside [0, 1]")
            idx.append(int(round(float(v) * n_frames)))
        else:
            raise InputError(f"{where}: {v!r} is not a frame index or fraction")
    if idx[0] >= idx[1]:
        raise InputError(f"{where}: {frames[0]}:{frames[1]} selects no frame (frames {idx[0]}..{idx[1]} of "
                         f"{n_frames})")
    return idx[0], idx[1]


def parse_start(text: str) -> np.ndarray:
    """``"x,y,theta"`` (m, m, rad) -> pose (3,); InputError naming --start if malformed or not finite."""
    try:
        p = np.array([float(v) for v in str(text).split(",")], dtype=np.float64)
    except ValueError:
        raise InputError(f"--start: expected x,y,theta (m, m, rad), got {text!r}") from None
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise InputError(f"--start: expected 3 finite numbers x,y,theta (m, m, rad), got {text!r}")
    return p


def track(seq: SequenceReader, loc: MonteCarloLocalizer, start: int, stop: int, progress: bool = True) -> dict:
    """Feed frames [start, stop) of ``seq`` to an initialized localizer; per frame what the criteria need.

    Returns arrays over the M = stop - start frames: ``pose`` (M, 3) and ``cov`` (M, 3, 3) of the
    Estimate, ``fit`` (M,), ``cluster_weight`` (M,), ``tracking`` (M,) bool (status == 'tracking'),
    ``lost`` (M,) bool (status == 'lost'), ``stepped`` (M,) bool (a filter step ran on that frame),
    ``steps`` (M,) int (filter steps so far, this one included).
    """
    from tqdm import tqdm

    M = stop - start
    out = {"pose": np.zeros((M, 3)), "cov": np.zeros((M, 3, 3)), "fit": np.zeros(M), "cluster_weight": np.zeros(M),
           "tracking": np.zeros(M, bool), "lost": np.zeros(M, bool),
           "stepped": np.zeros(M, bool), "steps": np.zeros(M, np.int64)}
    steps = 0
    for k, i in enumerate(tqdm(range(start, stop), desc=f"label {seq.name}", unit="frame", disable=not progress)):
        f = seq[i]
        try:
            e = loc.update(f.odom, f.scan)
        except InputError as err:
            raise InputError(f"{seq.path}: frame {i}: {err}") from None
        stepped = "scan" in e.timings_ms  # a filter step ran in this call (timings exist for steps only)
        steps += int(stepped)
        out["pose"][k], out["cov"][k], out["fit"][k] = e.pose, e.cov, e.fit
        out["cluster_weight"][k], out["tracking"][k] = e.cluster_weight, e.status == "tracking"
        out["lost"][k], out["stepped"][k], out["steps"][k] = e.status == "lost", stepped, steps
    return out


def confident(tr: dict, criteria: LabelCriteria, fit_level: float) -> tuple[np.ndarray, dict]:
    """(M,) bool: the frames of a :func:`track` result that pass every criterion, and per criterion the
    number of filter-step frames it rejects (a frame may fail several)."""
    cov = tr["cov"]
    pos_std = np.sqrt(np.clip(np.linalg.eigvalsh(cov[:, :2, :2])[:, -1], 0.0, None))
    yaw_std_deg = np.degrees(np.sqrt(np.clip(cov[:, 2, 2], 0.0, None)))
    tests = {
        "settle": tr["steps"] - 1 >= criteria.settle_steps,
        "status": tr["tracking"],
        "max_std_m": pos_std <= criteria.max_std_m,
        "max_std_deg": yaw_std_deg <= criteria.max_std_deg,
        "fit": tr["fit"] >= fit_level,
        "cluster_weight": tr["cluster_weight"] >= criteria.min_cluster_weight,
    }
    if criteria.stop_at_lost:
        tests["stop_at_lost"] = np.cumsum(tr["lost"]) == 0
    if criteria.clean_start:
        window = tr["stepped"] & (tr["steps"] <= criteria.settle_steps + 1)
        tests["clean_start"] = np.full(tests["fit"].shape, bool(np.all(tests["fit"][window])))
    ok = tr["stepped"].copy()
    for t in tests.values():
        ok &= t
    rejected = {name: int(np.sum(tr["stepped"] & ~t)) for name, t in tests.items()}
    return ok, rejected


def _error_summary(est: np.ndarray, gt: np.ndarray) -> dict:
    pos, yaw = pose_errors(est, gt)
    return {"frames": int(pos.size), "position_median_m": float(np.median(pos)),
            "position_p95_m": float(np.percentile(pos, 95)), "position_max_m": float(np.max(pos)),
            "heading_median_deg": float(np.median(yaw))}


def _check_out(out: Path, seq: SequenceReader) -> None:
    src = seq.path.resolve()
    o = out.resolve()
    if o == src or o in src.parents:
        raise InputError(f"{out}: the output folder would replace the source sequence {seq.path}")
    if out.exists() and not (out / REPORT_NAME).is_file():
        raise InputError(f"{out}: exists and is not an earlier label output (no {REPORT_NAME}); refusing to "
                         f"replace it")


def _write(out: Path, seq: SequenceReader, map_yaml, name: str, parts: dict, labels: dict, meta: dict,
           report: dict) -> None:
    """Write the dataset folder atomically: one sequence per non-empty part, split.yaml, label.json."""
    with atomic_dir(out) as tmp:  # a hidden folder beside OUT, renamed to OUT once complete
        names = {}
        for split, idx in parts.items():
            names[split] = []
            if idx.size == 0:
                continue
            seq_name = f"{name}_{split}"
            m = dict(meta, split=split, first_source_frame=int(idx[0]), last_source_frame=int(idx[-1]))
            with SequenceWriter(tmp / seq_name, seq.lidar, seq.camera, map_yaml, meta=m) as w:
                for i, g in zip(idx, labels[split]):
                    w.append(float(seq.times[i]), seq.ranges[i], seq.odom[i], gt=g,
                             image=None if seq.images is None else seq.images[i],
                             angle_min=None if seq.angle_min is None else float(seq.angle_min[i]))
            names[split] = [seq_name]
        write_dataset_split(tmp, train=names["train"], val=names["val"],
                            meta={"source": str(seq.path), "labels": "MCL estimate (hybridloc label)"})
        atomic_write_text(tmp / REPORT_NAME, json.dumps(report, indent=2, allow_nan=True))


def label_sequence(seq_path, map_yaml, out, frames=(None, None), start=None, start_from_gt: bool = False,
                   params: MCLParams | None = None, criteria: LabelCriteria = LabelCriteria(),
                   val_share: float = 0.15, seed: int = 0, progress: bool = True, every: int = 1,
                   name: str | None = None) -> dict:
    """Label frames of a sequence with the MCL estimate and write them as a dataset folder (module docstring).

    Args:
        seq_path: the source sequence folder (or a SequenceReader).
        map_yaml: map_server YAML to localize in (None: the sequence's own map); stored in the headers.
        out: the dataset folder to write.
        frames: (a, b) frame range, see :func:`resolve_frames` (floats: fractions, ints: indices).
        start: known start pose (3,) (m, m, rad) in the map frame; or ``start_from_gt=True`` for the
            ground truth of the first selected frame (the only use of ground truth as an input).
        params: the filter's MCLParams (None: :func:`default_mcl_params`).
        criteria: :class:`LabelCriteria`.
        val_share: share of the kept frames, the last ones in time, that go to the val sequence, in [0, 1).
        seed: seed of the filter's generator (same seed, same labels, bit for bit).
        progress: a tqdm bar over the frames.
        every: write every ``every``-th confident frame (>= 1).
        name: prefix of the written sequences (None: the source sequence's name).

    Returns:
        The report (also written as ``OUT/label.json``).

    Raises:
        ConfigError (no start, both starts, no map, bad val_share / every), InputError (--frames out of
        range, a bad start, no confident frame: nothing is written), MapError (no free space),
        SequenceError (from the reader, naming the file).
    """
    t0 = time.perf_counter()
    from hybridloc.grid import load_map

    seq = seq_path if isinstance(seq_path, SequenceReader) else SequenceReader(seq_path)
    out = Path(out)
    if not (isinstance(val_share, (int, float)) and 0.0 <= val_share < 1.0):
        raise ConfigError(f"val_share: must be in [0, 1), got {val_share!r}")
    if isinstance(every, bool) or not isinstance(every, (int, np.integer)) or every < 1:
        raise ConfigError(f"every: must be an integer >= 1, got {every!r}")
    if (start is not None) == bool(start_from_gt):
        raise ConfigError(f"{seq.path}: labelling needs exactly one known start: --start x,y,theta or "
                          "--start-from-gt (a cold start from the network is not supported)")
    a, b = resolve_frames(frames, len(seq), where=f"--frames ({seq.path})")
    if start_from_gt:
        if seq.gt is None:
            raise InputError(f"{seq.path}: --start-from-gt, but the sequence has no ground truth; pass --start")
        start_pose, start_from = np.array(seq.gt[a], dtype=np.float64), f"ground truth of frame {a}"
    else:
        start_pose, start_from = np.asarray(start, dtype=np.float64), "given"
        if start_pose.shape != (3,) or not np.all(np.isfinite(start_pose)):
            raise InputError(f"start: expected 3 finite numbers (x, y, theta), got {start!r}")
    map_yaml = map_yaml if map_yaml is not None else seq.map_path
    if map_yaml is None:
        raise ConfigError(f"{seq.path}: the sequence names no map; pass --map MAP.yaml")
    grid = load_map(map_yaml)
    if not grid.free_mask.any():
        raise MapError(f"{map_yaml}: the map has no free space to localize in")
    _check_out(out, seq)
    params = params if params is not None else default_mcl_params()

    loc = MonteCarloLocalizer(grid, params, np.random.default_rng(seed), lidar=seq.lidar)
    loc.init_gaussian(start_pose, np.diag(np.square(START_STD)))
    tr = track(seq, loc, a, b, progress=progress)
    fit_level = loc.field_for(seq.lidar.range_max_m).fit_level(params.lost.fit_fraction)
    ok, rejected = confident(tr, criteria, fit_level)
    M, n_steps, n_conf = b - a, int(tr["stepped"].sum()), int(ok.sum())
    if n_conf == 0:
        raise InputError(f"{seq.path}: no confident frame among frames {a}..{b} ({n_steps} filter steps; "
                         f"rejected by {rejected}); nothing written (a wrong start pose, or a map that does "
                         f"not match?)")
    kept_local = np.nonzero(ok)[0][::every]
    kept = kept_local + a
    n_val = min(int(round(val_share * kept.size)), kept.size - 1)
    parts = {"train": kept[:kept.size - n_val], "val": kept[kept.size - n_val:]}
    labels = {"train": tr["pose"][kept_local[:kept.size - n_val]], "val": tr["pose"][kept_local[kept.size - n_val:]]}

    report = {
        "source": str(seq.path), "map": str(Path(map_yaml).resolve()), "frames": [a, b], "frames_total": len(seq),
        "frames_selected": M, "filter_steps": n_steps, "frames_confident": n_conf, "every": int(every),
        "frames_kept": int(kept.size), "share_kept": kept.size / M, "share_of_steps_kept": kept.size / max(n_steps, 1),
        "train_frames": int(parts["train"].size), "val_frames": int(parts["val"].size),
        "val_share": float(val_share), "seed": int(seed),
        "start": {"pose": start_pose.tolist(), "from": start_from, "std_m_m_rad": list(START_STD)},
        "criteria": {**asdict(criteria), "filter_step_only": True, "status": "tracking", "max_std_m_of": "sqrt(max "
                     "eig cov[:2,:2])", "max_std_deg_of": "sqrt(cov[2,2])", "fit_of": "Estimate.fit >= fit_level",
                     "fit_fraction": params.lost.fit_fraction, "fit_level": fit_level},
        "rejected": rejected, "n_particles": params.n_particles,
        "label_error": None, "track_error": None,
        "scoring_note": "label_error / track_error compare with the source's ground truth for scoring only; "
                        "labelling uses no ground truth beyond the optional --start-from-gt start pose",
        "source_frames": {"train": parts["train"].tolist(), "val": parts["val"].tolist()},
    }
    if seq.gt is not None:
        gt = np.asarray(seq.gt[a:b], dtype=np.float64)
        report["label_error"] = _error_summary(tr["pose"][kept_local], gt[kept_local])
        report["track_error"] = _error_summary(tr["pose"], gt)
    meta = {"source": str(seq.path), "gt": "MCL estimate (hybridloc label), not external ground truth",
            "seed": int(seed), "criteria": report["criteria"], "start_from": start_from}
    report["run_time_s"] = time.perf_counter() - t0
    _write(out, seq, map_yaml, name or seq.name, parts, labels, meta, report)
    return report
