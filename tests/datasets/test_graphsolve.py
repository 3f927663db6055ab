"""Robust pose-graph solve: a hand-computed square loop, a brute-force check with rotations, the Jacobian
against finite differences, a wrong relation down-weighted, the spanning-tree start, and GTSAM agreement."""

import numpy as np
import pytest

from hybridloc.datasets.graphsolve import (
    edge_errors,
    have_gtsam,
    robust_cost,
    solve_gtsam,
    solve_scipy,
    spanning_tree_init,
    weighted_jacobian,
)
from hybridloc.datasets.relgraph import ODOM, RELATION, PoseGraph
from hybridloc.errors import ConfigError
from hybridloc.geometry import relative, wrap_angle


def graph(i, j, z, kind, n) -> PoseGraph:
    e = len(i)
    return PoseGraph(np.arange(n, dtype=float), np.arange(n), np.zeros((n, 3)), np.array(i), np.array(j),
                     np.array(z, dtype=float), np.array(kind, np.int8), np.where(np.array(kind) == RELATION,
                                                                                   np.arange(e), -1),
                     np.ones(e), np.zeros(e))


def square(odom_sigma=0.1, rel_sigma=0.1):
    """A robot that slides (never turns) around a 1 m square: odometry says 1.1 m per side; the
    loop closure from corner 3 back to corner 0 says (0, -1)."""
    z = [[1.1, 0, 0], [0, 1.1, 0], [-1.1, 0, 0], [0, -1.0, 0]]
    g = graph([0, 1, 2, 3], [1, 2, 3, 0], z, [ODOM, ODOM, ODOM, RELATION], 4)
    sig = np.array([[odom_sigma, odom_sigma, 1e-6]] * 3 + [[rel_sigma, rel_sigma, 1e-6]])  # headings held at 0
    return g, sig


def test_square_loop_closure_spreads_the_misclosure_by_the_variances():
    # the loop of measurements misses by c = (0, 0.1); least squares moves each edge by -c·σ²/Σσ²
    g, sig = square()
    x, info = solve_scipy(g, np.zeros((4, 3)), sig, "none")
    assert info["converged"]
    np.testing.assert_allclose(x, [[0, 0, 0], [1.1, -0.025, 0], [1.1, 1.05, 0], [0, 1.025, 0]], atol=1e-9)
    # a relation 10x more certain than the odometry takes (almost) none of the misclosure
    g, sig = square(odom_sigma=0.1, rel_sigma=0.01)
    x, _ = solve_scipy(g, np.zeros((4, 3)), sig, "none")
    share = 0.1 ** 2 / (3 * 0.1 ** 2 + 0.01 ** 2)
    np.testing.assert_allclose(x[3], [0, 1.1 - 3 * 0.1 * share, 0], atol=1e-9)
    assert edge_errors(g, x)[3, 1] == pytest.approx(-0.1 * 0.01 ** 2 / (3 * 0.1 ** 2 + 0.01 ** 2), abs=1e-9)


def test_turning_loop_matches_a_brute_force_minimum():
    from scipy.optimize import minimize

    rng = np.random.default_rng(0)
    truth = np.array([[0, 0, 0], [1, 0, np.pi / 2], [1, 1, np.pi], [0, 1, -np.pi / 2], [0.1, 0.1, 0.1]])
    i, j = [0, 1, 2, 3, 0, 1], [1, 2, 3, 4, 4, 3]
    z = relative(truth[i], truth[j]) + rng.normal(0, 0.05, (6, 3))
    g = graph(i, j, z, [ODOM] * 4 + [RELATION] * 2, 5)
    sig = np.full((6, 3), 0.05)
    for kernel in ("none", "huber", "cauchy"):
        x, _ = solve_scipy(g, truth, sig, kernel, 1.0)
        best = minimize(lambda v, kn=kernel: robust_cost(g, np.vstack([truth[:1], v.reshape(-1, 3)]), sig, kn, 1.0),
                        truth[1:].ravel(), method="BFGS", options={"gtol": 1e-10})
        assert robust_cost(g, x, sig, kernel, 1.0) <= best.fun + 1e-9
        b = best.x.reshape(-1, 3)
        np.testing.assert_allclose(x[1:, :2], b[:, :2], atol=1e-5)
        np.testing.assert_allclose(wrap_angle(x[1:, 2] - b[:, 2]), 0.0, atol=1e-5)


def test_jacobian_matches_finite_differences():
    rng = np.random.default_rng(1)
    x = rng.normal(0, 1, (4, 3))
    g = graph([0, 1, 2, 0], [1, 2, 3, 3], rng.normal(0, 1, (4, 3)), [ODOM] * 3 + [RELATION], 4)
    sig = rng.uniform(0.1, 1.0, (4, 3))
    J = weighted_jacobian(g, x, sig).toarray()
    num = np.zeros_like(J)
    for c in range(3, 12):
        d = np.zeros(12)
        d[c] = 1e-6
        d = d.reshape(4, 3)
        num[:, c - 3] = ((edge_errors(g, x + d) - edge_errors(g, x - d)) / sig).ravel() / 2e-6
    np.testing.assert_allclose(J, num, atol=1e-6)


def test_a_wrong_relation_is_down_weighted_by_the_robust_kernel():
    truth = np.array([[i * 1.0, 0.0, 0.0] for i in range(6)])
    i, j = list(range(5)) + list(range(4)) + [0], list(range(1, 6)) + list(range(2, 6)) + [5]
    z = relative(truth[i], truth[j])
    kind = [ODOM] * 5 + [RELATION] * 5
    z[-1] = [5.0, 2.0, 0.3]  # the relation 0 -> 5 is wrong by 2 m and 17 deg
    g = graph(i, j, z, kind, 6)
    sig = np.full((10, 3), 0.05)
    gauss, _ = solve_scipy(g, truth, sig, "none")
    cauchy, _ = solve_scipy(g, truth, sig, "cauchy", 1.0)
    assert np.abs(gauss - truth).max() > 0.1
    assert np.abs(cauchy - truth).max() < 0.01
    assert np.hypot(*edge_errors(g, cauchy)[-1, :2]) > 1.9  # the wrong relation is left unexplained


def test_spanning_tree_start_composes_the_most_certain_edges():
    truth = np.array([[0, 0, 0], [1, 0, 0.5], [1.5, 1, 1.0], [1, 2, 2.0]])
    i, j = [0, 1, 2, 0, 3], [1, 2, 3, 2, 1]
    z = relative(truth[i], truth[j])
    z[:3] += 0.3  # bad odometry
    g = graph(i, j, z, [ODOM] * 3 + [RELATION] * 2, 4)
    sig = np.array([[0.3] * 3] * 3 + [[0.01] * 3] * 2)
    g.odom[:] = truth[0]
    x = spanning_tree_init(g, sig)
    # tree: 0-2 and 3-1 (relations), then one odometry edge; node 2 and the relation 3 -> 1 are exact
    np.testing.assert_allclose(x[2], truth[2], atol=1e-12)
    np.testing.assert_allclose(relative(x[3], x[1]), relative(truth[3], truth[1]), atol=1e-12)
    np.testing.assert_allclose(x[0], truth[0])


def test_bad_kernel_arguments():
    g, sig = square()
    with pytest.raises(ConfigError, match="robust kernel must be one of"):
        solve_scipy(g, np.zeros((4, 3)), sig, "tukey")
    with pytest.raises(ConfigError, match="width k must be > 0"):
        solve_scipy(g, np.zeros((4, 3)), sig, "cauchy", 0.0)


@pytest.mark.skipif(not have_gtsam(), reason="optional gtsam not installed (pip install 'hybridloc[gtsam]')")
@pytest.mark.parametrize("kernel", ["none", "huber", "cauchy"])
def test_gtsam_reaches_the_same_poses_and_cost(kernel):
    rng = np.random.default_rng(4)
    n = 30
    truth = np.cumsum(rng.normal(0, 0.3, (n, 3)), axis=0)
    i = list(range(n - 1)) + [0, 5, 10, 3]
    j = list(range(1, n)) + [29, 25, 20, 27]
    z = relative(truth[i], truth[j]) + rng.normal(0, 0.03, (len(i), 3))
    z[-1] += [1.0, -1.0, 0.5]  # one wrong relation
    g = graph(i, j, z, [ODOM] * (n - 1) + [RELATION] * 4, n)
    sig = np.full((len(i), 3), 0.03)
    init = truth + rng.normal(0, 0.05, (n, 3))
    init[0] = truth[0]
    xs, _ = solve_scipy(g, init, sig, kernel, 1.345)
    xg, _ = solve_gtsam(g, init, sig, kernel, 1.345)
    assert robust_cost(g, xs, sig, kernel, 1.345) == pytest.approx(robust_cost(g, xg, sig, kernel, 1.345), rel=1e-7)
    np.testing.assert_allclose(xs[:, :2], xg[:, :2], atol=1e-6)
