"""The switch check: candidates refined coarse to fine; a hypothesis must beat the estimate to win."""

import numpy as np
import pytest
from hybridhelp import LIDAR, path, scans_along

from hybridloc.grid import load_map
from hybridloc.hybrid import Hypothesis, SwitchCheck, SwitchParams
from hybridloc.mcl import LikelihoodField


def _fits(grid, scan):
    lf = LikelihoodField(grid, range_max_m=LIDAR.range_max_m)
    e = lf.endpoints(scan, LIDAR.mount_pose)
    return lambda poses: lf.mean_log_likelihood_endpoints(poses, e)


def test_switch_candidates_are_refined_coarse_to_fine(lab_map_path):
    """Candidates drawn 0.3-0.6 m around the truth: the refined best lies within 15 cm of the truth and
    fits the scan better than every raw candidate; without refinement rounds it is the raw best."""
    grid = load_map(lab_map_path)
    gt = path(2)
    fits = _fits(grid, scans_along(grid, gt)[0])
    rng = np.random.default_rng(3)
    ang = rng.uniform(-np.pi, np.pi, 30)
    rad = rng.uniform(0.3, 0.6, 30)
    cand = gt[0] + np.column_stack([rad * np.cos(ang), rad * np.sin(ang), rng.normal(0, 0.05, 30)])
    raw = fits(cand)
    check = SwitchCheck(SwitchParams(candidates=200), grid.is_free, np.random.default_rng(0))
    best, fit = check.best_candidate(cand.copy(), fits)
    assert fit > raw.max() and np.hypot(*(best[:2] - gt[0, :2])) < 0.2  # measured 0.62 vs 0.28, 0.15 m
    check0 = SwitchCheck(SwitchParams(refine_rounds=0), grid.is_free, np.random.default_rng(0))
    b0, f0 = check0.best_candidate(cand.copy(), fits)
    assert f0 == pytest.approx(raw.max()) and np.array_equal(b0, cand[np.argmax(raw)])


def test_hypothesis_must_beat_the_estimate_and_be_confirmed(lab_map_path):
    """An estimate 1 m off the truth fits worse than a network pose at the truth: with two confirmations
    the check proposes on the first frame and switches on the second; a network pose far from the truth
    (fitting worse than the estimate at the truth) is rejected."""
    grid = load_map(lab_map_path)
    gt = path(3)
    scans = scans_along(grid, gt)
    cov = np.diag([0.05**2, 0.05**2, 0.02**2])
    check = SwitchCheck(SwitchParams(candidates=100, confirmations=2), grid.is_free, np.random.default_rng(1))
    off = gt[0] + np.array([1.0, 0.5, 0.0])
    fits0 = _fits(grid, scans[0])
    flags: list[str] = []
    assert check.check(fits0, off, float(fits0(off[None])[0]), gt[0], [(gt[0], cov, 1.0)], "scan fit", flags) is None
    assert isinstance(check.pending, Hypothesis) and check.pending.confirmations == 1 and not flags
    fits1 = _fits(grid, scans[1])
    off1 = gt[1] + np.array([1.0, 0.5, 0.0])
    s = check.check(fits1, off1, float(fits1(off1[None])[0]), gt[1])  # odometry = ground truth here
    assert s is not None and s.hypothesis.confirmations == 2 and s.hypothesis.why == "scan fit"
    assert np.hypot(*(s.hypothesis.pose[:2] - gt[1, :2])) < 0.1 and s.fit > s.estimate_fit + 0.3
    assert check.pending is None
    # the estimate at the truth, the network 1 m off: rejected
    flags = []
    assert check.check(fits0, gt[0], float(fits0(gt[0][None])[0]), gt[0], [(off, cov, 1.0)], "scan fit", flags) is None
    assert flags == ["network_hypothesis_rejected"] and check.pending is None


def test_each_mode_is_refined_and_the_best_is_proposed(lab_map_path):
    """Two modes, one 1 m off the truth and the (lighter) other at the truth: the hypothesis is the truth's."""
    grid = load_map(lab_map_path)
    gt = path(2)
    fits = _fits(grid, scans_along(grid, gt)[0])
    cov = np.diag([0.05**2, 0.05**2, 0.02**2])
    check = SwitchCheck(SwitchParams(candidates=200), grid.is_free, np.random.default_rng(2))
    off = gt[0] + np.array([1.0, 0.5, 0.0])
    far = gt[0] + np.array([2.0, -0.5, 0.3])
    s = check.check(fits, far, float(fits(far[None])[0]), gt[0], [(off, cov, 0.8), (gt[0], cov, 0.2)], "scan fit")
    assert s is not None and np.hypot(*(s.hypothesis.pose[:2] - gt[0, :2])) < 0.1
