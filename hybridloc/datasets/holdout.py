"""Fit and score a relation pose graph: the scan-odometry time offset, the noise model, the solve, and
the k-fold hold-out error of the relations.

:func:`solve_relations` is the whole fit on one set of relations: the time offset between the scan
stamps and the odometry (:func:`fit_time_offset`), the graph (:func:`~.relgraph.build_graph`), the
noise model (:func:`~.noisefit.fit_paired` then :func:`~.noisefit.fit_vce`) and the robust solve.
:func:`holdout_error` cuts the relations into k folds, solves without each fold and measures the
Kümmerle relation error of the fold at the solved poses (so every relation, loop closures
included, is scored once by a solve that did not see it).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hybridloc.datasets.noisefit import NoiseModel, fit_paired, fit_vce, paired_nll
from hybridloc.datasets.relgraph import RELATION, PoseGraph, build_graph, components
from hybridloc.errors import InputError
from hybridloc.formats.relations import Relations, relation_errors
from hybridloc.geometry import poses_at, relative

__all__ = ["LOOP_CLOSURE_S", "GraphFit", "fit_time_offset", "solve_relations", "holdout_error", "error_summary"]

#: Relations whose stamps are more than this apart (s) are counted as loop closures in the reports.
LOOP_CLOSURE_S = 30.0


@dataclass
class GraphFit:
    """One fit of a relation pose graph.

    Attributes:
        graph: the pose graph; poses: (N, 3) solved node poses; model: the fitted noise model.
        time_offset_s: the odometry is read at scan stamp + this (s).
        odom: (S, 3) odometry at every scan, shifted by the offset; info: fit details.
    """

    graph: PoseGraph
    poses: np.ndarray
    model: NoiseModel
    time_offset_s: float
    odom: np.ndarray
    info: dict = field(default_factory=dict)


def fit_time_offset(scan_stamps, odom_stamps, odom_poses, relations: Relations, tolerance_s: float,
                    max_odom_gap_s: float, max_offset_s: float = 0.5, where: str = "relations") -> tuple[float, dict]:
    """Maximum-likelihood time offset δ (s) between scans and odometry (odometry read at t + δ).

    The paired discrepancies (:func:`~.noisefit.paired_discrepancies`) are scored under the model
    fitted at δ = 0 on a grid of 0.02 s over [-max_offset_s, max_offset_s], refined by bounded
    Brent search around the best grid point (a sensor latency calibration).

    Returns ``(δ, info)`` with info = {nll_at_0, nll} (mean nats per pair).
    """
    from scipy.optimize import minimize_scalar

    def graph_at(dt):
        return build_graph(scan_stamps, poses_at(odom_stamps, odom_poses, np.asarray(scan_stamps) + dt),
                           odom_stamps, relations, tolerance_s, max_odom_gap_s, where)

    m0, _ = fit_paired(graph_at(0.0))

    def nll(dt):
        return paired_nll(graph_at(float(dt)), m0)[0]

    grid = np.arange(-max_offset_s, max_offset_s + 1e-9, 0.02)
    vals = np.array([nll(dt) for dt in grid])
    b = int(np.argmin(vals))
    lo, hi = grid[max(b - 1, 0)], grid[min(b + 1, grid.size - 1)]
    res = minimize_scalar(nll, bounds=(lo, hi), method="bounded", options={"xatol": 1e-3})
    best = float(res.x) if res.fun < vals[b] else float(grid[b])
    return best, {"nll_at_0": float(nll(0.0)), "nll": float(min(res.fun, vals[b]))}


def solve_relations(scan_stamps, odom_stamps, odom_poses, relations: Relations, tolerance_s: float = 0.001,
                    max_odom_gap_s: float = 5.0, time_offset: bool = True, drop=None,
                    where: str = "relations") -> GraphFit:
    """The whole fit on ``relations`` (see the module docstring).

    Args:
        scan_stamps: (S,) scan stamps (s); odom_stamps (M,), odom_poses (M, 3): the raw odometry.
        relations: the relations; tolerance_s, max_odom_gap_s: see :func:`~.relgraph.build_graph`.
        time_offset: fit the scan-odometry time offset (else 0).
        drop: (K,) bool over ``relations``: relations left out of the fit (their stamps stay nodes).
        where: names the input files in errors.
    """
    keep = np.ones(len(relations), bool) if drop is None else ~np.asarray(drop, bool)
    if time_offset:
        dt, tinfo = fit_time_offset(scan_stamps, odom_stamps, odom_poses, relations.subset(keep), tolerance_s,
                                    max_odom_gap_s, where=where)
    else:
        dt, tinfo = 0.0, {}
    odom = poses_at(odom_stamps, odom_poses, np.asarray(scan_stamps) + dt)
    g = build_graph(scan_stamps, odom, odom_stamps, relations, tolerance_s, max_odom_gap_s, where)
    if drop is not None:
        g = g.subgraph((g.kind != RELATION) | keep[np.maximum(g.rel_idx, 0)])
    start, pinfo = fit_paired(g)
    model, x, vinfo = fit_vce(g, start)
    info = {"time_offset": tinfo, "paired_fit": pinfo, "vce": vinfo}
    return GraphFit(g, x, model, dt, odom, info)


def error_summary(trans_m, rot_rad, loop) -> dict:
    """Mean / median / max / std of translational (m) and rotational (deg) errors, all and loop closures."""
    tr = np.asarray(trans_m, np.float64)
    rd = np.rad2deg(np.asarray(rot_rad, np.float64))
    lp = np.asarray(loop, bool)

    def stats(m):
        if not m.any():
            return {"n": 0}
        return {"n": int(m.sum()), "trans_mean_m": float(tr[m].mean()), "trans_median_m": float(np.median(tr[m])),
                "trans_max_m": float(tr[m].max()), "trans_std_m": float(tr[m].std()),
                "rot_mean_deg": float(rd[m].mean()), "rot_max_deg": float(rd[m].max())}

    out = stats(np.ones(tr.shape[0], bool))
    out["loop_closures"] = stats(lp)
    return out


def holdout_error(scan_stamps, odom_stamps, odom_poses, relations: Relations, folds: int = 10, seed: int = 0,
                  tolerance_s: float = 0.001, max_odom_gap_s: float = 5.0, time_offset: bool = True,
                  where: str = "relations", progress: bool = False) -> dict:
    """k-fold hold-out relation error (see the module docstring).

    The relations that the full graph uses are dealt at random (``seed``) into ``folds`` folds of
    equal size. A held-out relation without which the graph would fall apart (its two nodes tied
    by nothing else, e.g. across a gap in the odometry) stays in the solve and is not scored
    (``unscored``). Returns :func:`error_summary` of the scored relations plus ``folds``, ``seed``,
    ``unscored``, ``per_fold_trans_mean_m`` and ``loop_closure_s``.
    """
    if folds < 2:
        raise InputError(f"holdout_error: need at least 2 folds, got {folds}")
    full = build_graph(scan_stamps, poses_at(odom_stamps, odom_poses, scan_stamps), odom_stamps, relations,
                       tolerance_s, max_odom_gap_s, where)
    rel_e = np.nonzero(full.kind == RELATION)[0]
    used = full.rel_idx[rel_e]
    fold = np.random.default_rng(seed).permutation(used.size) % folds
    tr, rot = np.zeros(used.size), np.zeros(used.size)
    scored = np.ones(used.size, bool)
    it = range(folds)
    if progress:
        from tqdm import tqdm

        it = tqdm(it, desc="hold-out folds", unit="fold")
    per_fold = []
    for f in it:
        held = fold == f
        _keep_connected(full, rel_e, held, scored)
        drop = np.zeros(len(relations), bool)
        drop[used[held & scored]] = True
        fit = solve_relations(scan_stamps, odom_stamps, odom_poses, relations, tolerance_s, max_odom_gap_s,
                              time_offset, drop, where)
        e = rel_e[held]
        x = fit.poses
        tr[held], rot[held] = relation_errors(relative(x[full.i[e]], x[full.j[e]]), full.z[e])
        per_fold.append(float(tr[held & scored].mean()) if (held & scored).any() else float("nan"))
    loop = np.abs(relations.t2[used] - relations.t1[used]) > LOOP_CLOSURE_S
    out = error_summary(tr[scored], rot[scored], loop[scored])
    out.update({"folds": int(folds), "seed": int(seed), "unscored": int((~scored).sum()),
                "per_fold_trans_mean_m": per_fold, "loop_closure_s": LOOP_CLOSURE_S})
    return out


def _keep_connected(full: PoseGraph, rel_e: np.ndarray, held: np.ndarray, scored: np.ndarray) -> None:
    """Clear ``scored`` (in place) of the held-out relations (``held`` over ``rel_e``) that join
    parts of the graph that nothing else joins once the fold is left out."""
    while True:
        out = np.zeros(full.num_edges, bool)
        out[rel_e[held & scored]] = True
        lab = components(full.num_nodes, full.i[~out], full.j[~out])
        cross = held & scored & (lab[full.i[rel_e]] != lab[full.j[rel_e]])
        if not cross.any():
            return
        scored[cross] = False

