"""Tempering of a global start's scans (hybridloc.mcl.anneal): the hand-solved β, when it starts and stops, and
that it keeps a uniform cloud from collapsing onto the first scan's best few particles."""

import math

import numpy as np
import pytest
from mcl_simhelp import LIDAR, lab_grid, noisy_odometry, scans, trajectory

from hybridloc.errors import ConfigError
from hybridloc.mcl import MCLParams, MonteCarloLocalizer
from hybridloc.mcl.anneal import BETA_MIN, CONVERGED_WEIGHT, GlobalAnneal, ess_tempered, tempering_beta
from hybridloc.sensors import Scan


def test_beta_hand_solved():
    """Four equal weights, log-likelihoods (0, -L, -L, -L): with x = exp(-βL), ESS = (1 + 3x)² / (1 + 3x²); half of
    the ESS of 4 is reached at 3x² + 6x - 1 = 0, x = (√48 - 6) / 6 = 0.15470, βL = 1.8663."""
    lw = np.full(4, -math.log(4))
    for big_l in (10.0, 100.0, 1e4):
        ll = np.array([0.0, -big_l, -big_l, -big_l])
        beta = tempering_beta(lw, ll, 0.5)
        assert beta * big_l == pytest.approx(-math.log((math.sqrt(48) - 6) / 6), rel=1e-3)
        assert ess_tempered(lw, ll, beta) >= 2.0 - 1e-9 > ess_tempered(lw, ll, 1.01 * beta)
    assert tempering_beta(lw, np.array([0.0, -1.0, -1.0, -1.0]), 0.5) == 1.0  # a mild scan is taken whole
    assert tempering_beta(lw, np.array([0.0, -1e12, -1e12, -1e12]), 0.5) == pytest.approx(BETA_MIN)  # the floor
    nan = tempering_beta(lw, np.array([0.0, np.nan, -100.0, -100.0]), 0.5)  # NaN counts as -inf
    assert 0 < nan < 1 and ess_tempered(lw, np.array([0.0, -np.inf, -100.0, -100.0]), nan) >= 2.0 - 1e-9


def test_ess_tempered_equals_the_formula():
    rng = np.random.default_rng(0)
    lw, ll = rng.normal(0, 2, 500), rng.normal(-50, 10, 500)
    for beta in (0.0, 0.03, 1.0):
        w = np.exp(lw + beta * ll - np.max(lw + beta * ll))
        assert ess_tempered(lw, ll, beta) == pytest.approx(w.sum() ** 2 / (w ** 2).sum(), rel=1e-12)
    assert ess_tempered(np.full(3, -np.inf), np.zeros(3), 0.5) == 0.0


def test_starts_with_init_uniform_and_stops_when_converged():
    grid, gt = lab_grid(), trajectory()
    odom = noisy_odometry(gt, np.random.default_rng(1))
    ranges = scans(grid, gt, LIDAR, np.random.default_rng(2))
    loc = MonteCarloLocalizer(grid, MCLParams(n_particles=4000), np.random.default_rng(3), LIDAR)
    loc.init_uniform()
    assert loc.anneal.active
    flags, betas = [], []
    for i in range(60):
        e = loc.update(odom[i], Scan.from_spec(ranges[i], LIDAR, stamp=0.1 * i))
        flags.append("annealed" in e.flags)
        betas.append(loc.anneal.beta)
        if not loc.anneal.active:
            break
    assert flags[0] and betas[0] < 0.2  # the first scan of a uniform cloud is tempered
    # ... until a scan is taken whole or one cluster holds 90 % of the weight
    assert not loc.anneal.active and (betas[-1] == 1.0 or e.cluster_weight >= CONVERGED_WEIGHT)
    assert 3 <= i < 60 and math.hypot(*(e.pose[:2] - gt[i, :2])) < 0.3  # converged on the truth by then
    g = GlobalAnneal(0.5)
    g.start()
    g.observe_cluster(0.89, True)
    g.observe_cluster(0.99, False)  # one cluster whose mean fits nothing: a uniform cloud on a small map
    assert g.active
    g.observe_cluster(0.9, True)
    assert not g.active
    loc.init_uniform()
    assert loc.anneal.active
    loc.init_gaussian(gt[0], np.diag([0.01, 0.01, 0.01]))  # a pose start: plain MCL at once
    assert not loc.anneal.active
    loc.init_uniform(temper=False)  # a caller may ask for whole scans (the hybrid's uniform start does)
    assert not loc.anneal.active
    off = MonteCarloLocalizer(grid, MCLParams(anneal_ess_fraction=0.0), np.random.default_rng(3), LIDAR)
    off.init_uniform()
    assert not off.anneal.active


def test_a_uniform_cloud_keeps_half_its_sample_size_through_the_first_scan():
    grid, gt = lab_grid(), trajectory()
    r = scans(grid, gt[:1], LIDAR, np.random.default_rng(2))[0]
    ess = {}
    for frac in (0.0, 0.5):
        loc = MonteCarloLocalizer(grid, MCLParams(n_particles=4000, anneal_ess_fraction=frac), np.random.default_rng(3),
                                  LIDAR)
        loc.init_uniform()
        loc.correct(Scan.from_spec(r, LIDAR))
        ess[frac] = loc.n_eff()
    assert ess[0.5] >= 0.5 * 4000 * (1 - 1e-6)  # the bisection stops on the safe side
    assert ess[0.0] < 50  # the book's update: a few particles carry the weight


def test_bad_fraction_is_a_config_error():
    with pytest.raises(ConfigError, match="anneal_ess_fraction"):
        MCLParams(anneal_ess_fraction=1.0)
    g = GlobalAnneal(0.0)
    g.start()  # fraction 0: a global start is not tempered at all
    assert not g.active
    lw, ll = np.full(4, -math.log(4)), np.array([0.0, -100.0, -100.0, -100.0])  # would be tempered at 0.5
    assert g.apply(lw, ll, lambda f: None) is ll
    on = GlobalAnneal(0.5)
    on.start()
    assert on.apply(lw, ll, lambda f: None)[1] > -100.0 * 0.1


def test_log_sum_exp2_equals_numpy_logaddexp():
    """The fused log Σ exp(a + b) (augmented MCL's average likelihood) against NumPy's logaddexp reduction, on
    spread, huge-offset and partly -inf inputs; all -inf gives -inf."""
    from hybridloc.mcl.weights import log_sum_exp2

    rng = np.random.default_rng(3)
    for n, off in [(1, 0.0), (511, -30.0), (513, 5.0), (100_000, -1e5)]:
        a, b = rng.normal(off, 20.0, n), rng.normal(-50.0, 30.0, n)
        b[rng.random(n) < 0.2] = -np.inf
        b[0] = 0.0
        assert log_sum_exp2(a, b) == pytest.approx(float(np.logaddexp.reduce(a + b)), rel=1e-12, abs=1e-9)
    assert log_sum_exp2(np.full(4, -np.inf), np.zeros(4)) == -np.inf


def test_the_global_start_ends_when_kld_reaches_its_minimum():
    """KLD sampling shrunk to its minimum: a few compact hypotheses are left and each scan counts whole from then on;
    above the minimum, or without KLD, the tempering goes on."""
    a = GlobalAnneal(0.5)
    a.start()
    a.observe_count(2_001, 2_000)
    a.observe_count(500, None)
    assert a.active
    a.observe_count(2_000, 2_000)
    assert not a.active
    off = GlobalAnneal(0.0)
    off.start()
    assert not off.active
