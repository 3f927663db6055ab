"""Replay a stream through a method and score it (the core of ``hybridloc replay`` and ``hybridloc kidnap``).

:func:`run_stream` feeds a :class:`~hybridloc.eval.streams.ReplayStream` to a method and records
what it answered; :func:`score_run` turns that into the metrics of DESIGN.md 4.4. Both are plain
functions a notebook can call; :func:`hybridloc.apps.replay.replay` ties them together with files
and figures.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from hybridloc.eval.trajectory import first_correct_time, good_mask, recovery_events
from hybridloc.stats import error_stats, pose_errors

__all__ = ["RunResult", "run_stream", "score_run", "false_reinits", "wrong_reinits"]


@dataclass
class RunResult:
    """What a method answered over a stream.

    Attributes:
        method: name.
        est: (S, 3) estimated poses.
        status: (S,) status strings.
        reinit_steps: steps at which the method (re-)initialized, with ``reasons``.
        accepted: (S,) whether the network output was accepted (False where none).
        step_ms: (S,) wall time of each step (ms); ``timings``: per-stage lists.
        cov: (S, 3, 3) covariance of each estimate (NaN where the method gives none).
    """

    method: str
    est: np.ndarray
    status: list
    reinit_steps: list = field(default_factory=list)
    reasons: list = field(default_factory=list)
    accepted: np.ndarray | None = None
    step_ms: np.ndarray | None = None
    timings: dict = field(default_factory=dict)
    cov: np.ndarray | None = None


def run_stream(method, name: str, stream, progress: bool = False) -> RunResult:
    """Feed every step of ``stream`` to ``method`` (see :mod:`hybridloc.eval.methods`)."""
    from tqdm import tqdm

    n = len(stream)
    est = np.zeros((n, 3))
    status, reinit, reasons = [], [], []
    acc = np.zeros(n, dtype=bool)
    step_ms = np.zeros(n)
    cov = np.full((n, 3, 3), np.nan)
    timings: dict[str, list] = {}
    for k in tqdm(range(n), desc=name, unit="step", disable=not progress, leave=False):
        img, scan, odom, _gt, t = stream.frame(k)
        ref = (int(stream.refs[k, 0]), int(stream.refs[k, 1]))
        t0 = time.perf_counter()
        out = method.step(ref, img, scan, odom, t)
        step_ms[k] = (time.perf_counter() - t0) * 1e3
        est[k] = out.pose
        if out.cov is not None:
            cov[k] = out.cov
        status.append(out.status)
        acc[k] = bool(out.network_accepted)
        if out.reinit:
            reinit.append(k)
            reasons.append(out.reason)
        for key, v in (out.timings_ms or {}).items():
            timings.setdefault(key, []).append(v)
    return RunResult(name, est, status, reinit, reasons, acc, step_ms, timings, cov)


def false_reinits(reinit_steps, kidnap_steps, t, budget_s: float, good=None) -> int:
    """Re-initializations that threw away a correct track: outside every [kidnap, kidnap + budget]
    window and, when ``good`` (per-step bool: error within tolerance) is given, while the estimate just
    before was correct. A late re-initialization that repairs a wrong estimate is not false.

    The first entry of ``reinit_steps`` is the initialization from the cold start (whenever it
    happened) and is never counted.
    """
    t = np.asarray(t)
    n = 0
    for r in list(reinit_steps)[1:]:
        if good is not None and r > 0 and not good[r - 1]:
            continue
        if not any(k <= r and t[r] - t[k] <= budget_s for k in kidnap_steps):
            n += 1
    return n


def wrong_reinits(reinit_steps, kidnap_steps, t, good, hold_s: float = 2.0) -> int:
    """Re-initializations that landed on a wrong pose: ``hold_s`` after the re-initialization the
    estimate is not correct (``good``: per-step bool, error within tolerance). Inside or outside the
    kidnap windows alike: this counts switches to a wrong hypothesis (a look-alike place, a wrong
    network output), not thrown-away tracks. The cold-start initialization (first entry) is not
    counted, nor a re-initialization followed by a kidnap within ``hold_s`` or by the end of the run.
    """
    t = np.asarray(t)
    n = 0
    for r in list(reinit_steps)[1:]:
        j = int(np.searchsorted(t, t[r] + hold_s))
        if j >= len(t) or any(r < k <= j for k in kidnap_steps):
            continue
        n += int(not good[j])
    return n


#: a silent jump: from a correct estimate to one more than this far off (m) or turned (deg) in one step
JUMP_M, JUMP_DEG = 1.0, 45.0


def silent_jumps(pos, yaw_deg, good, reinit_steps, steady, initialized=None) -> int:
    """Steps outside the kidnap windows (``steady``) where a correct estimate (``good`` at the step before)
    became more than :data:`JUMP_M` off or :data:`JUMP_DEG` turned with no re-initialization: the filter
    left a correct track on its own (a particle cluster elsewhere, e.g. from injected proposals, outweighed
    it). A false re-initialization is counted by :func:`false_reinits`, not here. ``initialized`` (per-step
    bool): both steps must have an estimate (what an uninitialized localizer reports is no track)."""
    far = (np.asarray(pos) > JUMP_M) | (np.asarray(yaw_deg) > JUMP_DEG)
    init = np.ones(len(far), bool) if initialized is None else np.asarray(initialized, dtype=bool)
    ok = np.asarray(good, dtype=bool) & init
    k = np.nonzero(np.asarray(steady, dtype=bool)[1:] & init[1:] & ok[:-1] & far[1:])[0] + 1
    r = set(int(i) for i in reinit_steps)
    return int(sum(int(i) not in r for i in k))


def _not_kidnapped_mask(t, kidnap_steps, budget_s: float) -> np.ndarray:
    m = np.ones(len(t), dtype=bool)
    for k in kidnap_steps:
        m[(np.arange(len(t)) >= k) & (t - t[k] <= budget_s)] = False
    return m


def score_run(run: RunResult, stream, budget_s: float = 10.0, hold_s: float = 2.0) -> dict:
    """Metrics of one run: error statistics, recovery events, false re-initializations, timing."""
    pos, yaw = pose_errors(run.est, stream.gt)
    t = stream.t
    ev = recovery_events(t, pos, yaw, stream.kidnap_steps, budget_s, hold_s)
    steady = _not_kidnapped_mask(t, stream.kidnap_steps, budget_s)
    cold = first_correct_time(t, pos, yaw, hold_s)
    first_seg_end = stream.kidnap_steps[0] if stream.kidnap_steps else len(t)
    # tracking error: the first segment (before any kidnap), once the method has converged (its first
    # correct estimate held for hold_s); the same definition for every method
    seg = np.arange(len(t)) < first_seg_end
    if np.isfinite(cold):
        seg &= t >= t[0] + cold + hold_s
    n_steady = int(steady.sum())
    good = good_mask(pos, yaw)
    nfalse = false_reinits(run.reinit_steps, stream.kidnap_steps, t, budget_s, good)
    nlate = false_reinits(run.reinit_steps, stream.kidnap_steps, t, budget_s) - nfalse
    init = np.array([s != "uninitialized" for s in run.status], dtype=bool)
    return {
        "method": run.method,
        "steps": len(t),
        "uninitialized_steps": int((~init).sum()),
        # error statistics over the steps with an estimate (an uninitialized localizer has none)
        "position_error_m": error_stats(pos[init]),
        "orientation_error_deg": error_stats(yaw[init]),
        "tracking_error_m": error_stats(pos[seg]),
        "kidnaps": len(ev),
        "recovered": int(sum(e.recovered for e in ev)),
        "events": [e.to_dict() for e in ev],
        "time_to_first_correct_s": cold,
        "reinits": len(run.reinit_steps),
        "reinit_reasons": run.reasons,
        "false_reinits": nfalse,
        "late_reinits": nlate,
        "wrong_reinits": wrong_reinits(run.reinit_steps, stream.kidnap_steps, t, good, hold_s),
        "silent_jumps": silent_jumps(pos, yaw, good, run.reinit_steps, steady, init),
        "steady_steps": n_steady,
        "false_reinits_per_1000_steps": 1000.0 * nfalse / max(n_steady, 1),
        "network_accept_rate": float(run.accepted.mean()) if run.accepted is not None else None,
        "step_ms": error_stats(run.step_ms) | {"p95": float(np.percentile(run.step_ms, 95))},
        "stage_ms_median": {k: float(np.median(v)) for k, v in run.timings.items()},
    }

