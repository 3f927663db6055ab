"""Solve a planar pose graph by robust sparse least squares: SciPy (always) or GTSAM (optional).

The cost is ``Σ_e ρ(s_e) / 2`` over the edges e, with ``s_e = ‖r_e / σ_e‖²`` the squared whitened
error of edge e, r_e = Log(⊖z_e ⊕ (⊖x_i ⊕ x_j)) the SE(2) log map of the Kümmerle error (GTSAM's
``BetweenFactorPose2`` error; equal to the error's (x, y, θ) to first order), and ρ a robust
kernel applied to the whole edge (as GTSAM's ``noiseModel.Robust`` does):

* ``"none"``: ρ(s) = s (least squares);
* ``"huber"``: ρ(s) = s for s ≤ k², 2k√s − k² beyond (GTSAM ``mEstimator.Huber(k)``);
* ``"cauchy"``: ρ(s) = k² log(1 + s/k²) (GTSAM ``mEstimator.Cauchy(k)``); with k² = ν this is the
  negative log-density of a multivariate Student-t with ν degrees of freedom, up to a constant
  factor, so the minimum is the MAP estimate under Student-t edge noise.

:func:`solve_scipy` hands ``scipy.optimize.least_squares`` (trust-region reflective, sparse
Jacobian, LSMR) the residual f_e = √(ρ(s_e)/s_e) · r_e/σ_e, whose squared norm is ρ(s_e), with its
exact Jacobian; :func:`solve_gtsam` builds the same factors for GTSAM's Levenberg-Marquardt. Both
minimize the same cost, so from the same start they reach the same poses (``tests/datasets``
checks it where GTSAM is installed). Node 0 is held at its initial pose (the gauge).
"""

from __future__ import annotations

import numpy as np

from hybridloc.datasets.relgraph import PoseGraph
from hybridloc.errors import ConfigError, InputError
from hybridloc.geometry import as_poses, compose, inverse, relative, wrap_angle

__all__ = ["KERNELS", "edge_errors", "robust_cost", "weighted_jacobian", "solve_scipy", "solve_gtsam", "have_gtsam",
           "spanning_tree_init"]

KERNELS = ("none", "huber", "cauchy")


def _check_kernel(kernel: str, k) -> None:
    if kernel not in KERNELS:
        raise ConfigError(f"robust kernel must be one of {KERNELS}, got {kernel!r}")
    ka = np.asarray(k, dtype=np.float64)
    if not (np.all(np.isfinite(ka)) and np.all(ka > 0)):
        raise ConfigError(f"robust kernel width k must be > 0, got {k}")


def _plain_errors(g: PoseGraph, x: np.ndarray) -> np.ndarray:
    """(x, y, θ) (E, 3) of ε = ⊖z ⊕ (⊖x_i ⊕ x_j) (θ wrapped), the Kümmerle relation error of each edge."""
    xi, xj = x[g.i], x[g.j]
    phi = xi[:, 2] + g.z[:, 2]
    c, s = np.cos(phi), np.sin(phi)
    dx, dy = xj[:, 0] - xi[:, 0], xj[:, 1] - xi[:, 1]
    cz, sz = np.cos(g.z[:, 2]), np.sin(g.z[:, 2])
    rx = c * dx + s * dy - (cz * g.z[:, 0] + sz * g.z[:, 1])
    ry = -s * dx + c * dy - (-sz * g.z[:, 0] + cz * g.z[:, 1])
    return np.column_stack([rx, ry, wrap_angle(xj[:, 2] - xi[:, 2] - g.z[:, 2])])


def _log_factors(w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """α(w) = (w/2)·cot(w/2) (1 at w = 0) and dα/dw, elementwise: the SE(2) log map's V⁻¹ is
    [[α, w/2], [-w/2, α]]."""
    h = 0.5 * w
    small = np.abs(h) < 1e-4
    hs = np.where(small, 1.0, h)
    a = np.where(small, 1.0 - h * h / 3.0, hs / np.tan(hs))
    da = np.where(small, -w / 6.0, 0.5 / np.tan(hs) - 0.5 * hs / np.sin(hs) ** 2)
    return a, da


def edge_errors(g: PoseGraph, x) -> np.ndarray:
    """Edge errors r (E, 3) = Log(⊖z ⊕ (⊖x_i ⊕ x_j)) for node poses x (N, 3): the SE(2) log map of the
    Kümmerle error ε (GTSAM's ``BetweenFactorPose2`` error); r = ε to first order (same θ)."""
    e = _plain_errors(g, as_poses(x).reshape(-1, 3))
    a, _ = _log_factors(e[:, 2])
    b = 0.5 * e[:, 2]
    return np.column_stack([a * e[:, 0] + b * e[:, 1], -b * e[:, 0] + a * e[:, 1], e[:, 2]])


def _rho(s: np.ndarray, kernel: str, k) -> tuple[np.ndarray, np.ndarray]:
    """(ρ(s), ρ'(s)) elementwise on squared whitened errors s (E,) ≥ 0 (see the module docstring)."""
    if kernel == "none":
        return s, np.ones_like(s)
    k2 = k * k
    if kernel == "huber":
        out = s > k2
        rs = np.sqrt(np.where(out, s, 1.0))
        return np.where(out, 2 * k * rs - k2, s), np.where(out, k / rs, 1.0)
    return k2 * np.log1p(s / k2), 1.0 / (1.0 + s / k2)


def robust_cost(g: PoseGraph, x, sigmas, kernel: str = "cauchy", k=1.0) -> float:
    """The cost ½ Σ ρ(s_e) of node poses x (N, 3) with edge sigmas (E, 3) (see the module docstring)."""
    _check_kernel(kernel, k)
    w = edge_errors(g, x) / np.asarray(sigmas)
    return float(0.5 * np.sum(_rho(np.sum(w * w, axis=1), kernel, k)[0]))


def _jacobian_blocks(g: PoseGraph, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """d r / d x_i and d r / d x_j: two (E, 3, 3) arrays of the unwhitened edge errors (log map included)."""
    xi, xj = x[g.i], x[g.j]
    phi = xi[:, 2] + g.z[:, 2]
    c, s = np.cos(phi), np.sin(phi)
    dx, dy = xj[:, 0] - xi[:, 0], xj[:, 1] - xi[:, 1]
    E = g.i.shape[0]
    Jj = np.zeros((E, 3, 3))
    Jj[:, 0, 0], Jj[:, 0, 1], Jj[:, 1, 0], Jj[:, 1, 1], Jj[:, 2, 2] = c, s, -s, c, 1.0
    Ji = -Jj
    Ji[:, 0, 2] = -s * dx + c * dy
    Ji[:, 1, 2] = -c * dx - s * dy
    e = _plain_errors(g, x)
    a, da = _log_factors(e[:, 2])
    M = np.zeros((E, 3, 3))  # d Log / d ε
    M[:, 0, 0], M[:, 0, 1], M[:, 0, 2] = a, 0.5 * e[:, 2], da * e[:, 0] + 0.5 * e[:, 1]
    M[:, 1, 0], M[:, 1, 1], M[:, 1, 2] = -0.5 * e[:, 2], a, -0.5 * e[:, 0] + da * e[:, 1]
    M[:, 2, 2] = 1.0
    return np.einsum("eab,ebc->eac", M, Ji), np.einsum("eab,ebc->eac", M, Jj)


def weighted_jacobian(g: PoseGraph, x, sigmas, weights=None):
    """Sparse Jacobian (3E, 3(N-1)) of the whitened edge errors r/σ, rows scaled by √weights (E,),
    with respect to the poses of nodes 1..N-1 (node 0 is the gauge); ``scipy.sparse.csc_matrix``."""
    from scipy.sparse import csc_matrix

    x = as_poses(x).reshape(-1, 3)
    sig = np.asarray(sigmas, dtype=np.float64)
    N, E = x.shape[0], g.num_edges
    sw = np.ones(E) if weights is None else np.sqrt(np.asarray(weights, dtype=np.float64))
    rows = np.broadcast_to(np.arange(3 * E).reshape(E, 3, 1), (E, 3, 6))
    cols = np.broadcast_to(np.concatenate([3 * (g.i - 1)[:, None, None] + np.arange(3)[None, None, :],
                                           3 * (g.j - 1)[:, None, None] + np.arange(3)[None, None, :]],
                                          axis=2), (E, 3, 6))
    free = cols >= 0
    Ji, Jj = _jacobian_blocks(g, x)
    B = np.concatenate([Ji, Jj], axis=2) * (sw[:, None] / sig)[:, :, None]
    return csc_matrix((B[free], (rows[free], cols[free])), shape=(3 * E, 3 * (N - 1)))


def solve_scipy(g: PoseGraph, init, sigmas, kernel: str = "cauchy", k=1.0, max_iter: int = 200,
                tol: float = 1e-10) -> tuple[np.ndarray, dict]:
    """Minimize the robust cost by sparse Levenberg-Marquardt on SciPy's sparse direct solver.

    Iteratively reweighted, as GTSAM linearizes a robust factor: each step weighs edge e by
    ρ'(s_e) and solves (JᵀWJ + λ diag(JᵀWJ)) δ = −JᵀWr with ``scipy.sparse.linalg.splu`` (J: the
    sparse exact Jacobian of the whitened errors r); a step is taken if it lowers the robust cost,
    then λ shrinks tenfold, else λ grows tenfold (Marquardt 1963; Nocedal & Wright §10.3).

    Args:
        g: the graph; init: (N, 3) initial node poses (node 0 stays where it is).
        sigmas: (E, 3) standard deviations of each edge's (x, y, θ) error (m, m, rad), all > 0.
        kernel, k: robust kernel and its width (whitened units; a number, or (E,) one per edge).
        max_iter: iteration limit; tol: stop when a step lowers the cost by less than ``tol``
            relative, or moves no coordinate by more than ``tol``.

    Returns:
        ``(poses (N, 3), info)`` with info = {cost, iterations, converged}.
    """
    from scipy.sparse import diags
    from scipy.sparse.linalg import splu

    _check_kernel(kernel, k)
    x0 = as_poses(init).reshape(-1, 3).astype(np.float64)
    sig = np.asarray(sigmas, dtype=np.float64)
    N, E = x0.shape[0], g.num_edges
    if sig.shape != (E, 3) or not np.all(sig > 0):
        raise InputError(f"solve_scipy: sigmas must be ({E}, 3) and positive, got {sig.shape}")
    if N < 2:
        return x0.copy(), {"cost": 0.0, "iterations": 0, "converged": True}

    def cost_of(x):
        w = edge_errors(g, x) / sig
        return 0.5 * float(np.sum(_rho(np.sum(w * w, axis=1), kernel, k)[0]))

    def linearize(x):
        w = edge_errors(g, x) / sig
        sw = np.sqrt(_rho(np.sum(w * w, axis=1), kernel, k)[1])
        J = weighted_jacobian(g, x, sig, sw ** 2)
        return (J.T @ J).tocsc(), J.T @ (sw[:, None] * w).ravel()

    x = x0.copy()
    cost, lam, it, converged = cost_of(x), 1e-5, 0, False
    while it < max_iter and not converged:
        it += 1
        H, grad = linearize(x)
        dH = diags(H.diagonal() + 1e-12)
        while True:
            step = splu((H + lam * dH).tocsc()).solve(-grad)
            xn = x.copy()
            xn[1:] += step.reshape(-1, 3)
            cn = cost_of(xn)
            if cn <= cost:
                converged = (cost - cn) <= tol * max(cost, 1e-300) or np.max(np.abs(step)) <= tol
                x, cost, lam = xn, cn, max(lam / 10.0, 1e-12)
                break
            lam *= 10.0
            if lam > 1e12:
                converged = True
                break
    x[:, 2] = wrap_angle(x[:, 2])
    return x, {"cost": cost, "iterations": it, "converged": bool(converged)}


def have_gtsam() -> bool:
    """True if the optional ``gtsam`` package can be imported (``pip install hybridloc[gtsam]``)."""
    try:
        import gtsam  # noqa: F401
    except ImportError:
        return False
    return True


def solve_gtsam(g: PoseGraph, init, sigmas, kernel: str = "cauchy", k=1.0, max_iter: int = 200,
                tol: float = 1e-10) -> tuple[np.ndarray, dict]:
    """Minimize the same cost with GTSAM's Levenberg-Marquardt (``BetweenFactorPose2`` with
    ``noiseModel.Robust``; node 0 held by a ``PriorFactorPose2`` of σ 1e-9). Arguments as
    :func:`solve_scipy`; ImportError (with the extra to install) if GTSAM is missing."""
    try:
        import gtsam
    except ImportError:
        raise ImportError("solve_gtsam needs the optional gtsam package: pip install 'hybridloc[gtsam]'") from None
    _check_kernel(kernel, k)
    x0 = as_poses(init).reshape(-1, 3)
    sig = np.asarray(sigmas, dtype=np.float64)
    graph = gtsam.NonlinearFactorGraph()
    vals = gtsam.Values()
    for n, p in enumerate(x0):
        vals.insert(n, gtsam.Pose2(*map(float, p)))
    graph.add(gtsam.PriorFactorPose2(0, gtsam.Pose2(*map(float, x0[0])), gtsam.noiseModel.Isotropic.Sigma(3, 1e-9)))
    est = {"huber": gtsam.noiseModel.mEstimator.Huber, "cauchy": gtsam.noiseModel.mEstimator.Cauchy}.get(kernel)
    kk = np.broadcast_to(np.asarray(k, dtype=np.float64), (g.num_edges,))
    for e in range(g.num_edges):
        nm = gtsam.noiseModel.Diagonal.Sigmas(sig[e])
        if est is not None:
            nm = gtsam.noiseModel.Robust.Create(est.Create(float(kk[e])), nm)
        graph.add(gtsam.BetweenFactorPose2(int(g.i[e]), int(g.j[e]), gtsam.Pose2(*map(float, g.z[e])), nm))
    params = gtsam.LevenbergMarquardtParams()
    params.setMaxIterations(max_iter)
    params.setRelativeErrorTol(tol)
    params.setAbsoluteErrorTol(tol)
    opt = gtsam.LevenbergMarquardtOptimizer(graph, vals, params)
    out = opt.optimize()
    x = np.array([[out.atPose2(n).x(), out.atPose2(n).y(), out.atPose2(n).theta()] for n in range(x0.shape[0])])
    return x, {"cost": float(graph.error(out)), "iterations": int(opt.iterations()), "converged": True}


def spanning_tree_init(g: PoseGraph, sigmas, start=None) -> np.ndarray:
    """Initial node poses (N, 3) by composing the measurements along a minimum spanning tree.

    Edge weight: the variance sum σx² + σy² + σθ²·(1 m/rad)² of the edge (so a relation, whose
    σ does not grow with the motion, is preferred to the odometry over the same nodes, and the
    tree trusts the most certain measurements), with the odometry travel (m) of the edge as a
    tie-break (×1e-6). Node 0 is put at ``start`` (3,) (default: its raw odometry pose);
    nodes the tree cannot reach keep their odometry pose relative to node 0.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import breadth_first_order, minimum_spanning_tree

    sig = np.asarray(sigmas, dtype=np.float64)
    N = g.num_nodes
    w = np.sum(sig ** 2, axis=1) * (1.0 + 1e-6 * g.dist_m) + 1e-15
    a, b = np.minimum(g.i, g.j), np.maximum(g.i, g.j)
    best: dict[tuple[int, int], int] = {}
    for e in np.argsort(w, kind="stable"):
        best.setdefault((int(a[e]), int(b[e])), int(e))
    es = np.array(list(best.values()), dtype=np.int64)
    tree = minimum_spanning_tree(coo_matrix((w[es], (a[es], b[es])), shape=(N, N)).tocsr())
    tree = tree + tree.T
    order, pred = breadth_first_order(tree, 0, directed=False, return_predecessors=True)
    x = compose(np.asarray(g.odom[0]) if start is None else as_poses(start).reshape(3),
                relative(g.odom[0], g.odom))
    for n in order[1:]:
        p = int(pred[n])
        e = best[(min(p, int(n)), max(p, int(n)))]
        z = g.z[e] if int(g.i[e]) == p else inverse(g.z[e])
        x[n] = compose(x[p], z)
    return x
