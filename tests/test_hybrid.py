"""HybridLocalizer parts that need no trained network: the network terms, the mixture proposal and
the MCL path with hostile inputs. The network-driven behaviour is in tests/test_hybrid_network.py."""

import math

import numpy as np
import pytest

from hybridloc.errors import InputError
from hybridloc.geometry import compose
from hybridloc.grid import load_map
from hybridloc.hybrid import HybridLocalizer, HybridParams, prediction_covariance
from hybridloc.mcl import MCLParams
from hybridloc.net import Prediction
from hybridloc.sensors import LidarSpec, Scan

LIDAR = LidarSpec(num_beams=180, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 180, range_max_m=12.0)


def _pred(pose, u_p=0.08, u_q=0.01):
    return Prediction(np.asarray(pose, float), u_p, u_q, u_p / 2, u_p / 2, u_q / 2, u_q / 2, u_q)


def test_prediction_covariance_units_and_floors():
    c = prediction_covariance(_pred([0, 0, 0], u_p=0.08, u_q=0.01))
    np.testing.assert_allclose(np.diag(c), [0.04, 0.04, 0.01])  # u_p is x + y variance
    c = prediction_covariance(_pred([0, 0, 0], u_p=0.08, u_q=0.01), inflation=2.0, pos_floor_m=0.5)
    np.testing.assert_allclose(np.diag(c), [0.25, 0.25, 0.04])


def _loc(grid, **kw):
    return HybridLocalizer(grid, None, None, LIDAR, MCLParams(n_particles=1000), HybridParams(**kw),
                           np.random.default_rng(0))


def test_heavy_tailed_network_likelihood_hand_value(lab_map_path):
    grid = load_map(lab_map_path)
    loc = _loc(grid, net_outlier_eps=0.2)
    cov = np.diag([0.1, 0.1, 0.05])
    x = np.array([[1.0, 1.0, 0.0], [1.3, 1.0, 0.1], [9.0, 4.0, 3.0]])
    mean = np.array([1.0, 1.0, 0.0])
    got = loc._net_loglik(x.copy(), mean, cov)
    d = x - mean
    gauss = np.exp(-0.5 * np.sum(d**2 / np.diag(cov), axis=1)) / np.sqrt((2 * np.pi) ** 3 * np.prod(np.diag(cov)))
    area = grid.free_mask.sum() * grid.resolution**2
    expect = np.log(0.8 * gauss + 0.2 / (area * 2 * np.pi))
    np.testing.assert_allclose(got, expect, rtol=1e-9)
    # heavy tail: far away the penalty is bounded by the uniform floor
    assert got[2] == pytest.approx(np.log(0.2 / (area * 2 * np.pi)), rel=1e-6)


def test_mixture_proposal_divides_out_the_proposal(lab_map_path):
    """Injected particles must not drag the weighted cloud toward the network pose by themselves:
    with no measurement the weighted mean after injection stays at the prior's mean."""
    grid = load_map(lab_map_path)
    prior_mean = np.array([2.0, 3.0, 0.0])
    net_mean = np.array([2.4, 3.0, 0.0])
    shifts_corrected, shifts_naive = [], []
    for seed in range(5):
        loc = HybridLocalizer(grid, None, None, LIDAR, MCLParams(n_particles=4000),
                              HybridParams(kidnap_prior=1e-6, kde_bandwidth_m=0.1,
                                           kde_bandwidth_rad=0.05), np.random.default_rng(seed))
        loc.mcl.init_gaussian(prior_mean, np.diag([0.2**2, 0.2**2, 0.05**2]))
        before = loc.mcl.poses.copy()
        loc._inject(net_mean, np.diag([0.2**2, 0.2**2, 0.05**2]), 0.5)
        w = np.exp(loc.mcl.log_weights)
        shifts_corrected.append(np.sum(w * loc.mcl.poses[:, 0]) / w.sum() - prior_mean[0])
        # what a naive injection (equal weights, as als_ros) would give
        naive = loc.mcl.poses[:, 0]
        shifts_naive.append(naive.mean() - before[:, 0].mean())
    assert abs(np.mean(shifts_corrected)) < 0.03
    assert np.mean(shifts_naive) > 0.15


def _scans_along(grid, poses):
    r = grid.raycast_poses(poses, LIDAR.angles, LIDAR.range_max_m)
    return [Scan.from_spec(x.astype(np.float32), LIDAR) for x in r]


def _path(n=60):
    poses = [np.array([1.0, 1.0, 0.0])]
    for _ in range(n - 1):
        poses.append(compose(poses[-1], np.array([0.08, 0.0, 0.02])))
    return np.array(poses)


def test_tracking_without_network_and_hostile_inputs(lab_map_path):
    grid = load_map(lab_map_path)
    gt = _path()
    scans = _scans_along(grid, gt)
    loc = _loc(grid)
    e = loc.step(None, scans[0], gt[0])
    assert e.status == "uninitialized" and np.all(np.isfinite(e.pose))
    loc.initialize(gt[0], np.diag([0.01, 0.01, 0.005]))
    errs = []
    for k in range(1, len(gt)):
        e = loc.step(None, scans[k], gt[k])  # perfect odometry in the map frame
        errs.append(np.hypot(*(e.pose[:2] - gt[k, :2])))
        assert np.all(np.isfinite(e.pose)) and np.all(np.isfinite(e.cov))
    assert np.mean(errs) < 0.08
    # hostile inputs: NaN ranges, no scan, NaN odometry, wrong beam count, wrong odometry shape
    bad = scans[-1].ranges.copy()
    bad[:] = np.nan
    e = loc.step(None, bad, gt[-1])
    assert "no_valid_beams" in e.flags and np.all(np.isfinite(e.pose))
    e = loc.step(None, None, gt[-1])
    assert "no_scan" in e.flags and np.all(np.isfinite(e.pose))
    e = loc.step(None, scans[-1], np.array([np.nan, 0, 0]))
    assert "bad_odom" in e.flags and np.all(np.isfinite(e.pose))
    with pytest.raises(InputError, match="180 beams"):
        loc.step(None, np.ones(90, np.float32), gt[-1])
    with pytest.raises(InputError, match="odom"):
        loc.step(None, scans[-1], np.zeros(2))
    assert set(e.timings_ms) >= {"network_ms", "filter_ms", "lost_check_ms", "total_ms"}
    assert e.timings_ms["total_ms"] == pytest.approx(
        e.timings_ms["network_ms"] + e.timings_ms["filter_ms"] + e.timings_ms["lost_check_ms"])


def test_same_seed_same_result(lab_map_path):
    grid = load_map(lab_map_path)
    gt = _path(20)
    scans = _scans_along(grid, gt)
    out = []
    for _ in range(2):
        loc = _loc(grid)
        loc.initialize(gt[0], np.diag([0.05, 0.05, 0.01]))
        out.append(np.array([loc.step(None, s, g).pose for s, g in zip(scans, gt)]))
    np.testing.assert_array_equal(out[0], out[1])


def test_kde_kernel_matches_numpy_reference(rng):
    from hybridloc._kde import log_kde_se2
    from hybridloc.geometry import angle_diff

    x = np.column_stack([rng.normal(size=(50, 2)), rng.uniform(-np.pi, np.pi, 50)])
    ref = np.column_stack([rng.normal(size=(30, 2)), rng.uniform(-np.pi, np.pi, 30)])
    ref[0, 2], x[0, 2] = np.pi - 0.01, -np.pi + 0.01  # across the ±pi seam
    lw = np.log(rng.dirichlet(np.ones(30)))
    h = np.array([0.3, 0.3, 0.2])
    d = (x[:, None, :] - ref[None]) / h
    d[..., 2] = angle_diff(x[:, None, 2], ref[None, :, 2]) / h[2]
    expect = np.logaddexp.reduce(lw[None] - 0.5 * (d**2).sum(-1), axis=1) - np.log(h).sum() - 1.5 * np.log(2 * np.pi)
    np.testing.assert_allclose(log_kde_se2(x, ref, lw, h), expect, rtol=1e-10)
    # the parallel kernel (used for large particle sets) gives bit-identical values, far-away poses included
    far = np.vstack([x, [[1e3, 1e3, 0.0]]])
    serial = log_kde_se2(far, ref, lw, h, parallel=False)
    np.testing.assert_array_equal(log_kde_se2(far, ref, lw, h, parallel=True), serial)
    assert np.isfinite(serial).all() and serial[-1] < -1e6


def test_resample_move_after_initialization_and_after_a_jump(lab_map_path):
    """Initialized 0.3 m off the truth with a cloud too tight to contain it, the localizer with
    resample-move steps is within 5 cm after 10 frames; with move_steps=0 it is still > 10 cm off.
    A jump of the estimate (here: a teleport of the cloud) restarts the moves."""
    grid = load_map(lab_map_path)
    gt = _path(40)
    scans = _scans_along(grid, gt)
    errs = {}
    for steps in (0, 40):
        loc = _loc(grid, move_steps=steps)
        loc.initialize(gt[0] + np.array([0.3, -0.2, 0.05]), np.diag([0.02**2, 0.02**2, 0.01**2]))
        for k in range(1, 11):
            e = loc.step(None, scans[k], gt[k])
        errs[steps] = float(np.hypot(*(e.pose[:2] - gt[10, :2])))
        assert ("move_ms" in e.timings_ms) == (steps > 0)
    assert errs[40] < 0.05 and errs[0] > 0.1, errs  # measured 0.019 vs 0.134 m
    loc = _loc(grid, move_steps=3)
    loc.initialize(gt[0], np.diag([0.02**2, 0.02**2, 0.01**2]))
    for k in range(1, 6):
        e = loc.step(None, scans[k], gt[k])
    assert "move_ms" not in e.timings_ms  # the three steps after the initialization are used up
    loc.mcl.init_gaussian(gt[6] + np.array([1.0, 0.0, 0.0]), np.diag([0.02**2, 0.02**2, 0.01**2]))
    e = loc.step(None, scans[6], gt[6])
    assert "move_ms" in e.timings_ms  # the estimate jumped by 1 m: moves again


def test_switch_candidates_are_refined_coarse_to_fine(lab_map_path):
    """Candidates drawn 0.3-0.6 m around the truth: the refined best lies within 15 cm of the truth and
    fits the scan better than every raw candidate; without refinement rounds it is the raw best."""
    grid = load_map(lab_map_path)
    gt = _path(2)
    scan = _scans_along(grid, gt)[0]
    loc = _loc(grid, switch_candidates=200)
    loc.initialize(gt[0], np.diag([0.01, 0.01, 0.005]))
    loc.step(None, scan, gt[0])
    rng = np.random.default_rng(3)
    ang = rng.uniform(-np.pi, np.pi, 30)
    rad = rng.uniform(0.3, 0.6, 30)
    cand = gt[0] + np.column_stack([rad * np.cos(ang), rad * np.sin(ang), rng.normal(0, 0.05, 30)])
    raw = loc._fit_at(cand, scan)
    best, fit = loc._best_candidate(cand.copy(), scan)
    assert fit > raw.max() and np.hypot(*(best[:2] - gt[0, :2])) < 0.15  # measured 0.63 vs 0.27, 0.11 m
    loc0 = _loc(grid, switch_refine_rounds=0)
    loc0.initialize(gt[0], np.diag([0.01, 0.01, 0.005]))
    loc0.step(None, scan, gt[0])
    b0, f0 = loc0._best_candidate(cand.copy(), scan)
    assert f0 == pytest.approx(raw.max()) and np.array_equal(b0, cand[np.argmax(raw)])


def _corridor_with_alcoves():
    """A 14 x 2 m corridor at 0.05 m with alcoves every 3 m along its north wall, and one extra alcove
    at x = 1 m: poses 3 m apart see nearly the same scan, and near the west end the extra alcove
    makes the true pose fit better than its look-alike."""
    from hybridloc.grid import OccupancyGrid

    res = 0.05
    d = np.full((int(3.0 / res), int(14.0 / res)), 100, np.int16)
    d[int(0.1 / res):int(2.0 / res), int(0.1 / res):int(13.9 / res)] = 0
    for x0 in (1.0, 3.5, 6.5, 9.5, 12.5):
        d[int(2.0 / res):int(2.6 / res), int(x0 / res):int((x0 + 0.6) / res)] = 0
    return OccupancyGrid(d, res, (0.0, 0.0, 0.0))


def test_broad_network_pose_metres_away_is_injected_even_when_mahalanobis_agrees():
    """The estimate is parked on a look-alike 3 m east of the truth. The network pose lies at the truth
    with u_p = 2 m2, so its Mahalanobis distance (about 1.5) "agrees" with the estimate. Injecting
    particles from it anyway (``inject_agree_dist_m`` = 1 m) lets the filter find the truth in most
    seeds; with the old rule (agreeing = no injection, ``inject_agree_dist_m`` = inf) it mostly stays
    on look-alikes."""
    from hybridloc.eval.methods import PredictionCache, _CachedGate, _CachedPredictor

    grid = _corridor_with_alcoves()
    gt = np.array([[2.0 + 0.02 * k, 1.0, 0.0] for k in range(100)])
    scans = _scans_along(grid, gt)
    preds = {(0, k): _pred(gt[k], u_p=2.0, u_q=0.05) for k in range(len(gt))}
    cache = PredictionCache(preds, {key: True for key in preds}, "scan", LIDAR)
    found = {}
    for dist in (1.0, math.inf):
        found[dist] = 0
        for seed in range(1, 7):
            cp = _CachedPredictor(cache)
            loc = HybridLocalizer(grid, cp, _CachedGate(cache, cp), LIDAR, MCLParams(n_particles=1000),
                                  HybridParams(inject_agree_dist_m=dist), np.random.default_rng(seed))
            loc.initialize(gt[0] + np.array([3.0, 0.0, 0.0]), np.diag([0.05**2, 0.05**2, 0.02**2]))
            assert loc._mahalanobis(gt[0], prediction_covariance(preds[(0, 0)]) * 4.0, loc.mcl.estimate()) < 4.0
            for k in range(len(gt)):
                cp.current = (0, k)
                e = loc.step(None, scans[k], gt[k])
            found[dist] += int(np.hypot(*(e.pose[:2] - gt[-1, :2])) < 0.1)
    assert found[1.0] >= 5 and found[math.inf] <= 2, found  # measured 5 of 6 vs 2 of 6
