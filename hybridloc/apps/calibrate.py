"""What ``hybridloc calibrate`` runs: fit the MCL's models to a robot from one sequence with ground truth.

1. Maximum-likelihood fits (:mod:`hybridloc.mcl.calibrate`) of the odometry noise alpha1..alpha4 (over
   the sequence's own odometry increments, frame to frame), the LiDAR's range noise and the likelihood
   field's z_hit / z_rand / sigma_hit / correlation length, on the first half of the sequence.
2. A particle filter with finitely many particles needs its models broader than the maximum-likelihood
   ones (the motion noise is what keeps the cloud diverse after each scan update; a likelihood as sharp
   as the sensor depletes it): the filter's settings are chosen among candidates — the base config, and
   the fitted models with the alphas inflated 1x, 4x or 16x and the hit spread as fitted or as in the
   base — by tracking the first half from its known start. A fitted candidate may replace the base only
   where it tracks that half at least as well in every figure the user is promised (:func:`choose`): a
   lower score (relation error with ``relations``, else the mean position error) and no larger p95 or
   maximum position error. A fit that buys a better mean with a worse worst case is not taken (on Intel's
   first half the best-scoring fit had done so, and its held-out maximum grew from 0.427 to 0.555 m).
   Where no candidate qualifies the base is kept, and the report says so.
3. The base config and the chosen one track the second half (held out from steps 1 and 2) from its
   known start: the before / after figures. The chosen config is written (a file of the one schema,
   :mod:`hybridloc.schema`: ``replay``, ``kidnap`` and ``from_config`` accept it).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.errors import SequenceError

__all__ = ["CalibrationReport", "GUARDED", "calibrate", "calibrated_params", "choose"]


@dataclass
class CalibrationReport:
    """What :func:`calibrate` returns: the fits, the before / after tracking figures on the held-out second half,
    the written config, and ``candidates``: [(name, figures on the first half)] of every candidate, base first."""

    motion: object
    range_noise: object
    likelihood: object
    before: dict
    after: dict
    out: Path
    candidates: list = dataclasses.field(default_factory=list)

    def summary_text(self) -> str:
        def row(name, m):
            rel = f", relations {m['rel_trans_m']:.4f} m ({m['rel_n']})" if "rel_trans_m" in m else ""
            return (f"  {name}: position error median {m['pos_median_m']:.3f} m, p95 {m['pos_p95_m']:.3f} m, "
                    f"max {m['pos_max_m']:.3f} m, > 0.5 m {100 * m['share_over_0p5']:.1f} %{rel}")

        lines = ["fitted on the first half (maximum likelihood):", f"  odometry noise: {self.motion}",
                 f"  range noise: {self.range_noise}", f"  likelihood field: {self.likelihood}"]
        if self.candidates:
            lines.append("candidates tracking the first half (selection):")
            lines += [row(name, m) for name, m in self.candidates]
        return "\n".join(lines + [f"chosen by tracking the first half: {self.after.get('chosen')}",
                                  "tracking the held-out second half from its known start (full rate):",
                                  row("base config", self.before), row("calibrated", self.after),
                                  f"config: {self.out}"])


def calibrated_params(mcl, motion_fit=None, lf_fit=None, alpha_scale: float = 1.0, sigma: bool = True):
    """``mcl`` (MCLParams) with the fitted alphas (times ``alpha_scale``) and likelihood-field z_hit, z_rand,
    correlation length and (with ``sigma``) sigma_hit; a fit left None keeps the base's values."""
    if motion_fit is not None:
        mcl = dataclasses.replace(mcl, motion=dataclasses.replace(mcl.motion, **{
            k: alpha_scale * motion_fit.values[k] for k in ("alpha1", "alpha2", "alpha3", "alpha4")}))
    if lf_fit is not None:
        keys = ("z_hit", "z_rand", "correlation_length_m") + (("sigma_hit_m",) if sigma else ())
        mcl = dataclasses.replace(mcl, likelihood=dataclasses.replace(mcl.likelihood, **{
            k: lf_fit.values[k] for k in keys}))
    return mcl


#: The inflation factors of the fitted alphas among the candidates.
ALPHA_SCALES = (1.0, 4.0, 16.0)


#: The figures a fitted candidate must not worsen against the base config on the selection half.
GUARDED = ("pos_p95_m", "pos_max_m")


def _score(m: dict) -> float:
    return m["rel_trans_m"] if "rel_trans_m" in m and np.isfinite(m["rel_trans_m"]) else m["pos_mean_m"]


def choose(figures: list[dict]) -> int:
    """The index of the chosen candidate from each candidate's tracking figures on the selection half
    (``figures[0]`` the base config's; keys of :func:`~hybridloc.eval.tracking.trajectory_metrics` plus
    ``pos_mean_m``). A candidate qualifies when its score (relation error, else mean position error) is below
    the base's and none of :data:`GUARDED` is above the base's; the qualifying candidate with the lowest score
    wins, else the base (0). A NaN figure never qualifies."""
    base = figures[0]
    best, best_score = 0, _score(base)
    for i, m in enumerate(figures[1:], start=1):
        s = _score(m)
        if not (np.isfinite(s) and s < best_score):
            continue
        if all(np.isfinite(m[k]) and m[k] <= base[k] for k in GUARDED):
            best, best_score = i, s
    return best


def calibrate(sequence, out, map_path=None, relations=None, config=None, tolerance_s: float = 0.002,
              max_scans: int = 1500, seed: int = 0, progress: bool = True) -> CalibrationReport:
    """Fit the models on ``sequence`` (a path or SequenceReader with ground truth), write the config to ``out``."""
    import yaml

    from hybridloc.eval.tracking import track, trajectory_metrics
    from hybridloc.formats import read_sequence
    from hybridloc.formats.relations import read_relations
    from hybridloc.grid import load_map
    from hybridloc.io_utils import atomic_write_text
    from hybridloc.mcl.calibrate import fit_likelihood_field, fit_motion_noise, fit_range_noise
    from hybridloc.schema import Config, config_to_dict, load_config

    seq = read_sequence(sequence) if not hasattr(sequence, "ranges") else sequence
    if seq.gt is None:
        raise SequenceError(f"{seq.path}: calibrate needs ground truth (gt) in the sequence")
    mp = map_path or seq.map_path
    if mp is None:
        raise SequenceError(f"{seq.path}: the sequence names no map; pass --map MAP.yaml")
    grid = load_map(mp)
    base = load_config(config)
    gt, odom, ranges = np.asarray(seq.gt), np.asarray(seq.odom), np.asarray(seq.ranges)
    times = np.asarray(seq.times)
    n = gt.shape[0]
    if n < 40:
        raise SequenceError(f"{seq.path}: {n} frames; calibrate needs at least 40 (it fits on one half, scores on "
                            "the other)")
    fit, held = slice(0, n // 2), slice(n // 2, n)
    motion = fit_motion_noise(gt[fit], odom[fit], base.mcl.motion, steps=np.arange(n // 2))
    rn = fit_range_noise(grid, gt[fit], ranges[fit], seq.lidar, max_scans=max_scans, seed=seed)
    lf = fit_likelihood_field(grid, gt[fit], ranges[fit], seq.lidar, base.mcl.likelihood.max_distance_m, max_scans,
                              seed, base.mcl.likelihood.random_term)
    rel = read_relations(relations) if relations else None

    def run(p, part, desc):
        r = track("mcl", grid, seq.lidar, times[part], odom[part], ranges[part], gt[part][0], p, seed=seed,
                  progress=progress, desc=desc)
        m = trajectory_metrics(times[part], r["est"], gt[part], rel, tolerance_s)
        m["pos_mean_m"] = float(np.mean(np.hypot(*(r["est"][:, :2] - gt[part][:, :2]).T)))
        return m

    cands = [("base", base.mcl)] + [(f"fitted, alphas x{k:g}, sigma_hit {'fitted' if sg else 'base'}",
                                     calibrated_params(base.mcl, motion, lf, k, sg))
                                    for k in ALPHA_SCALES for sg in (True, False)]
    figures = [run(p, fit, f"select {i + 1}/{len(cands)}") for i, (_, p) in enumerate(cands)]
    best = choose(figures)
    chosen_name, cal = cands[best]
    if best == 0:
        chosen_name = "base (no fitted candidate tracked the first half better without a worse p95 or maximum)"
    res = {"before": run(base.mcl, held, "held-out: base"), "after": run(cal, held, "held-out: chosen")}
    res["after"]["chosen"] = chosen_name
    out = Path(out)
    doc = config_to_dict(Config(mcl=cal, hybrid=base.hybrid))
    head = (f"# hybridloc calibrate --sequence {seq.path}\n# fitted on the first half: odometry noise: {motion}\n"
            f"# range noise: {rn}\n# likelihood field: {lf}\n# chosen by tracking the first half: {chosen_name}\n")
    out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out, head + yaml.safe_dump(doc, sort_keys=False))
    return CalibrationReport(motion, rn, lf, res["before"], res["after"], out,
                             [(name, m) for (name, _), m in zip(cands, figures)])
