"""``replay(...)``: one sequence through one method, with files and figures (what ``hybridloc replay`` runs).

Writes to ``out``:

* ``estimate.tum``, ``groundtruth.tum`` — TUM trajectories (``t x y z qx qy qz qw``), readable by evo;
  the estimate holds the steps after the first initialization (an uninitialized localizer has no pose);
* ``metrics.json`` — see :func:`hybridloc.eval.replay.score_run` (keys documented in docs/replay_and_kidnap.md);
* ``trajectory.png`` (map, ground truth, estimate, accepted / rejected network poses, kidnaps),
  ``errors.png`` (error and status over time), and ``particles.gif`` with ``animate=True``;
* with ``bag``: the result as a ROS 2 bag (:mod:`hybridloc.formats.resultbag`: the estimate as
  ``/amcl_pose``, ``map -> odom`` on ``/tf``, the particles as ``/particle_cloud``).

The TUM files keep the log's own stamps (a kidnap stream continues the first segment's clock), so
``hybridloc relations --trajectory OUT/estimate.tum --relations REL`` finds the log's relations; with
``relations`` the relation error is in ``metrics.json`` (key ``relations``) and in the summary.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.errors import ConfigError, SequenceError

__all__ = ["replay", "ReplayReport"]


@dataclass
class ReplayReport:
    """What replay() returns: the metrics dict, the run (:class:`~hybridloc.eval.replay.RunResult`), the
    stream (:class:`~hybridloc.eval.streams.ReplayStream`) and the output folder."""

    metrics: dict
    run: object
    stream: object
    out: Path

    def summary_text(self) -> str:
        """The lines ``hybridloc replay`` prints: errors, kidnaps recovered, re-initializations, step time."""
        m = self.metrics
        pe, oe = m["position_error_m"], m["orientation_error_deg"]
        lines = [f"method {m['method']}: {m['steps']} steps ({m['uninitialized_steps']} before the first "
                 f"initialization)" if m["uninitialized_steps"] else f"method {m['method']}: {m['steps']} steps",
                 f"  position error: mean {pe['mean']:.3f} m, median {pe['median']:.3f} m, max {pe['max']:.3f} m",
                 f"  heading error:  mean {oe['mean']:.2f} deg, median {oe['median']:.2f} deg"]
        if m["kidnaps"]:
            ttr = [e["time_to_recover_s"] for e in m["events"] if e["recovered"]]
            lines.append(f"  kidnaps: {m['recovered']}/{m['kidnaps']} recovered"
                         + (f", median time to recover {np.median(ttr):.2f} s" if ttr else ""))
        if m.get("relations"):
            r = m["relations"]
            lines.append(f"  relations: {r['n']}/{r['n_total']}, translational {r['trans_mean_m']:.4f} m, "
                         f"rotational {r['rot_mean_deg']:.3f} deg")
        lines.append(f"  re-initializations: {m['reinits']} ({m['false_reinits']} outside kidnap windows)")
        lines.append(f"  step time (network outputs precomputed in batches): median {m['step_ms']['median']:.1f} ms, "
                     f"p95 {m['step_ms']['p95']:.1f} ms")
        return "\n".join(lines)


def _siblings(seq):
    """Other sequences of the same dataset folder (for kidnaps into another sequence)."""
    from hybridloc.formats import is_sequence_dir, read_sequence

    out = []
    for p in sorted(Path(seq.path).parent.iterdir()):
        if p.name != Path(seq.path).name and not p.name.startswith(".") and is_sequence_dir(p):
            try:
                s = read_sequence(p)
            except SequenceError:
                continue
            if s.gt is not None and s.lidar == seq.lidar and s.map_path == seq.map_path:
                out.append(s)
    return out


def replay(sequence, out, method: str | None = None, map_path=None, model=None, config=None, kidnaps: int = 0,
           seed: int = 0, mc_samples: int = 32, animate: bool = False, progress: bool = True,
           figures: bool = True, relations=None, tolerance_s: float = 0.002, bag=None,
           runtime: str = "torch") -> ReplayReport:
    """Replay ``sequence`` (path or SequenceReader) through ``method`` and write the report to ``out``.

    ``relations``: a Kümmerle .relations file whose error goes into the metrics (stamps matched to scans
    within ``tolerance_s``); ``bag``: a path for the ROS 2 result bag (must not exist); ``runtime``: the network's
    runtime, ``torch`` or ``onnx`` (RUN/model.onnx, :mod:`hybridloc.net.runtime`).
    """
    if bag is not None and Path(bag).exists():
        raise ConfigError(f"{bag}: exists; refusing to overwrite a bag")
    from hybridloc.apps.files import write_json
    from hybridloc.eval.methods import NEEDS_NETWORK, PredictionCache, make_method
    from hybridloc.eval.replay import run_stream, score_run
    from hybridloc.eval.streams import kidnap_stream, plain_stream
    from hybridloc.formats import read_sequence
    from hybridloc.formats.tum import write_tum
    from hybridloc.grid import load_map
    from hybridloc.schema import load_config

    seq = read_sequence(sequence) if not hasattr(sequence, "ranges") else sequence
    if seq.gt is None:
        raise SequenceError(f"{seq.path}: replay needs ground truth to score the estimate")
    method = method or ("hybrid" if model else "mcl")
    mp = map_path or seq.map_path
    if mp is None:
        raise ConfigError(f"{seq.path}: the sequence names no map; pass --map MAP.yaml")
    grid = load_map(mp)
    lc = load_config(config)
    mcl_params, hybrid_params = lc.mcl, lc.hybrid
    rng = np.random.default_rng(seed)
    if kidnaps > 0:
        pool = [seq] + _siblings(seq)
        dur = float(seq.times[-1] - seq.times[0]) if len(seq) > 1 else 0.0
        seg = max(dur / (kidnaps + 1), 12.5)
        stream = kidnap_stream(pool, kidnaps, np.random.default_rng([seed, 7]), segment_s=seg)
    else:
        stream = plain_stream(seq)
    cache = None
    if method in NEEDS_NETWORK:
        if model is None:
            raise ConfigError(f"method {method!r} needs --model RUN (a trained network)")
        from hybridloc.net import Gate
        from hybridloc.net.runtime import load_predictor

        pred = load_predictor(model, runtime, mc_samples=mc_samples, seed=seed)
        gate = Gate.load(model, percentile=int(hybrid_params.gate.percentile))
        cache = PredictionCache.build(pred, gate, stream.sequences, stream.refs, progress=progress)
    m = make_method(method, grid, seq.lidar, rng, cache=cache, mcl_params=mcl_params, hybrid_params=hybrid_params,
                    amcl_params=lc.amcl, start_pose=stream.gt[0])
    snaps, clouds = [], []
    if (animate or bag is not None) and (hasattr(m, "loc") or hasattr(m, "mcl")):
        _record_particles(m, max(1, len(stream) // 120) if animate else 0, snaps, clouds if bag else None)
    run = run_stream(m, method, stream, progress=progress)
    metrics = score_run(run, stream, budget_s=10.0)
    metrics.update({"sequence": str(seq.path), "map": str(mp), "model": str(model) if model else None,
                    "kidnap_steps": stream.kidnap_steps, "seed": seed})
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    has_est = np.array([s != "uninitialized" for s in run.status], dtype=bool)  # no estimate before init
    if relations is not None:
        from hybridloc.formats.relations import read_relations, relation_error

        r = relation_error(stream.t[has_est], run.est[has_est], read_relations(relations), tolerance_s=tolerance_s)
        metrics["relations"] = dict(r.summary(), file=str(relations), tolerance_s=tolerance_s)
    write_tum(out / "estimate.tum", stream.t[has_est], run.est[has_est])
    write_tum(out / "groundtruth.tum", stream.t, stream.gt)
    write_json(out / "metrics.json", metrics)
    if bag is not None:
        from hybridloc.formats.resultbag import write_result_bag

        cov = np.where(np.isfinite(run.cov), run.cov, 0.0)
        write_result_bag(bag, stream.t[has_est], run.est[has_est], cov[has_est], stream.odom[has_est],
                         [c for c, h in zip(clouds, has_est) if h] if clouds else None)
    if figures:
        net_poses = None
        if cache is not None:
            net_poses = np.array([cache.preds[(int(s), int(i))].pose for s, i in stream.refs])
        _figures(out, grid, stream, run, net_poses, snaps)
    return ReplayReport(metrics, run, stream, out)


def _record_particles(m, every: int, snaps: list, clouds: list | None, cloud_size: int = 100) -> None:
    """Wrap ``m.step`` to keep (step, 1500 particles) every ``every`` steps in ``snaps`` (0: none) and, with
    ``clouds``, ``cloud_size`` particles of every step (for the result bag)."""
    mcl = m.loc.mcl if hasattr(m, "loc") else m.mcl
    orig_step = m.step
    count = 0

    def pick(k):
        return mcl.poses[np.linspace(0, mcl.n - 1, min(mcl.n, k)).astype(int)].copy() if mcl.n else np.zeros((0, 3))

    def step_and_record(ref, img, scan, odom, t):
        nonlocal count
        o = orig_step(ref, img, scan, odom, t)
        if every and count % every == 0 and mcl.n:
            snaps.append((count, pick(1500)))
        if clouds is not None:
            clouds.append(pick(cloud_size))
        count += 1
        return o

    m.step = step_and_record


def _figures(out: Path, grid, stream, run, net_poses, snaps) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hybridloc.apps.files import save_png
    from hybridloc.eval.plots import plot_error_status, plot_particles, plot_replay_trajectory
    from hybridloc.io_utils import atomic_path
    from hybridloc.stats import pose_errors

    w, h = grid.size_m
    shown = run.est.copy()
    shown[np.array([s == "uninitialized" for s in run.status], dtype=bool)] = np.nan  # no estimate yet
    fig, ax = plt.subplots(figsize=(9, max(4, 9 * h / max(w, 1e-9))))
    plot_replay_trajectory(ax, grid, stream.gt, shown, net_poses, run.accepted, stream.kidnap_steps,
                           title=f"{run.method}: estimate vs ground truth")
    save_png(fig, out / "trajectory.png")
    plt.close(fig)
    pos, yaw = pose_errors(run.est, stream.gt)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(10, 5), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    plot_error_status(a1, a2, stream.t - stream.t[0], pos, yaw, run.status, stream.kidnap_steps, budget_s=10.0)
    save_png(fig, out / "errors.png")
    plt.close(fig)
    if snaps:
        from matplotlib.animation import FuncAnimation, PillowWriter

        fig, ax = plt.subplots(figsize=(7, max(3, 7 * h / max(w, 1e-9))))

        def draw(i):
            ax.clear()
            k, poses = snaps[i]
            plot_particles(ax, grid, poses, stream.gt[k], run.est[k])
            ax.set_title(f"step {k}  t={stream.t[k] - stream.t[0]:.1f} s  {run.status[k]}")

        anim = FuncAnimation(fig, draw, frames=len(snaps))
        with atomic_path(out / "particles.gif", ".gif") as tmp:
            anim.save(tmp, writer=PillowWriter(fps=8))
        plt.close(fig)
