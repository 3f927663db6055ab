"""Noise model of the relation graph: sigmas per edge, the paired maximum-likelihood fit, and variance
component estimation recovering the relation and odometry noise of a simulated graph."""

import numpy as np
import pytest

from hybridloc.datasets.graphsolve import edge_errors
from hybridloc.datasets.noisefit import (
    SIGMA_FLOOR,
    NoiseModel,
    edge_sigmas,
    fit_paired,
    fit_vce,
    paired_discrepancies,
    student_t_nll,
)
from hybridloc.datasets.relgraph import ODOM, RELATION, PoseGraph
from hybridloc.errors import InputError
from hybridloc.geometry import compose, relative


def chain_graph(n, rel_sigma, odom_per_m, seed=0, step=0.5, loop_every=0):
    """n nodes on a straight-ish random path (0.5 m steps); one relation and one odometry edge
    between every consecutive pair (plus relations k -> k + loop_every), each measured with its noise."""
    rng = np.random.default_rng(seed)
    inc = np.column_stack([np.full(n - 1, step), np.zeros(n - 1), rng.normal(0, 0.2, n - 1)])
    truth = [np.zeros(3)]
    for d in inc:
        truth.append(compose(truth[-1], d))
    truth = np.array(truth)
    pairs = [(k, k + 1) for k in range(n - 1)]
    rel_pairs = pairs + ([(k, k + loop_every) for k in range(0, n - loop_every, 3)] if loop_every else [])
    i = np.array([a for a, _ in pairs] + [a for a, _ in rel_pairs])
    j = np.array([b for _, b in pairs] + [b for _, b in rel_pairs])
    kind = np.array([ODOM] * len(pairs) + [RELATION] * len(rel_pairs), np.int8)
    dist = np.where(kind == ODOM, step, step * (j - i))
    rot = np.where(kind == ODOM, np.abs(inc[np.minimum(i, n - 2), 2]), 0.2)
    sig = np.where((kind == ODOM)[:, None], np.sqrt(dist[:, None]) * np.asarray(odom_per_m), np.asarray(rel_sigma))
    z = relative(truth[i], truth[j]) + rng.normal(0, 1, (i.size, 3)) * sig
    g = PoseGraph(np.arange(n, dtype=float), np.arange(n), truth.copy(), i, j, z, kind,
                  np.where(kind == RELATION, np.arange(i.size), -1), dist, rot)
    return g, truth


def test_edge_sigmas_follow_the_model():
    g, _ = chain_graph(5, (0.01, 0.01, 0.01), (0.1, 0.1, 0.1))
    m = NoiseModel(rel_var=(1e-4, 4e-4, 1e-6), odom_var_per_m=(0.02, 0.0, 0.0), odom_var_per_rad=(0.0, 0.0, 0.1), nu=4)
    s = edge_sigmas(g, m)
    f2 = np.asarray(SIGMA_FLOOR) ** 2
    rel = g.kind == RELATION
    np.testing.assert_allclose(s[rel][0], np.sqrt(f2 + [1e-4, 4e-4, 1e-6]))
    o = np.nonzero(~rel)[0][1]
    np.testing.assert_allclose(s[o], np.sqrt(f2 + [0.02 * g.dist_m[o], 0, 0.1 * g.rot_rad[o]]))
    assert m.kernel_width == 2.0
    assert NoiseModel.from_theta(m.theta, 4.0) == m


def test_paired_discrepancies_pair_each_relation_with_its_odometry_edge():
    g, _ = chain_graph(6, (0.01, 0.01, 0.01), (0.05, 0.05, 0.05))
    e, d, r = paired_discrepancies(g)
    assert e.shape == (5, 3) and d.tolist() == [0.5] * 5
    o, rl = g.kind == ODOM, g.kind == RELATION
    np.testing.assert_allclose(e, relative(g.z[rl], g.z[o]))


def test_student_t_nll_is_the_density():
    from scipy.stats import multivariate_t

    e = np.array([[0.1, -0.2, 0.05], [1.0, 0.0, 0.3]])
    var = np.array([[0.04, 0.09, 0.01], [0.04, 0.09, 0.01]])
    want = -np.mean([multivariate_t(np.zeros(3), np.diag(v), df=3.5).logpdf(x) for x, v in zip(e, var)])
    assert student_t_nll(e, var, 3.5) == pytest.approx(want, rel=1e-10)


def test_paired_fit_finds_the_combined_noise_and_needs_enough_pairs():
    g, _ = chain_graph(400, (0.01, 0.01, 0.005), (0.03, 0.03, 0.02), seed=1)
    m, info = fit_paired(g)
    assert info["pairs"] == 399 and info["converged"]
    e, d, r = paired_discrepancies(g)
    # per component: the fitted total variance at 0.5 m matches the simulated 0.01² + 0.5·0.03² (x, y)
    total = np.asarray(m.rel_var) + m.odom_var([0.5], [0.0])[0]
    want = np.array([0.01 ** 2, 0.01 ** 2, 0.005 ** 2]) + 0.5 * np.array([0.03, 0.03, 0.02]) ** 2
    np.testing.assert_allclose(total, want, rtol=0.3)
    assert m.nu > 8  # Gaussian noise: light tails
    small, _ = chain_graph(10, (0.01, 0.01, 0.01), (0.05, 0.05, 0.05))
    with pytest.raises(InputError, match="only 9 relations join consecutive nodes; need 20"):
        fit_paired(small)


def test_vce_separates_relation_from_odometry_noise():
    rel_sigma, odom = np.array([0.004, 0.004, 0.002]), np.array([0.04, 0.04, 0.02])
    g, truth = chain_graph(300, rel_sigma, odom, seed=2, loop_every=6)
    start, _ = fit_paired(g)
    m, x, info = fit_vce(g, start)
    assert info["converged"]
    np.testing.assert_allclose(np.sqrt(m.rel_var), rel_sigma, rtol=0.35)
    np.testing.assert_allclose(np.sqrt(m.odom_var_per_m[:2]), odom[:2], rtol=0.35)
    # the solve under the fitted model: each step is better than the relation or the odometry alone
    step = np.hypot(*(relative(x[:-1], x[1:]) - relative(truth[:-1], truth[1:]))[:, :2].T)
    rel_alone = np.hypot(*(g.z[g.kind == RELATION][:299] - relative(truth[:-1], truth[1:]))[:, :2].T)
    assert step.mean() < 0.9 * rel_alone.mean() < 0.006
    assert np.abs(edge_errors(g, x)[g.kind == RELATION, :2]).mean() < 0.01
