"""The localization methods compared side by side, behind one small interface.

Every method is built fresh for each run and answers ``step(ref, img, scan, odom, t)`` with a
:class:`StepOut`. Network predictions come from a :class:`PredictionCache` computed once per frame
(one MC-dropout draw per frame, seeded), so all methods of a run see the same network outputs.

Methods (issue 6):

* ``mcl``          known start, no recovery (MCL tracking only; augmented injection and KLD forced off).
* ``amcl``         augmented MCL (w_slow / w_fast uniform injection) with KLD sampling, known start;
                   from a cold start it starts uniform (global localization).
* ``e2e``          the raw network pose each frame.
* ``e2e-gated``    the last gate-accepted network pose, carried forward by odometry.
* ``hybrid``       :class:`~hybridloc.hybrid.HybridLocalizer` with the gate.
* ``hybrid-nogate`` the same, every network output accepted.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from hybridloc.errors import ConfigError
from hybridloc.geometry import compose, relative

__all__ = ["METHODS", "StepOut", "PredictionCache", "make_method"]

METHODS = ("mcl", "amcl", "e2e", "e2e-gated", "hybrid", "hybrid-nogate")
NEEDS_NETWORK = {"e2e", "e2e-gated", "hybrid", "hybrid-nogate"}


@dataclass
class StepOut:
    """pose (3,), status string, whether this step (re-)initialized, and the reason; the scan fit (mean
    per-beam log-likelihood at the estimate, NaN for methods without a filter) and the covariance (3, 3)
    of the estimate (None for methods without one)."""

    pose: np.ndarray
    status: str
    reinit: bool = False
    reason: str | None = None
    network_accepted: bool | None = None
    timings_ms: dict | None = None
    fit: float = float("nan")
    cov: np.ndarray | None = None


class PredictionCache:
    """Network predictions per (sequence index, frame index), plus the gate's verdicts (accepted or not, and
    which modes of a mixture network: ``modes``, None where not recorded)."""

    def __init__(self, preds: dict, accepted: dict, mode: str, lidar, modes: dict | None = None):
        self.preds = preds
        self.accepted = accepted
        self.mode = mode
        self.lidar = lidar
        self.modes = modes or {}

    @classmethod
    def build(cls, predictor, gate, sequences, refs, batch: int = 64, progress: bool = True) -> PredictionCache:
        """Predict every referenced frame once (batched)."""
        from tqdm import tqdm

        keys = sorted({(int(s), int(i)) for s, i in refs})
        preds, acc, modes = {}, {}, {}
        it = range(0, len(keys), batch)
        for b in tqdm(it, desc="network", unit="batch", disable=not progress, leave=False):
            chunk = keys[b:b + batch]
            ranges = np.stack([np.asarray(sequences[s].ranges[i], dtype=np.float32) for s, i in chunk])
            imgs = None
            if predictor.mode != "scan":
                imgs = np.stack([np.asarray(sequences[s].images[i]) for s, i in chunk])
            for k, p in zip(chunk, predictor.predict_batch(imgs, ranges)):
                preds[k] = p
                acc[k] = bool(gate.accept(p)) if gate is not None else True
                if gate is not None and len(getattr(p, "modes", ())) > 1:
                    modes[k] = gate.accepted_modes(p)
        return cls(preds, acc, predictor.mode, predictor.lidar, modes)

    def output(self, ref):
        """The :class:`hybridloc.hybrid.NetworkOutput` of frame ``ref`` = (sequence index, frame index)."""
        from hybridloc.hybrid import NetworkOutput

        return NetworkOutput(self.preds[ref], self.accepted[ref], self.modes.get(ref))


class _MCLMethod:
    def __init__(self, grid, lidar, mcl_params, rng, start_pose, cold: bool, start_std=(0.1, 0.1, 0.05)):
        from hybridloc.mcl import MonteCarloLocalizer

        self.mcl = MonteCarloLocalizer(grid, mcl_params, rng, lidar=lidar)
        self.first = True
        self.cold = cold
        self.start_pose = start_pose
        self.start_cov = np.diag(np.square(start_std))

    def step(self, ref, img, scan, odom, t) -> StepOut:
        reinit, reason = False, None
        if self.first:
            if self.cold:
                self.mcl.init_uniform()
                reason = "init: uniform (global localization)"
            else:
                self.mcl.init_gaussian(self.start_pose, self.start_cov)
                reason = "init: known start pose"
            reinit, self.first = True, False
        est = self.mcl.update(odom, scan)
        return StepOut(est.pose, est.status, reinit, reason, None, est.timings_ms, est.fit, est.cov)


class _E2EMethod:
    def __init__(self, cache: PredictionCache, gated: bool):
        self.cache, self.gated = cache, gated
        self.last_pose = None
        self.last_odom = None

    def step(self, ref, img, scan, odom, t) -> StepOut:
        p = self.cache.preds[ref]
        acc = self.cache.accepted[ref]
        if not self.gated:
            return StepOut(np.asarray(p.pose, float), "tracking", False, None, acc)
        if acc:
            self.last_pose, self.last_odom = np.asarray(p.pose, float), np.asarray(odom, float)
            return StepOut(self.last_pose, "tracking", False, None, True)
        if self.last_pose is None:
            return StepOut(np.asarray(p.pose, float), "uninitialized", False, None, False)
        pose = compose(self.last_pose, relative(self.last_odom, np.asarray(odom, float)))
        return StepOut(pose, "tracking", False, None, False)


class _HybridMethod:
    """The hybrid localizer fed the cached network outputs (:meth:`HybridLocalizer.update`)."""

    def __init__(self, grid, cache: PredictionCache, mcl_params, hybrid_params, rng, use_gate: bool):
        from hybridloc.hybrid import HybridLocalizer

        self.cache = cache
        hp = dataclasses.replace(hybrid_params, gate=dataclasses.replace(hybrid_params.gate, enabled=use_gate))
        self.loc = HybridLocalizer(grid, None, None, cache.lidar, mcl_params, hp, rng)
        self.n_events = 0

    def step(self, ref, img, scan, odom, t) -> StepOut:
        est = self.loc.update(scan, odom, self.cache.output(ref), stamp=t)
        reinit = len(self.loc.events) > self.n_events
        self.n_events = len(self.loc.events)
        return StepOut(est.pose, est.status, reinit, est.reason if reinit else None, est.network_accepted,
                       est.timings_ms, est.fit, est.cov)


def make_method(name: str, grid, lidar, rng, *, cache: PredictionCache | None = None, mcl_params=None,
                amcl_params=None, hybrid_params=None, start_pose=None, cold: bool = False):
    """Build a fresh method instance for one run."""
    from hybridloc.hybrid import HybridParams
    from hybridloc.mcl import MCLParams
    from hybridloc.schema import amcl_from_mcl

    if name not in METHODS:
        raise ConfigError(f"unknown method {name!r}; choose from {', '.join(METHODS)}")
    if name in NEEDS_NETWORK and cache is None:
        raise ConfigError(f"method {name!r} needs a trained network (--model RUN)")
    mcl_params = mcl_params or MCLParams()
    if name == "mcl":
        if start_pose is None and not cold:
            raise ConfigError("method 'mcl' needs a known start pose")
        plain = dataclasses.replace(mcl_params, augmented=dataclasses.replace(mcl_params.augmented, enabled=False),
                                    kld=dataclasses.replace(mcl_params.kld, enabled=False))
        return _MCLMethod(grid, lidar, plain, rng, start_pose, cold)
    if name == "amcl":
        return _MCLMethod(grid, lidar, amcl_params or amcl_from_mcl(mcl_params), rng, start_pose,
                          cold or start_pose is None)
    if name in ("e2e", "e2e-gated"):
        return _E2EMethod(cache, gated=name == "e2e-gated")
    return _HybridMethod(grid, cache, mcl_params, hybrid_params or HybridParams(), rng, use_gate=name == "hybrid")
