"""Soak test: step a HybridLocalizer through a long simulated run with kidnaps and sensor faults.

The robot drives laps of the reliability room (:mod:`hybridloc.bench.room`: 8 m x 6 m, three boxes,
64-beam LiDAR ray-cast in the grid, a 32 x 24 camera) with a tiny fusion network trained at start-up
(8 epochs on 512 frames, ~5-10 s; validation error ~0.8 m, ~5 deg). Faults, drawn from one seeded generator:

* kidnaps: the replay jumps to another part of the lap while odometry reports no motion;
* dropped camera frames (image None), black images (bursts), stuck LiDAR (the same ranges repeated),
  NaN bursts (all beams, or half of them), zero / huge ranges;
* odometry glitches: NaN readings, one-step kilometre spikes, an odometry frame reset to zero;
* time stamps that repeat or go backwards.

Every step checks the outcome rule: finite pose with wrapped heading, finite symmetric PSD covariance,
a known status, finite particles inside the map bounds, normalized log-weights. It prints RSS (VmRSS of
/proc/self/status) at the start (after a warm-up) and at the end, NaNs and invariant violations seen,
the longest run of each status, recovery after kidnaps and the step time.

    .venv/bin/hybridloc bench soak --steps 100000            # the full soak (~10-15 min on 2 cores)
    .venv/bin/hybridloc bench soak --steps 5000 --json out.json

Exit code 1 if any invariant was violated, RSS grew by more than --max-rss-growth-mb after the warm-up,
the status stayed non-tracking longer than --max-stuck-steps, or the localizer reported 'tracking' more
than 1 m off the ground truth for longer than --max-wrong-tracking-steps in a row (stuck on a wrong pose).
"""

from __future__ import annotations

import json
import math
import tempfile
import time
from pathlib import Path

import numpy as np

from hybridloc.bench import room
from hybridloc.geometry import compose, relative, wrap_angle

HELP = "soak: a long hybrid run in the reliability room with kidnaps and sensor faults (RSS, invariants)"

__all__ = ["run_soak", "soak_failures", "violations", "FaultSchedule", "rss_mb"]


def rss_mb() -> float:
    """Resident set size of this process (MB), from /proc/self/status VmRSS."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return float("nan")


def violations(est, mcl) -> list[str]:
    """Outcome-rule violations of one step (empty list when all is well)."""
    bad = []
    p, c = np.asarray(est.pose), np.asarray(est.cov)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        bad.append("nan_pose")
    elif not -math.pi < p[2] <= math.pi + 1e-12:
        bad.append("heading_not_wrapped")
    if c.shape != (3, 3) or not np.all(np.isfinite(c)):
        bad.append("nan_cov")
    else:
        if not np.allclose(c, c.T, rtol=1e-9, atol=1e-12):
            bad.append("cov_not_symmetric")
        lam = np.linalg.eigvalsh(0.5 * (c + c.T))
        if lam.min() < -1e-9 * max(1.0, abs(lam.max())):
            bad.append("cov_not_psd")
    if est.status not in ("uninitialized", "tracking", "lost", "recovering"):
        bad.append("unknown_status")
    if math.isnan(est.fit) or math.isnan(est.ess):
        bad.append("nan_fit_or_ess")
    if mcl.initialized:
        q = mcl.poses
        x0, y0, x1, y1 = mcl.grid.bounds
        if not np.all(np.isfinite(q)):
            bad.append("nan_particle")
        elif not np.all((q[:, 0] >= x0) & (q[:, 0] <= x1) & (q[:, 1] >= y0) & (q[:, 1] <= y1)):
            bad.append("particle_off_map")
        lw = mcl.log_weights
        if np.isnan(lw).any():
            bad.append("nan_log_weight")
        elif abs(float(np.logaddexp.reduce(lw))) > 1e-6:
            bad.append("weights_not_normalized")
    return bad


class FaultSchedule:
    """Seeded fault generator; ``rates`` are per-step probabilities of starting each fault."""

    RATES = {"kidnap": 1 / 2500, "drop_image": 0.05, "black": 1 / 400, "stuck": 1 / 500, "nan_burst": 1 / 400,
             "half_nan": 1 / 300, "zero_scan": 1 / 2000, "huge_scan": 1 / 2000, "odom_nan": 1 / 500,
             "odom_spike": 1 / 1500, "odom_reset": 1 / 5000, "time_back": 1 / 1000}
    LENGTH = {"black": (5, 40), "stuck": (5, 60), "nan_burst": (3, 25), "half_nan": (5, 40)}

    def __init__(self, rng: np.random.Generator, rates: dict | None = None):
        self.rng = rng
        self.RATES = {**self.RATES, **(rates or {})}
        self.active: dict[str, int] = {}
        self.counts: dict[str, int] = {k: 0 for k in self.RATES}

    def step(self) -> set[str]:
        now = set()
        for k, rate in self.RATES.items():
            if self.active.get(k, 0) > 0:
                self.active[k] -= 1
                now.add(k)
            elif self.rng.random() < rate:
                self.counts[k] += 1
                now.add(k)
                if k in self.LENGTH:
                    self.active[k] = int(self.rng.integers(*self.LENGTH[k]))
        return now


def run_soak(steps: int, seed: int = 0, run_dir=None, particles: int = 200, network_every: int = 2,
             mc_samples: int = 4, warmup: int = 2000, progress: bool = True, rates: dict | None = None) -> dict:
    """Run the soak; returns the figures as a dict (see the module docstring)."""
    from hybridloc.hybrid import HybridLocalizer, HybridParams, InitParams, SwitchParams
    from hybridloc.mcl import MCLParams
    from hybridloc.net import Gate, Predictor

    t_setup = time.monotonic()
    tmp = None
    if run_dir is None:
        tmp = tempfile.TemporaryDirectory(prefix="soak-run-")
        run_dir = Path(tmp.name) / "run"
        room.train_tiny(run_dir, "fusion", epochs=8, n=512, seed=seed)
    grid = room.make_grid()
    pred = Predictor.load(run_dir, mc_samples=mc_samples, seed=seed)
    gate = Gate.load(run_dir, 90)
    loc = HybridLocalizer(grid, pred, gate, room.LIDAR, MCLParams(n_particles=particles),
                          HybridParams(network_every=network_every, init=InitParams(particles=particles),
                                       switch=SwitchParams(candidates=60)),
                          np.random.default_rng(seed))
    rng = np.random.default_rng(seed + 1)
    lap = room.loop_trajectory(4000)  # one lap is ~2,600 steps at 0.4 m/s, 8 Hz
    lap_ranges = room.ranges_at(grid, lap)  # ray cast once in bulk; per-step noise is added below
    lap_images = room.images_at(lap)
    faults = FaultSchedule(np.random.default_rng(seed + 2), rates)
    setup_s = time.monotonic() - t_setup

    idx = 0
    gt = lap[0].copy()
    odom = np.zeros(3)
    t = 0.0
    last_ranges = None
    n_viol: dict[str, int] = {}
    nan_seen = 0
    status_runs: dict[str, int] = {}
    cur_status, cur_run = None, 0
    kidnap_at = None
    recover_steps: list[int] = []
    unrecovered = 0
    # bookkeeping is preallocated and written once (resident from the start), so RSS growth is the localizer's
    errors_tracking = np.full(max(steps, 1), np.nan)
    step_ms = np.full(max(steps, 1), np.nan)
    wrong = 0  # steps reported 'tracking' with a position error > 1 m
    wrong_run, wrong_run_max = 0, 0
    rss0 = rss_mb()
    rss_warm = None
    rss_samples = []
    flags_seen: dict[str, int] = {}
    it = range(steps)
    if progress:
        from tqdm import tqdm

        it = tqdm(it, desc="soak", unit="step", mininterval=2.0)
    t_loop = time.monotonic()
    for k in it:
        f = faults.step()
        # ground truth: next pose of the lap, or a kidnap to another part of it (odometry reports no motion)
        if "kidnap" in f:
            idx = (idx + int(rng.integers(400, 3600))) % len(lap)
            gt = lap[idx].copy()
            if kidnap_at is not None:
                unrecovered += 1
            kidnap_at = k
            d_odom = np.zeros(3)
        else:
            nxt = lap[(idx + 1) % len(lap)]
            d_true = relative(gt, nxt)
            idx = (idx + 1) % len(lap)
            gt = nxt.copy()
            d_odom = d_true + rng.normal(0, [0.002, 0.001, 0.002])
        odom = compose(odom, d_odom)
        if "odom_reset" in f:
            odom = np.zeros(3)
        o = odom.copy()
        if "odom_nan" in f:
            o[int(rng.integers(0, 3))] = np.nan
        elif "odom_spike" in f:
            o = o + [1500.0, -800.0, 0.0]
        # sensors
        ranges = (lap_ranges[idx] + rng.normal(0, 0.01, lap_ranges.shape[1])).astype(np.float32)
        if "stuck" in f and last_ranges is not None:
            ranges = last_ranges
        if "nan_burst" in f:
            ranges = np.full_like(ranges, np.nan)
        elif "half_nan" in f:
            ranges = ranges.copy()
            ranges[rng.random(ranges.shape[0]) < 0.5] = np.nan
        if "zero_scan" in f:
            ranges = np.zeros_like(ranges)
        elif "huge_scan" in f:
            ranges = np.full_like(ranges, 1e30)
        last_ranges = ranges
        img = None if "drop_image" in f else lap_images[idx]
        if "black" in f and img is not None:
            img = np.zeros_like(img)
        t += 0.125
        stamp = t - 1.0 if "time_back" in f else t
        t0 = time.perf_counter()
        est = loc.step(img, ranges, o, stamp=stamp)
        step_ms[k] = (time.perf_counter() - t0) * 1e3
        for fl in est.flags:
            flags_seen[fl] = flags_seen.get(fl, 0) + 1
        bad = violations(est, loc.mcl)
        for b in bad:
            n_viol[b] = n_viol.get(b, 0) + 1
        nan_seen += sum(b.startswith("nan") for b in bad)
        # status runs
        if est.status == cur_status:
            cur_run += 1
        else:
            cur_status, cur_run = est.status, 1
        status_runs[cur_status] = max(status_runs.get(cur_status, 0), cur_run)
        # recovery after a kidnap: error below 0.5 m and 10 deg while tracking
        if est.status != "uninitialized":
            err = math.hypot(est.pose[0] - gt[0], est.pose[1] - gt[1])
            aerr = abs(wrap_angle(est.pose[2] - gt[2]))
            ok = err < 0.5 and aerr < math.radians(10)
            if kidnap_at is not None and ok and est.status == "tracking":
                recover_steps.append(k - kidnap_at)
                kidnap_at = None
            if kidnap_at is None and est.status == "tracking":
                errors_tracking[k] = err
            if est.status == "tracking" and err > 1.0:
                wrong += 1
                wrong_run += 1
                wrong_run_max = max(wrong_run_max, wrong_run)
            else:
                wrong_run = 0
        if k + 1 == min(warmup, steps):
            rss_warm = rss_mb()
        if (k + 1) % 5000 == 0:
            rss_samples.append((k + 1, round(rss_mb(), 1)))
    loop_s = time.monotonic() - t_loop
    if kidnap_at is not None:
        unrecovered += 1
    rss1 = rss_mb()
    if rss_warm is None:
        rss_warm = rss1
    st = step_ms[np.isfinite(step_ms)] if steps else np.zeros(1)
    et = errors_tracking[np.isfinite(errors_tracking)]
    if tmp is not None:
        tmp.cleanup()
    return {
        "steps": steps, "seed": seed, "particles": particles, "network_every": network_every,
        "mc_samples": mc_samples, "setup_s": round(setup_s, 1), "loop_s": round(loop_s, 1),
        "step_ms_median": float(np.median(st)), "step_ms_p99": float(np.percentile(st, 99)),
        "step_ms_max": float(st.max()),
        "rss_start_mb": round(rss0, 1), "rss_after_warmup_mb": round(rss_warm, 1), "rss_end_mb": round(rss1, 1),
        "rss_growth_after_warmup_mb": round(rss1 - rss_warm, 1), "rss_samples": rss_samples,
        "nans_seen": int(nan_seen), "violations": n_viol,
        "faults": faults.counts, "flags_seen": flags_seen,
        "longest_status_run": status_runs,
        "kidnaps": faults.counts["kidnap"], "kidnaps_recovered": len(recover_steps),
        "kidnaps_unrecovered": unrecovered,
        "recover_steps_median": float(np.median(recover_steps)) if recover_steps else None,
        "recover_steps_max": int(max(recover_steps)) if recover_steps else None,
        "tracking_error_median_m": float(np.median(et)) if et.size else None,
        "tracking_error_p90_m": float(np.percentile(et, 90)) if et.size else None,
        "tracking_wrong_steps": int(wrong), "tracking_wrong_longest_run": int(wrong_run_max),
        "reinit_events": len(loc.events), "final_status": est.status if steps else None,
    }


def add_arguments(ap) -> None:
    ap.add_argument("--steps", type=int, default=100_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--particles", type=int, default=200)
    ap.add_argument("--network-every", type=int, default=2)
    ap.add_argument("--mc-samples", type=int, default=4)
    ap.add_argument("--run", default=None, help="a trained run folder of the room (default: train a tiny one)")
    ap.add_argument("--max-rss-growth-mb", type=float, default=50.0)
    ap.add_argument("--max-stuck-steps", type=int, default=3000,
                    help="longest allowed run of a non-tracking status (steps)")
    ap.add_argument("--max-wrong-tracking-steps", type=int, default=2000,
                    help="longest allowed run of 'tracking' more than 1 m off the ground truth (steps)")
    ap.add_argument("--json", default=None, help="also write the figures to this JSON file")


def soak_failures(r: dict, max_rss_growth_mb: float, max_stuck_steps: int, max_wrong_tracking_steps: int) -> list[str]:
    """What broke the outcome rule in soak figures ``r`` (empty: PASS): invariant violations, RSS growth
    after the warm-up, the longest run of a non-tracking status, the longest run of 'tracking' > 1 m off."""
    stuck = max((v for s, v in r["longest_status_run"].items() if s != "tracking"), default=0)
    out = []
    if r["violations"]:
        out.append(f"violations {r['violations']}")
    if r["rss_growth_after_warmup_mb"] > max_rss_growth_mb:
        out.append(f"RSS growth {r['rss_growth_after_warmup_mb']} MB")
    if stuck > max_stuck_steps:
        out.append(f"longest non-tracking run {stuck} steps")
    if r["tracking_wrong_longest_run"] > max_wrong_tracking_steps:
        out.append(f"longest wrong 'tracking' run {r['tracking_wrong_longest_run']} steps")
    return out


def run(a) -> int:
    r = run_soak(a.steps, a.seed, a.run, a.particles, a.network_every, a.mc_samples)
    print(f"soak: {r['steps']} steps in {r['loop_s']:.0f} s (setup {r['setup_s']:.0f} s), step median "
          f"{r['step_ms_median']:.2f} ms, p99 {r['step_ms_p99']:.2f} ms, max {r['step_ms_max']:.1f} ms")
    print(f"RSS: start {r['rss_start_mb']:.1f} MB, after warm-up {r['rss_after_warmup_mb']:.1f} MB, end "
          f"{r['rss_end_mb']:.1f} MB (growth after warm-up {r['rss_growth_after_warmup_mb']:+.1f} MB); samples "
          f"{r['rss_samples']}")
    print(f"NaNs seen: {r['nans_seen']}; invariant violations: {r['violations'] or 0}")
    print(f"faults injected: {r['faults']}")
    print(f"flags seen: {r['flags_seen']}")
    print(f"longest run per status (steps): {r['longest_status_run']}")
    print(f"kidnaps: {r['kidnaps']}, recovered {r['kidnaps_recovered']} (median {r['recover_steps_median']} steps, "
          f"max {r['recover_steps_max']}), not recovered before the next kidnap / end {r['kidnaps_unrecovered']}; "
          f"re-initializations {r['reinit_events']}")
    print(f"tracking error (outside kidnap windows): median {r['tracking_error_median_m']} m, p90 "
          f"{r['tracking_error_p90_m']} m; steps reported 'tracking' more than 1 m off: {r['tracking_wrong_steps']} "
          f"(longest run {r['tracking_wrong_longest_run']})")
    if a.json:
        from hybridloc.io_utils import atomic_write_text

        atomic_write_text(a.json, json.dumps(r, indent=2) + "\n")
    bad = soak_failures(r, a.max_rss_growth_mb, a.max_stuck_steps, a.max_wrong_tracking_steps)
    print("soak: PASS" if not bad else f"soak: FAIL ({'; '.join(bad)})")
    return 0 if not bad else 1
