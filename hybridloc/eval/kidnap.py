"""The kidnapping-recovery experiment: several methods on the same kidnaps, seeded, in parallel.

A *trial* is one :func:`~hybridloc.eval.streams.kidnap_stream` over the test split with
``kidnaps_per_trial`` teleports. Every method runs on the same stream with the same cached
network predictions, so the comparison is paired. Trials run through
:func:`hybridloc.eval.backends.run_tasks` (serially, in a process pool of ``workers`` or on Ray with
``backend='ray'``), each worker built by :class:`TrialRunner`; trial ``i`` uses seed ``seed + i``
whatever the backend, so the results are the same.

Per method (issue 6): recovery rate within the budget, time to recover (median, p90), error after
recovery, false re-initializations per 1,000 steady steps, tracking error before the first kidnap,
and the time to a first correct estimate from a cold start (a separate cold-start run per trial:
``hybrid`` starts uninitialized, ``amcl`` starts uniform, ``mcl`` is given the start).

For the network methods also what the network itself offered (:func:`network_offers`): after how many
kidnaps one of its outputs put a mode near the truth (:data:`OFFER_RADIUS_M`, :data:`OFFER_HEADING_RAD`)
within the budget — accepted modes for the gated methods, any mode for ``hybrid-nogate`` and ``e2e``. A
hybrid that recovers about as often as its network offers is limited by the network, not by the filter.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from hybridloc.errors import ConfigError
from hybridloc.eval.backends import run_tasks
from hybridloc.eval.methods import METHODS, NEEDS_NETWORK, make_method
from hybridloc.eval.replay import run_stream, score_run
from hybridloc.eval.streams import kidnap_stream
from hybridloc.geometry import angle_diff

if TYPE_CHECKING:
    from hybridloc.hybrid import HybridParams
    from hybridloc.mcl import MCLParams

__all__ = ["KidnapConfig", "TrialRunner", "run_trial", "run_experiment", "summarize", "tracking_vs_mcl",
           "summary_markdown", "config_dict", "network_offers", "OFFER_RADIUS_M", "OFFER_HEADING_RAD"]

#: A network output offers the robot's place when one of its modes lies within this distance (m) ...
OFFER_RADIUS_M = 1.0
#: ... and this heading (rad, 10 deg: the recovery criterion's) of the truth.
OFFER_HEADING_RAD = math.radians(10.0)
#: The methods whose network outputs count ungated (every mode of every output).
UNGATED = ("e2e", "hybrid-nogate")


def _mcl_defaults():
    from hybridloc.mcl import MCLParams

    return MCLParams()


def _hybrid_defaults():
    from hybridloc.hybrid import HybridParams

    return HybridParams()


@dataclass
class KidnapConfig:
    """Settings of the kidnapping experiment (its defaults are the ``hybridloc kidnap`` defaults).

    Attributes:
        methods: which of METHODS to run.
        trials: number of trials; kidnaps_per_trial teleports each.
        segment_s: time between kidnaps (s); must exceed budget_s + hold_s.
        budget_s: recovery budget (s); hold_s: how long the error must stay below tolerance (s).
        min_jump_m: each teleport moves the robot at least this far (m).
        seed: trial i uses seed + i.
        cold_start: also run each method from a cold start to time the first correct estimate.
        mcl, hybrid: the parsed parameters every method of every trial is built with (picklable).
        amcl: the parameters of the ``amcl`` method (None: ``mcl`` with KLD sampling and augmented injection).
    """

    methods: tuple = METHODS
    trials: int = 10
    kidnaps_per_trial: int = 10
    segment_s: float = 15.0
    budget_s: float = 10.0
    hold_s: float = 2.0
    min_jump_m: float = 3.0
    seed: int = 0
    cold_start: bool = True
    mcl: MCLParams = field(default_factory=_mcl_defaults)  # imported when needed: keeps `hybridloc --help` fast
    hybrid: HybridParams = field(default_factory=_hybrid_defaults)
    amcl: MCLParams | None = None

    def __post_init__(self):
        bad = [m for m in self.methods if m not in METHODS]
        if bad:
            raise ConfigError(f"unknown method(s) {bad}; choose from {', '.join(METHODS)}")
        if self.segment_s < self.budget_s + self.hold_s:
            raise ConfigError(f"segment_s ({self.segment_s}) must be >= budget_s + hold_s "
                              f"({self.budget_s + self.hold_s})")
        if self.trials < 1 or self.kidnaps_per_trial < 0:
            raise ConfigError("trials must be >= 1 and kidnaps_per_trial >= 0")


def network_offers(stream, cache, budget_s: float, gated: bool = True, radius_m: float = OFFER_RADIUS_M,
                   heading_rad: float = OFFER_HEADING_RAD) -> list[float]:
    """What the network offered after each kidnap of ``stream``: per kidnap the time (s) from the teleport to the
    first output within ``budget_s`` with a mode within ``radius_m`` and ``heading_rad`` of the truth (accepted
    outputs and their accepted modes with ``gated``, else every mode of every output), NaN where none did.
    ``cache``: the :class:`~hybridloc.eval.methods.PredictionCache` the methods run on."""
    out = []
    for k0 in stream.kidnap_steps:
        first = float("nan")
        for k in range(k0, len(stream)):
            dt = float(stream.t[k] - stream.t[k0])
            if dt > budget_s:
                break
            net = cache.output((int(stream.refs[k, 0]), int(stream.refs[k, 1])))
            if gated and not net.accepted:
                continue
            modes = [m for m, _ in net.components()] if gated else net.prediction.modes  # never empty
            gt = stream.gt[k]
            if any(math.hypot(m.pose[0] - gt[0], m.pose[1] - gt[1]) <= radius_m
                   and abs(float(angle_diff(m.pose[2], gt[2]))) <= heading_rad for m in modes):
                first = dt
                break
        out.append(first)
    return out


def run_trial(trial: int, cfg: KidnapConfig, grid, sequences, cache, lidar) -> dict:
    """One trial: build the stream from seed + trial, run every method on it, score each; with a network
    (``cache``), also :func:`network_offers` (``network_offers_s`` gated, ``network_offers_ungated_s``)."""
    mcl_params, hybrid_params = cfg.mcl, cfg.hybrid
    seed = cfg.seed + trial
    stream = kidnap_stream(sequences, cfg.kidnaps_per_trial, np.random.default_rng(seed), cfg.segment_s,
                           cfg.min_jump_m)
    out = {"trial": trial, "seed": seed, "steps": len(stream), "kidnap_steps": list(stream.kidnap_steps),
           "methods": {}}
    if cache is not None and set(cfg.methods) & NEEDS_NETWORK:
        out["network_offers_s"] = network_offers(stream, cache, cfg.budget_s, gated=True)
        out["network_offers_ungated_s"] = network_offers(stream, cache, cfg.budget_s, gated=False)
    for k, name in enumerate(cfg.methods):
        rng = np.random.default_rng([seed, k])
        m = make_method(name, grid, lidar, rng, cache=cache, mcl_params=mcl_params, hybrid_params=hybrid_params,
                        amcl_params=cfg.amcl, start_pose=stream.gt[0])
        res = score_run(run_stream(m, name, stream), stream, cfg.budget_s, cfg.hold_s)
        if cfg.cold_start and name != "mcl":
            cold_stream = kidnap_stream(sequences, 0, np.random.default_rng([seed, 99]), cfg.segment_s * 2,
                                        cfg.min_jump_m)
            mc = make_method(name, grid, lidar, np.random.default_rng([seed, k, 1]), cache=cache,
                             mcl_params=mcl_params, hybrid_params=hybrid_params, amcl_params=cfg.amcl, start_pose=None,
                             cold=True)
            res["cold_start_s"] = score_run(run_stream(mc, name, cold_stream), cold_stream, cfg.budget_s,
                                            cfg.hold_s)["time_to_first_correct_s"]
        out["methods"][name] = res
    return out


class TrialRunner:
    """The worker of one process: reads the map and the sequences from their paths once, then runs trials.

    ``TrialRunner(cfg, map_path, seq_paths, cache, lidar)(trial)`` is :func:`run_trial` on them.
    """

    def __init__(self, cfg: KidnapConfig, map_path: str, seq_paths: list[str], cache, lidar):
        from hybridloc.formats import read_sequence
        from hybridloc.grid import load_map

        self.cfg, self.cache, self.lidar = cfg, cache, lidar
        self.grid = load_map(map_path)
        self.sequences = [read_sequence(p) for p in seq_paths]

    def __call__(self, trial: int) -> dict:
        return run_trial(trial, self.cfg, self.grid, self.sequences, self.cache, self.lidar)


def run_experiment(cfg: KidnapConfig, map_path, sequences, cache, lidar, workers: int = 2, backend: str = "process",
                   progress: bool = True) -> list[dict]:
    """Run ``cfg.trials`` trials; returns one dict per trial (ordered by trial index).

    ``backend``: 'process' (serial when ``workers <= 1``, else a spawn pool) or 'ray'; see
    :func:`hybridloc.eval.backends.run_tasks`. The workers re-read the map and sequences from their paths.
    """
    args = (cfg, str(map_path), [str(s.path) for s in sequences], cache, lidar)
    return run_tasks(range(cfg.trials), TrialRunner, args, backend=backend, workers=workers, progress=progress,
                     desc="trials")


def _pct(v, q):
    v = [x for x in v if np.isfinite(x)]
    return float(np.percentile(v, q)) if v else float("nan")


def summarize(results: list[dict], cfg: KidnapConfig) -> dict:
    """Aggregate trials per method."""
    summary = {}
    for name in cfg.methods:
        runs = [r["methods"][name] for r in results]
        events = [e for r in runs for e in r["events"]]
        ttr = [e["time_to_recover_s"] for e in events if e["recovered"]]
        err_after = [e["error_after_m"] for e in events if e["recovered"]]
        steady = sum(r["steady_steps"] for r in runs)
        nfalse = sum(r["false_reinits"] for r in runs)
        nlate = sum(r.get("late_reinits", 0) for r in runs)
        nwrong = sum(r.get("wrong_reinits", 0) for r in runs)
        njump = sum(r.get("silent_jumps", 0) for r in runs)
        track = [r["tracking_error_m"]["mean"] for r in runs if r["tracking_error_m"]["count"]]
        cold = [r.get("cold_start_s", float("nan")) for r in runs]
        step_med = [r["step_ms"]["median"] for r in runs]
        summary[name] = {
            "kidnaps": len(events),
            "recovered": int(sum(e["recovered"] for e in events)),
            "recovery_rate": (sum(e["recovered"] for e in events) / len(events)) if events else float("nan"),
            "time_to_recover_median_s": _pct(ttr, 50),
            "time_to_recover_p90_s": _pct(ttr, 90),
            "error_after_recovery_m": float(np.mean(err_after)) if err_after else float("nan"),
            "false_reinits": nfalse,
            "late_reinits": nlate,
            "wrong_reinits": nwrong,
            "silent_jumps": njump,
            "steady_steps": steady,
            "false_reinits_per_1000_steps": 1000.0 * nfalse / max(steady, 1),
            "tracking_error_mean_m": float(np.mean(track)) if track else float("nan"),
            "cold_start_median_s": _pct(cold, 50),
            "cold_start_found": int(sum(np.isfinite(c) for c in cold)),
            "step_ms_median": float(np.median(step_med)),
        }
        if name in NEEDS_NETWORK and all("network_offers_s" in r for r in results):
            key = "network_offers_ungated_s" if name in UNGATED else "network_offers_s"
            offers = [t for r in results for t in r[key]]
            summary[name]["network_offered"] = int(sum(np.isfinite(t) for t in offers))
            summary[name]["network_offer_median_s"] = _pct(offers, 50)
    if "mcl" in cfg.methods:
        for name in cfg.methods:
            summary[name].update(tracking_vs_mcl(results, name))
    return summary


def tracking_vs_mcl(results: list[dict], name: str) -> dict:
    """Tracking error against ``mcl`` on the same trials: the mean over the trials where both methods
    converged in the first segment (``mcl`` is given its start; a method that starts cold and never
    converges there has no tracking steps, and averaging it over other trials would compare different
    stretches of road). ``tracking_ratio_vs_mcl`` = method mean / mcl mean on those trials."""
    pairs = [(r["methods"][name]["tracking_error_m"]["mean"], r["methods"]["mcl"]["tracking_error_m"]["mean"])
             for r in results
             if r["methods"][name]["tracking_error_m"]["count"] and r["methods"]["mcl"]["tracking_error_m"]["count"]]
    if not pairs:
        return {"tracking_paired_trials": 0, "tracking_paired_m": float("nan"), "tracking_paired_mcl_m": float("nan"),
                "tracking_ratio_vs_mcl": float("nan")}
    a, b = (float(np.mean(v)) for v in zip(*pairs))
    return {"tracking_paired_trials": len(pairs), "tracking_paired_m": a, "tracking_paired_mcl_m": b,
            "tracking_ratio_vs_mcl": a / b if b > 0 else float("nan")}


def _f(v, fmt="{:.2f}"):
    return "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else fmt.format(v)


def _ratio(s: dict) -> str:
    if not s.get("tracking_paired_trials"):
        return "n/a"
    return f"{s['tracking_ratio_vs_mcl']:.2f} ({s['tracking_paired_trials']} trials)"


def summary_markdown(summary: dict, cfg: KidnapConfig, title: str = "Kidnapping recovery") -> str:
    """The summary of :func:`summarize` as a Markdown table (what ``summary.md`` holds)."""
    lines = [f"# {title}", "",
             f"{cfg.trials} trials x {cfg.kidnaps_per_trial} kidnaps, budget {cfg.budget_s:g} s, recovered = "
             f"error < 0.5 m and 10 deg held {cfg.hold_s:g} s; seed {cfg.seed}.", "",
             "| method | recovered | rate | TTR median (s) | TTR p90 (s) | error after (m) | false reinit / 1k steps "
             "| wrong switches | silent jumps | tracking error (m) | tracking / mcl, same trials "
             "| cold start median (s) | step median (ms) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, s in summary.items():
        lines.append(
            f"| {name} | {s['recovered']}/{s['kidnaps']} | {_f(100 * s['recovery_rate'], '{:.1f} %')} | "
            f"{_f(s['time_to_recover_median_s'])} | {_f(s['time_to_recover_p90_s'])} | "
            f"{_f(s['error_after_recovery_m'], '{:.3f}')} | {_f(s['false_reinits_per_1000_steps'], '{:.3f}')} | "
            f"{s.get('wrong_reinits', 0)} | {s.get('silent_jumps', 0)} | "
            f"{_f(s['tracking_error_mean_m'], '{:.3f}')} | {_ratio(s)} | {_f(s['cold_start_median_s'])} "
            f"({s['cold_start_found']} found) | {_f(s['step_ms_median'], '{:.1f}')} |")
    offered = [(n, s) for n, s in summary.items() if "network_offered" in s]
    if offered:
        lines += ["", f"What the network offered: kidnaps after which an output had a mode within {OFFER_RADIUS_M:g} m "
                  f"and {math.degrees(OFFER_HEADING_RAD):g} deg of the truth within the budget (accepted modes; every "
                  f"mode for {' and '.join(UNGATED)}); a method that recovers about as often is limited by its "
                  "network.", ""]
        lines += [f"- {n}: {s['network_offered']}/{s['kidnaps']}, first offer median "
                  f"{_f(s['network_offer_median_s'])} s after the teleport" for n, s in offered]
    return "\n".join(lines) + "\n"


def config_dict(cfg: KidnapConfig) -> dict:
    """The settings as plain data for results.json (``mcl`` and ``hybrid``: every parameter, nested)."""
    d = asdict(cfg)
    d["methods"] = list(cfg.methods)
    return d

