"""The noise model of a relation pose graph, fitted to the relations and odometry of the graph.

Model (the same for every log; its parameters are fitted per log, on the relations of the solve):

* a relation edge has a constant variance per component, f_c² + ``rel_var``_c, with the same
  small floor f (:data:`SIGMA_FLOOR`) as the odometry;
* an odometry edge has variances that grow linearly with the distance d (m) and absolute rotation
  r (rad) the odometry travelled between its nodes, as independent errors per metre and per
  radian add up (a random walk): σ_c² = f_c² + a_c·d + b_c·r per component c, with a small fixed
  floor f (:data:`SIGMA_FLOOR`);
* heavy tails: each edge's whitened error follows a multivariate Student-t with ν degrees of
  freedom, so the solve with the Cauchy kernel of width k = √ν is the MAP estimate
  (:mod:`hybridloc.datasets.graphsolve`).

Two fits, used one after the other:

1. :func:`fit_paired`: where a relation joins two consecutive nodes, it and the odometry edge over
   the same nodes measure the same motion independently; their discrepancy e = ⊖z_rel ⊕ z_odom
   follows the Student-t with scale rel_var + odometry variance. Maximum likelihood over the 9
   variances and ν (L-BFGS-B on log-parameters). Fast, gives ν and a start, but it cannot tell
   which of the two edges of a pair erred: the constant part all goes to the relations.
2. :func:`fit_vce`: variance component estimation on the whole graph (REML; W. Förstner, "Ein
   Verfahren zur Schätzung von Varianz- und Kovarianzkomponenten", AVN 1979; K.-R. Koch,
   "Parameter Estimation and Hypothesis Testing in Linear Models", 1999, §3.6): loops of
   relations say how good the relations are, relations against odometry how good the odometry
   is. Iterates θ_k ← θ_k · (vᵀΣ⁻¹Q_kΣ⁻¹v) / tr(R Q_k) with the robust (Student-t EM) weights,
   the trace by Hutchinson's estimator (exact in expectation) on a sparse LU of the normal matrix.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hybridloc.datasets.graphsolve import edge_errors, solve_scipy, spanning_tree_init, weighted_jacobian
from hybridloc.datasets.relgraph import ODOM, RELATION, PoseGraph
from hybridloc.errors import InputError
from hybridloc.geometry import inverse, relative

__all__ = ["NoiseModel", "SIGMA_FLOOR", "paired_discrepancies", "edge_sigmas", "fit_paired", "fit_vce",
           "student_t_nll"]

#: Floor of every edge's standard deviations (m, m, rad): 1 mm and 0.05 deg (keeps the normal
#: equations well conditioned where a fit finds a component all but exact).
SIGMA_FLOOR = (1e-3, 1e-3, float(np.deg2rad(0.05)))
_THETA_LO, _THETA_HI = 1e-12, 1e2


@dataclass(frozen=True)
class NoiseModel:
    """Edge noise of a relation pose graph (see the module docstring).

    Attributes:
        rel_var: (σx², σy², σθ²) of a relation (m², m², rad²).
        odom_var_per_m: odometry variance per metre travelled (m²/m, m²/m, rad²/m).
        odom_var_per_rad: odometry variance per radian turned (m²/rad, m²/rad, rad²/rad).
        nu: Student-t degrees of freedom (the Cauchy kernel's k = √ν).
    """

    rel_var: tuple[float, float, float] = (1e-4, 1e-4, 2.5e-5)
    odom_var_per_m: tuple[float, float, float] = (1e-3, 1e-3, 4e-4)
    odom_var_per_rad: tuple[float, float, float] = (1e-3, 1e-3, 2.5e-3)
    nu: float = 3.0

    @property
    def kernel_width(self) -> float:
        """k = √ν of the Cauchy kernel that makes the solve the Student-t MAP estimate."""
        return float(np.sqrt(self.nu))

    @property
    def theta(self) -> np.ndarray:
        """The 9 variance components (rel_var, odom_var_per_m, odom_var_per_rad) as one (9,) array."""
        return np.array([*self.rel_var, *self.odom_var_per_m, *self.odom_var_per_rad], dtype=np.float64)

    @classmethod
    def from_theta(cls, theta, nu: float) -> NoiseModel:
        """The model of 9 variance components (see :attr:`theta`) and ν."""
        t = [float(v) for v in np.asarray(theta, dtype=np.float64).reshape(9)]
        return cls(tuple(t[0:3]), tuple(t[3:6]), tuple(t[6:9]), float(nu))

    def odom_var(self, dist_m, rot_rad) -> np.ndarray:
        """Odometry variances (E, 3) for travelled distances (E,) (m) and rotations (E,) (rad)."""
        d = np.asarray(dist_m, dtype=np.float64).reshape(-1, 1)
        r = np.asarray(rot_rad, dtype=np.float64).reshape(-1, 1)
        floor2 = np.asarray(SIGMA_FLOOR) ** 2
        return floor2 + d * np.asarray(self.odom_var_per_m) + r * np.asarray(self.odom_var_per_rad)

    def to_dict(self) -> dict:
        """Standard deviations (m, rad; per √m and √rad for the odometry), ν and k, YAML-ready."""
        sq = np.sqrt
        return {"relation_sigma_m_m_rad": [float(v) for v in sq(self.rel_var)],
                "odom_sigma_per_sqrt_m": [float(v) for v in sq(self.odom_var_per_m)],
                "odom_sigma_per_sqrt_rad": [float(v) for v in sq(self.odom_var_per_rad)],
                "floor_sigma": [float(v) for v in SIGMA_FLOOR],
                "nu": float(self.nu), "cauchy_k": self.kernel_width}


def _design(g: PoseGraph) -> np.ndarray:
    """Coefficients q (E, 3, 9) of the 9 variance components in each edge's 3 variances."""
    q = np.zeros((g.num_edges, 3, 9))
    rel = g.kind == RELATION
    for c in range(3):
        q[rel, c, c] = 1.0
        q[~rel, c, 3 + c] = g.dist_m[~rel]
        q[~rel, c, 6 + c] = g.rot_rad[~rel]
    return q


def edge_sigmas(g: PoseGraph, model: NoiseModel) -> np.ndarray:
    """Standard deviations (E, 3) of every edge of ``g`` under ``model`` (m, m, rad)."""
    var = np.empty((g.num_edges, 3))
    rel = g.kind == RELATION
    var[rel] = np.asarray(SIGMA_FLOOR) ** 2 + np.asarray(model.rel_var)
    var[~rel] = model.odom_var(g.dist_m[~rel], g.rot_rad[~rel])
    return np.sqrt(var)


def paired_discrepancies(g: PoseGraph) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Relations between consecutive nodes beside the odometry edge over the same nodes.

    Returns:
        ``(e (P, 3), dist_m (P,), rot_rad (P,))``: e = ⊖z_rel ⊕ z_odom of each pair (a relation
        from node j back to node i is inverted first) and the odometry travel of the pair.
    """
    oe = np.nonzero(g.kind == ODOM)[0]
    odom = {(int(g.i[e]), int(g.j[e])): int(e) for e in oe}
    zr, zo, ds, rs = [], [], [], []
    for e in np.nonzero(g.kind == RELATION)[0]:
        a, b = int(g.i[e]), int(g.j[e])
        k = odom.get((min(a, b), max(a, b)))
        if abs(a - b) != 1 or k is None:
            continue
        zr.append(g.z[e] if a < b else inverse(g.z[e]))
        zo.append(g.z[k])
        ds.append(g.dist_m[k])
        rs.append(g.rot_rad[k])
    if not zr:
        return np.zeros((0, 3)), np.zeros(0), np.zeros(0)
    return relative(np.array(zr), np.array(zo)), np.array(ds), np.array(rs)


def student_t_nll(e, var, nu: float) -> float:
    """Mean negative log-density (nats) of residuals e (P, 3) under a multivariate Student-t with
    ν degrees of freedom and diagonal scale variances ``var`` (P, 3)."""
    from scipy.special import gammaln

    e = np.asarray(e, dtype=np.float64)
    v = np.asarray(var, dtype=np.float64)
    p = e.shape[1]
    s = np.sum(e * e / v, axis=1)
    c = gammaln((nu + p) / 2) - gammaln(nu / 2) - 0.5 * p * np.log(nu * np.pi)
    return float(np.mean(0.5 * np.sum(np.log(v), axis=1) + 0.5 * (nu + p) * np.log1p(s / nu)) - c)


def paired_nll(g: PoseGraph, model: NoiseModel) -> tuple[float, int]:
    """``(mean nats per pair, pairs)`` of the paired discrepancies of ``g`` under ``model``."""
    e, d, r = paired_discrepancies(g)
    if e.shape[0] == 0:
        return float("inf"), 0
    var = np.asarray(SIGMA_FLOOR) ** 2 + np.asarray(model.rel_var) + model.odom_var(d, r)
    return student_t_nll(e, var, model.nu), int(e.shape[0])


def fit_paired(g: PoseGraph, start: NoiseModel | None = None, min_pairs: int = 20) -> tuple[NoiseModel, dict]:
    """Maximum-likelihood :class:`NoiseModel` of the paired discrepancies (step 1 of the module docstring).

    Returns ``(model, info)`` with info = {pairs, nll (mean nats per pair), converged}; InputError
    if fewer than ``min_pairs`` relations join consecutive nodes.
    """
    from scipy.optimize import minimize

    e, d, r = paired_discrepancies(g)
    if e.shape[0] < min_pairs:
        raise InputError(f"fit_paired: only {e.shape[0]} relations join consecutive nodes; need {min_pairs} "
                         "to fit the noise model")
    m0 = start or NoiseModel()
    v0 = np.log(np.r_[np.clip(m0.theta, 1e-10, 1.0), m0.nu])
    floor2 = np.asarray(SIGMA_FLOOR) ** 2

    def nll(v):
        t = np.exp(v)
        var = t[0:3] + 2 * floor2 + d[:, None] * t[3:6] + r[:, None] * t[6:9]
        return student_t_nll(e, var, t[9])

    lo = np.log(np.r_[[1e-10] * 9, 0.5])
    hi = np.log(np.r_[[1.0] * 9, 1e3])
    res = minimize(nll, np.clip(v0, lo, hi), method="L-BFGS-B", bounds=list(zip(lo, hi)))
    t = np.exp(res.x)
    return NoiseModel.from_theta(t[:9], t[9]), {"pairs": int(e.shape[0]), "nll": float(res.fun),
                                                "converged": bool(res.success)}


def _hat_diagonal(J, lu, probes: np.ndarray) -> np.ndarray:
    """Hutchinson estimate (3E,) of the diagonal of the hat matrix J H⁻¹ Jᵀ (H = JᵀJ factorized in
    ``lu``) from Rademacher probe vectors ``probes`` (P, 3E): mean over probes of u ⊙ (J H⁻¹ Jᵀ u)."""
    t = J @ lu.solve(np.asarray(J.T @ probes.T))  # (3E, P)
    return np.mean(probes.T * t, axis=1)


def _vce_linear(A, v0: np.ndarray, q: np.ndarray, has: np.ndarray, theta: np.ndarray, nu: float, floor2: np.ndarray,
                max_iter: int, rtol: float, probes: np.ndarray) -> tuple[np.ndarray, int, bool, np.ndarray]:
    """Variance components on the problem linearized at a solution: errors v(δ) = v0 + A δ (3E,),
    A (3E, n) the unwhitened Jacobian; each iteration re-solves δ with the Student-t weights, then
    updates θ. Returns ``(theta, iterations, converged, redundancy (9,))``."""
    from scipy.sparse import diags
    from scipy.sparse.linalg import splu

    qk = np.moveaxis(q, 2, 0).reshape(9, -1)  # (9, 3E)
    red = np.zeros(9)
    for it in range(1, max_iter + 1):
        var = (theta @ qk + floor2).reshape(-1, 3)
        dlt = np.zeros(A.shape[1])
        for _ in range(2):  # weights from the current errors, then the errors from the weights
            v = v0 + A @ dlt
            w = (nu + 3.0) / (nu + np.sum(v.reshape(-1, 3) ** 2 / var, axis=1))
            Wd = diags((w[:, None] / var).ravel())
            lu = splu((A.T @ Wd @ A).tocsc())
            dlt = lu.solve(-(A.T @ (Wd @ v0)))
        v = (v0 + A @ dlt).reshape(-1, 3)
        J = diags(np.sqrt((w[:, None] / var).ravel())) @ A
        num = qk @ (w[:, None] * v ** 2 / var ** 2).ravel()
        den = qk @ (1.0 / var).ravel() - (qk / var.ravel()[None, :]) @ _hat_diagonal(J, lu, probes)
        new = np.clip(np.where(has, theta * num / np.maximum(den, 1e-300), theta), _THETA_LO, _THETA_HI)
        red = den * theta
        step = np.max(np.abs(np.log(new[has] / theta[has]))) if has.any() else 0.0
        theta = new
        if step <= np.log1p(rtol):
            return theta, it, True, red
    return theta, max_iter, False, red


def fit_vce(g: PoseGraph, start: NoiseModel, outer: int = 2, max_iter: int = 300, rtol: float = 1e-2,
            probes: int = 32, seed: int = 0) -> tuple[NoiseModel, np.ndarray, dict]:
    """Variance component estimation of the 9 variances on the whole graph (step 2 of the module docstring).

    ``outer`` rounds of: the robust solve from a spanning-tree start under the current model, then
    the REML iteration on the problem linearized there (at most ``max_iter`` iterations, until no
    variance changes by more than ``rtol`` relative; the same ``probes`` Hutchinson vectors from
    ``seed`` in every iteration, so the iteration is a deterministic fixed-point map). ν is kept
    from ``start``.

    Returns:
        ``(model, poses (N, 3), info)``: the fitted model, the robust solve under it (from a
        spanning-tree start), and info = {iterations (inner, per round), converged, redundancy
        (9,): tr(R Q_k)·θ_k per component}.
    """
    q = _design(g)
    has = q.reshape(-1, 9).any(axis=0)
    floor2 = np.broadcast_to(np.asarray(SIGMA_FLOOR) ** 2, (g.num_edges, 3)).ravel()
    theta, nu = start.theta.copy(), float(start.nu)
    probe = np.random.default_rng(seed).choice([-1.0, 1.0], size=(probes, 3 * g.num_edges))
    its, ok, red = [], False, np.zeros(9)
    for _ in range(outer):
        model = NoiseModel.from_theta(theta, nu)
        sig = edge_sigmas(g, model)
        x = solve_scipy(g, spanning_tree_init(g, sig), sig, "cauchy", model.kernel_width)[0]
        A = weighted_jacobian(g, x, np.ones_like(sig))
        theta, n, ok, red = _vce_linear(A, edge_errors(g, x).ravel(), q, has, theta, nu, floor2, max_iter, rtol,
                                        probe)
        its.append(n)
    model = NoiseModel.from_theta(theta, nu)
    sig = edge_sigmas(g, model)
    x = solve_scipy(g, spanning_tree_init(g, sig), sig, "cauchy", model.kernel_width)[0]
    return model, x, {"iterations": its, "converged": bool(ok), "redundancy": [float(r) for r in red]}
