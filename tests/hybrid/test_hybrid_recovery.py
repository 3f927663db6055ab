"""The switch check: candidates refined coarse to fine; a hypothesis must beat the estimate to win."""

import numpy as np
import pytest
from hybridhelp import LIDAR, aliased_corridor, path, scans_along

from hybridloc.grid import load_map
from hybridloc.hybrid import Hypothesis, SwitchCheck, SwitchParams
from hybridloc.mcl import LikelihoodField


def _fits(grid, scan):
    return LikelihoodField(grid, range_max_m=LIDAR.range_max_m).fit_function(scan, LIDAR.mount_pose)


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


def _aliased_setup():
    from hybridloc.mcl import LikelihoodField

    grid = aliased_corridor()
    truth = np.array([17.0, 1.5, 0.3])
    est = truth + np.array([4.0, 0.0, 0.0])  # the look-alike place one pitch along
    lf = LikelihoodField(grid, range_max_m=LIDAR.range_max_m)
    fits = _fits(grid, scans_along(grid, truth[None])[0])
    cov = np.diag([0.1**2, 0.1**2, 0.03**2])
    est_cov = np.diag([0.05**2, 0.05**2, 0.02**2])
    return grid, truth, est, fits, cov, est_cov, lf.fit_level(0.55)


def test_a_look_alike_place_is_left_once_the_network_confirms_the_other(tmp_path):
    """The estimate sits on a look-alike 4 m from the truth and fits the scan as well as the truth (within
    0.05 per beam, measured), so no hypothesis can beat it on the scan; the network points at the truth.
    With network_confirmations = 3 the truth becomes a network hypothesis on the first frame and wins on
    the third agreeing output after it; with 0 it is rejected at once (the behaviour before)."""
    grid, truth, est, fits, cov, est_cov, level = _aliased_setup()
    f_est, f_truth = float(fits(est[None])[0]), float(fits(truth[None])[0])
    assert abs(f_est - f_truth) < 0.05 and f_truth > level
    net = [(truth, cov, 1.0)]
    check = SwitchCheck(SwitchParams(candidates=200), grid.is_free, np.random.default_rng(4))
    flags: list[str] = []
    why = "3 disagreeing network poses"
    kw = {"votes": net, "est_cov": est_cov, "level": level}
    assert check.check(fits, est, f_est, truth, net, why, flags, **kw) is None
    h = check.pending
    assert h is not None and h.by_network and h.votes == 0 and not flags
    assert np.hypot(*(h.pose[:2] - truth[:2])) < 0.15
    assert check.check(fits, est, f_est, truth, None, why, flags, **kw) is None and check.pending.votes == 1
    assert check.check(fits, est, f_est, truth, None, why, flags, votes=None, est_cov=est_cov,
                       level=level) is None and check.pending.votes == 1  # no accepted output: no vote
    assert check.check(fits, est, f_est, truth, None, why, flags, **kw) is None and check.pending.votes == 2
    s = check.check(fits, est, f_est, truth, None, why, flags, **kw)
    assert s is not None and s.hypothesis.by_network and s.hypothesis.votes == 3 and check.pending is None
    assert np.hypot(*(s.hypothesis.pose[:2] - truth[:2])) < 0.15 and not flags
    off = SwitchCheck(SwitchParams(candidates=200, network_confirmations=0), grid.is_free, np.random.default_rng(4))
    flags = []
    assert off.check(fits, est, f_est, truth, net, why, flags, **kw) is None
    assert off.pending is None and flags == ["network_hypothesis_rejected"]


def test_a_network_hypothesis_is_dropped_when_the_network_agrees_with_the_estimate():
    """One accepted output on the estimate drops a pending network hypothesis; so does a hypothesis that no
    longer fits (the network pointing at a wall niche the scan does not show)."""
    grid, truth, est, fits, cov, est_cov, level = _aliased_setup()
    f_est = float(fits(est[None])[0])
    net = [(truth, cov, 1.0)]
    check = SwitchCheck(SwitchParams(candidates=200), grid.is_free, np.random.default_rng(5))
    flags: list[str] = []
    kw = {"est_cov": est_cov, "level": level}
    check.check(fits, est, f_est, truth, net, "3 disagreeing network poses", flags, votes=net, **kw)
    assert check.pending is not None and check.pending.by_network
    on_est = [(est, cov, 0.6), (truth, cov, 0.4)]  # one accepted mode agrees with the estimate
    assert check.check(fits, est, f_est, truth, None, "x", flags, votes=on_est, **kw) is None
    assert check.pending is None and flags == ["network_hypothesis_rejected"]
    # the network at a place 2 m off the look-alike pitch: it fits worse than the estimate by far, rejected
    wrong = truth + np.array([2.0, 0.0, 0.0])
    flags = []
    check.check(fits, est, f_est, truth, [(wrong, np.diag([0.02**2, 0.02**2, 0.01**2]), 1.0)], "x", flags,
                votes=None, **kw)
    assert check.pending is None and flags == ["network_hypothesis_rejected"]


def test_far_outputs_are_checked_though_the_estimate_is_not_suspect(lab_map_path):
    """An estimate 1.5 m off the truth that the lost detector does not suspect (a broad network output
    "agrees" with it by Mahalanobis distance): after lost.disagree_after (3) accepted outputs in a row with
    every mode farther than injection.agree_dist_m (1 m) from it, the outputs' hypotheses are checked like a
    suspect estimate's (with a quarter of the candidates), and the truth, which fits better by the margin,
    wins. Two far outputs are not enough; one output near the estimate restarts the count; no accepted output
    leaves it; a correct estimate is checked once per run of 3 far outputs, and kept."""
    grid = load_map(lab_map_path)
    gt = path(2)
    fits = _fits(grid, scans_along(grid, gt)[0])
    broad = np.diag([1.5**2, 1.5**2, 0.05**2])
    off = gt[0] + np.array([1.5, 0.5, 0.0])
    f_off = float(fits(off[None])[0])
    assert float(fits(gt[0][None])[0]) > f_off + 0.3
    net = [(gt[0] + np.array([0.3, -0.2, 0.02]), broad, 1.0)]  # 0.36 m from the truth, 1.6 m from the estimate
    near = [(off + np.array([0.5, 0.0, 0.0]), broad, 1.0)]
    check = SwitchCheck(SwitchParams(candidates=300, far_checks=True), grid.is_free, np.random.default_rng(5),
                        far_m=1.0, far_after=3)
    args = (fits, off, f_off, gt[0])
    assert check.check(*args, net, "", [], suspect=False) is None and check.far == 1
    assert check.check(*args, net, "", [], suspect=False) is None and check.far == 2
    assert check.check(*args, None, "", [], suspect=False) is None and check.far == 2  # nothing accepted
    assert check.check(*args, near, "", [], suspect=False) is None and check.far == 0  # near: count restarts
    assert check.pending is None
    for _ in range(2):
        assert check.check(*args, net, "", [], suspect=False) is None
    s = check.check(*args, net, "", [], suspect=False)
    assert s is not None and not s.hypothesis.by_network and s.hypothesis.why == "3 network poses > 1 m away"
    assert np.hypot(*(s.hypothesis.pose[:2] - gt[0, :2])) < 0.15 and s.fit > s.estimate_fit + 0.3
    check.reset()
    assert check.far == 0
    quiet = SwitchCheck(SwitchParams(candidates=300), grid.is_free, np.random.default_rng(5), far_m=1.0, far_after=3)
    for _ in range(3):
        assert quiet.check(*args, net, "", [], suspect=False) is None  # far_checks off (the default): counted only
    assert quiet.far == 3 and quiet.pending is None
    # the estimate at the truth, the outputs 1.6 m off: each run of 3 far outputs buys one check (rejected)
    flags: list[str] = []
    at = (fits, gt[0], float(fits(gt[0][None])[0]), gt[0])
    bad = [(off, broad, 1.0)]
    checked = []
    for _ in range(7):
        n = len(flags)
        assert check.check(*at, bad, "", flags, suspect=False) is None
        checked.append(len(flags) > n)
    assert checked == [False, False, True, False, False, True, False] and check.pending is None


def test_far_outputs_do_not_open_a_look_alike_vote():
    """On a look-alike 4 m from the truth (the scan fits both as well) a mixture network's far outputs alone do
    not make a network hypothesis: only a suspect estimate opens the vote (the lost detector's 3 disagreeing
    outputs). Suspect, the same outputs open it."""
    grid, truth, est, fits, cov, est_cov, level = _aliased_setup()
    f_est = float(fits(est[None])[0])
    net = [(truth, cov, 0.7), (truth + np.array([-4.0, 0.0, 0.0]), cov, 0.3)]
    kw = {"votes": net, "est_cov": est_cov, "level": level}
    check = SwitchCheck(SwitchParams(candidates=200, far_checks=True), grid.is_free, np.random.default_rng(6),
                        far_after=1)
    flags: list[str] = []
    assert check.check(fits, est, f_est, truth, net, "", flags, suspect=False, **kw) is None
    assert check.pending is None and flags == ["network_hypothesis_rejected"]
    assert check.check(fits, est, f_est, truth, net, "3 disagreeing network poses", [], suspect=True, **kw) is None
    assert check.pending is not None and check.pending.by_network


def test_a_network_hypothesis_may_fit_worse_than_the_estimate_by_one_nat_at_most():
    """The network decides between look-alikes only where the scan cannot tell them apart: its hypothesis may
    fit worse than the estimate by at most NETWORK_NATS / fits.nats per beam (one nat of the filter's scan
    likelihood), not by the switch margin. A hypothesis 0.1 m off the truth (no refinement) fits worse by d:
    with nats = 0.5 / d (tolerance 2 d) it is kept, with nats = 2 / d (tolerance d / 2) it is rejected."""
    from hybridloc.mcl.likelihood import ScanFit

    grid, truth, est, fits, cov, est_cov, level = _aliased_setup()
    hyp = truth + np.array([0.1, 0.0, 0.0])
    f_est = float(fits(est[None])[0])
    d = f_est - float(fits(hyp[None])[0])
    assert 0.005 < d < SwitchParams().margin, d
    assert 30 < fits.nats < 400  # beams used x tempering of this scan
    net = [(hyp, np.diag([1e-8, 1e-8, 1e-10]), 1.0)]
    for nats, kept in ((0.5 / d, True), (2.0 / d, False)):
        check = SwitchCheck(SwitchParams(candidates=40, refine_rounds=0), grid.is_free, np.random.default_rng(0))
        flags: list[str] = []
        f = ScanFit(fits.field, fits.endpoints, nats)
        assert check.check(f, est, f_est, truth, net, "3 disagreeing network poses", flags, votes=net,
                           est_cov=est_cov, level=level) is None
        assert (check.pending is not None and check.pending.by_network) == kept, (nats, flags)
        assert flags == ([] if kept else ["network_hypothesis_rejected"])


def test_a_turned_look_alike_must_fit_better_than_the_estimate():
    """A network hypothesis facing the other way from the estimate (headings more than 90° apart) gets the one-nat
    tolerance with the sign turned: the scan must prefer it by NETWORK_NATS / fits.nats per beam (t = 0.02 here),
    where a same-facing one may fit worse by as much. The hypothesis fits f (0.1 m off the truth, no refinement);
    the estimate's fit is given: f + t/2 keeps a same-facing hypothesis and rejects a turned one; f - t/2 still
    rejects the turned one, f - 2t keeps it, and it stays pending on the next frame with one more vote. (f is the
    fit of the best of the check's own 40 draws, replayed with its seed: the field is not smooth at 0.1 mm.)"""
    from hybridloc.hybrid.recovery import network_tolerance
    from hybridloc.mcl.likelihood import ScanFit

    grid, truth, est, fits, cov, est_cov, level = _aliased_setup()
    hyp = truth + np.array([0.1, 0.0, 0.0])
    t = 0.02
    f = ScanFit(fits.field, fits.endpoints, 1.0 / t)
    net = [(hyp, np.diag([1e-8, 1e-8, 1e-10]), 1.0)]
    params = SwitchParams(candidates=40, refine_rounds=0)
    f_hyp = SwitchCheck(params, grid.is_free, np.random.default_rng(0)).best_of_components(net, f)[1]
    assert f_hyp > level + 2 * t
    turned = est + np.array([0.0, 0.0, np.pi])
    assert network_tolerance(f, hyp, est) == pytest.approx(t)
    assert network_tolerance(f, hyp, turned) == pytest.approx(-t)
    assert network_tolerance(f, hyp, hyp) == pytest.approx(t)
    for est_pose, est_fit, kept in ((est, f_hyp + t / 2, True), (turned, f_hyp + t / 2, False),
                                    (turned, f_hyp - t / 2, False), (turned, f_hyp - 2 * t, True)):
        check = SwitchCheck(params, grid.is_free, np.random.default_rng(0))
        flags: list[str] = []
        kw = {"votes": net, "est_cov": est_cov, "level": level}
        assert check.check(f, est_pose, est_fit, truth, net, "3 disagreeing network poses", flags, **kw) is None
        assert (check.pending is not None and check.pending.by_network) == kept, (est_pose, est_fit - f_hyp, flags)
        assert flags == ([] if kept else ["network_hypothesis_rejected"])
        if kept:
            assert check.check(f, est_pose, est_fit, truth, None, "x", flags, **kw) is None
            assert check.pending is not None and check.pending.votes == 1 and not flags


@pytest.mark.parametrize("half_turns", [True, False])
def test_a_mode_facing_the_wrong_way_is_tried_turned_by_half_a_turn(lab_map_path, half_turns):
    """The network puts its mode at the truth's position facing the other way (heading + π), the estimate is 1 m
    off: with ``half_turns`` the check draws around the mode turned back too and switches to the truth (heading
    within 0.05 rad); without, every candidate faces the wrong way and nothing beats the estimate."""
    grid = load_map(lab_map_path)
    gt = path(2)
    fits = _fits(grid, scans_along(grid, gt)[0])
    cov = np.diag([0.1**2, 0.1**2, 0.05**2])
    mode = gt[0] + np.array([0.0, 0.0, np.pi])
    off = gt[0] + np.array([1.0, 0.5, 0.0])
    check = SwitchCheck(SwitchParams(candidates=200, half_turns=half_turns), grid.is_free, np.random.default_rng(4))
    flags: list[str] = []
    s = check.check(fits, off, float(fits(off[None])[0]), gt[0], [(mode, cov, 1.0)], "scan fit", flags)
    if half_turns:
        assert s is not None and s.hypothesis.why == "scan fit; a mode turned by half a turn"
        assert np.hypot(*(s.hypothesis.pose[:2] - gt[0, :2])) < 0.1
        assert abs(np.angle(np.exp(1j * (s.hypothesis.pose[2] - gt[0, 2])))) < 0.05
    else:
        assert s is None and check.pending is None and flags == ["network_hypothesis_rejected"]


def test_a_look_alike_is_left_for_a_mode_facing_the_wrong_way_by_turned_votes():
    """In the aliased corridor the estimate sits on the look-alike one pitch along and the network's only mode lies
    at the truth facing the other way (heading + π). Turned back (``half_turns``) it fits as well as the estimate
    (0.63 per beam; the mode's own candidates at best 0.51, more than one nat worse):
    a network hypothesis that the outputs vote for with their modes turned the same way, won on the third vote;
    an output whose turned mode agrees with the estimate drops it. Without ``half_turns`` nothing is opened."""
    grid, truth, est, fits, cov, est_cov, level = _aliased_setup()
    f_est = float(fits(est[None])[0])
    net = [(truth + np.array([0.0, 0.0, np.pi]), cov, 1.0)]
    why = "3 disagreeing network poses"
    kw = {"votes": net, "est_cov": est_cov, "level": level}
    check = SwitchCheck(SwitchParams(candidates=200, half_turns=True), grid.is_free, np.random.default_rng(5))
    flags: list[str] = []
    assert check.check(fits, est, f_est, truth, net, why, flags, **kw) is None
    h = check.pending
    assert h is not None and h.by_network and h.turned and h.votes == 0 and not flags
    assert np.hypot(*(h.pose[:2] - truth[:2])) < 0.15 and abs(np.angle(np.exp(1j * (h.pose[2] - truth[2])))) < 0.1
    for votes in (1, 2):
        assert check.check(fits, est, f_est, truth, None, why, flags, **kw) is None and check.pending.votes == votes
    s = check.check(fits, est, f_est, truth, None, why, flags, **kw)
    assert s is not None and s.hypothesis.turned and s.hypothesis.votes == 3
    assert s.hypothesis.why == "3 disagreeing network poses; a mode turned by half a turn"
    again = SwitchCheck(SwitchParams(candidates=200, half_turns=True), grid.is_free, np.random.default_rng(5))
    again.check(fits, est, f_est, truth, net, why, flags, **kw)  # opened as above, then a turned vote on the estimate
    on_est = [(est + np.array([0.0, 0.0, np.pi]), cov, 1.0)]
    assert again.pending.turned and again.check(fits, est, f_est, truth, None, why, flags, votes=on_est,
                                                est_cov=est_cov, level=level) is None
    assert again.pending is None and flags == ["network_hypothesis_rejected"]
    off = SwitchCheck(SwitchParams(candidates=200, half_turns=False), grid.is_free, np.random.default_rng(5))
    off.check(fits, est, f_est, truth, net, why, [], **kw)
    assert off.pending is None
