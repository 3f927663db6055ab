"""Places from the scan alone: while the scan fit is low, the global scan search proposes the switch check's scan
hypotheses; a correct track never searches, and a look-alike place is never taken on the scan's word."""

import math

import numpy as np
import pytest
from hybridhelp import LIDAR, aliased_corridor, localizer, path, scans_along

from hybridloc.geometry import compose, relative
from hybridloc.grid import load_map
from hybridloc.hybrid import SwitchCheck, SwitchParams
from hybridloc.hybrid.measurement import network_loglik
from hybridloc.hybrid.search import PlaceSearch, Watched
from hybridloc.mcl import LikelihoodField
from hybridloc.mcl.globalsearch import SearchParams

TIGHT = np.diag([0.05**2, 0.05**2, 0.02**2])


def _run(grid, gt, scans, seed, start, **sections):
    loc = localizer(grid, seed=seed, **sections)
    loc.initialize(start, TIGHT)
    errs = [math.dist(loc.step(None, scans[k], gt[k]).pose[:2], gt[k][:2]) for k in range(1, len(gt))]
    return loc, np.array(errs)


def test_a_confident_wrong_start_is_found_again_by_the_scan_search(lab_map_path):
    """Started tightly 3.9 m and 57 degrees off in the lab, no network: with the search, one search on the first
    (suspect) frame finds the truth, but another place fits within the margin of it, so the scan does not name it:
    both are watched, and the truth wins on the 4th frame after, leading by more than the evidence; the estimate is
    within 5 cm of the truth from then on (3 seeds; measured 0.11-0.12 m on the switch frame, then <= 0.01 m).
    Without the search the same starts are still more than 1.5 m off after 39 frames (measured 1.52-4.26 m)."""
    grid = load_map(lab_map_path)
    gt = path(40)
    scans = scans_along(grid, gt)
    start = gt[0] + [3.0, 2.5, 1.0]
    for seed in range(3):
        loc, errs = _run(grid, gt, scans, seed, start)
        assert loc.search.searches == 1 and errs[5:].max() < 0.05 and len(loc.events) == 2
        assert "a place the scan search found won over the 4 frames" in loc.events[-1]["reason"]
        off, errs_off = _run(grid, gt, scans, seed, start, search=SearchParams(enabled=False))
        assert off.search.searches == 0 and errs_off.min() > 1.5 and len(off.events) == 1


def test_a_correct_track_never_searches(lab_map_path):
    grid = load_map(lab_map_path)
    gt = path(40)
    loc, errs = _run(grid, gt, scans_along(grid, gt), 0, gt[0])
    assert loc.search.searches == 0 and errs.max() < 0.1 and len(loc.events) == 1


def test_the_search_runs_on_the_first_suspect_frame_and_every_nth_after(lab_map_path):
    s = PlaceSearch(load_map(lab_map_path), SearchParams(every=3))
    due = [s.due(x) for x in (True, True, True, True, False, True, True)]
    assert due == [True, False, False, True, False, True, False]
    assert not PlaceSearch(load_map(lab_map_path), SearchParams(enabled=False)).due(True)


def test_a_look_alike_place_from_the_search_is_not_taken_on_the_scan_alone():
    """Aliased corridor: a searched place 4 m along (the next look-alike) fits as well as the estimate at the truth,
    so no scan hypothesis opens (it would need the margin) and no look-alike vote either (the search never votes).
    Against an estimate that fits badly the same place opens a scan hypothesis: the scan cannot tell look-alikes
    apart, and only a later network vote can."""
    grid = aliased_corridor()
    truth = np.array([12.5, 1.5, 0.0])
    scan = scans_along(grid, truth[None])[0]
    lf = LikelihoodField(grid, range_max_m=LIDAR.range_max_m)
    fits = lf.fit_function(scan, LIDAR.mount_pose)
    sw = SwitchCheck(SwitchParams(), grid.is_free, np.random.default_rng(0))
    flags = []
    look_alike = [(truth + [4.0, 0.0, 0.0], sw.hypothesis_cov(), 1.0)]
    f_truth, f_alike = fits(np.array([truth, look_alike[0][0]]))
    assert abs(f_truth - f_alike) < 0.05  # the places look alike to the scan
    sw.propose_scan(fits, truth, f_truth, truth, look_alike, "scan fit", flags)
    assert sw.pending is None and flags == ["network_hypothesis_rejected"]
    wrong = truth + [2.0, -0.6, 0.3]  # an estimate that fits badly: the look-alike beats it, as a scan hypothesis
    f_wrong = float(fits(wrong[None])[0])
    sw.propose_scan(fits, wrong, f_wrong, truth, look_alike, "scan fit", flags)
    h = sw.pending
    assert h is not None and h.source == "scan search" and not h.by_network and math.dist(h.pose[:2], truth[:2]) > 3.5


def test_a_fit_drops_below_the_median_of_the_window_by_the_margin(lab_map_path):
    """window 4: nothing is judged before 2 fits; then a fit more than 0.3 below the median of the previous ones
    (at most 4) has dropped. Non-finite fits are neither judged nor recorded; reset keeps the fits."""
    s = PlaceSearch(load_map(lab_map_path), SearchParams(window=4))
    seen = [s.dropped(f, 0.3) for f in (0.6, 0.2, 0.6, 0.3, 0.1, float("nan"), 0.5, 0.09, 0.11)]
    # medians of the previous fits: -, -, 0.4, 0.6, 0.45, -, 0.25 (0.2 0.6 0.3 0.1), 0.4 (0.6 0.3 0.1 0.5), 0.2
    assert seen == [False, False, False, False, True, False, False, True, False]
    s.reset()  # a (re-)initialization keeps the fits: the drop is still judged against the track before it
    assert s.dropped(-5.0, 0.3)


def _follow_frames(grid, gap, frames=6):
    """A place watched at the truth of the lab path, the estimate far away (its own fit there far lower) but passed
    as fitting ``gap`` per beam below the truth's on every frame; the follow() result of each frame."""
    gt = path(frames + 1)
    scans = scans_along(grid, gt)
    lf = LikelihoodField(grid, range_max_m=LIDAR.range_max_m)
    s = PlaceSearch(grid, SearchParams())
    s.watched.append(Watched(gt[0].copy(), gt[0].copy()))
    wrong = np.array([9.0, 6.0, 2.0])
    out = []
    for k in range(1, frames + 1):
        fits = lf.fit_function(scans[k], LIDAR.mount_pose)
        f_truth = float(fits(gt[k][None])[0])
        assert float(fits(wrong[None])[0]) < f_truth - 1.0
        out.append((s.follow(fits, wrong, f_truth - gap, gt[k], -np.inf, grid.is_free, [0.05, 0.05, 0.03]), gt[k]))
    return s, out


def test_a_watched_place_wins_on_summed_evidence_and_loses_on_summed_evidence(lab_map_path):
    """Fitting 0.3 per beam better than the estimate (no more than the margin) on every frame, the watched place
    (carried by odometry, refined on the scan) has summed about 0.9 after 3 frames and wins on the 4th (evidence >=
    1.0), within 5 cm of the truth; fitting 0.3 worse, it is dropped on the 4th frame (evidence <= -1.0)."""
    grid = load_map(lab_map_path)
    s, out = _follow_frames(grid, 0.3)
    assert [w is None for w, _ in out[:3]] == [True, True, True]
    win, truth = out[3]
    assert win is not None and win.frames == 4 and 1.0 <= win.evidence < 1.3 and win.fit > win.estimate_fit
    assert math.dist(win.pose[:2], truth[:2]) < 0.05
    assert "a place the scan search found won over the 4 frames" in win.reason()
    s, out = _follow_frames(grid, -0.3)
    assert all(w is None for w, _ in out)
    assert s.watched == []


def _corridor(frames):
    """The aliased corridor, its field, a fresh search, an estimate far off, and a path of ``frames`` poses 8 cm
    apart along the corridor with its scans."""
    grid = aliased_corridor()
    gt = np.array([[14.3 + 0.08 * k, 1.5, 0.0] for k in range(frames)])
    return (grid, LikelihoodField(grid, range_max_m=LIDAR.range_max_m), PlaceSearch(grid, SearchParams()),
            np.array([30.0, 0.7, 2.5]), gt, scans_along(grid, gt))


def test_the_scan_names_a_place_only_when_it_beats_every_other_by_the_margin():
    """Aliased corridor, the estimate far off: the search's best places are look-alikes 4 m apart fitting within
    0.1 per beam of each other, so none is named (no scan hypothesis) and they are all watched; as the robot
    moves they gather evidence together and none leads the others by the evidence: no switch on the scan alone."""
    grid, lf, s, wrong, gt, scans = _corridor(12)
    fits = lf.fit_function(scans[0], LIDAR.mount_pose)
    poses, f = s.places(fits)
    assert len(f) >= 3 and f[0] - f[2] < 0.1  # three look-alikes at least, within 0.1 per beam
    f_wrong = float(fits(wrong[None])[0])
    assert f_wrong < f[2] - 1.0
    assert s.components(fits, f_wrong, 0.3, np.eye(3), gt[0]) == [] and len(s.watched) >= 3
    for k in range(1, 12):
        fits = lf.fit_function(scans[k], LIDAR.mount_pose)
        wrong_k = wrong + [0.08 * k, 0.0, 0.0]
        assert s.follow(fits, wrong_k, float(fits(wrong_k[None])[0]), gt[k], -np.inf, grid.is_free,
                        [0.05, 0.05, 0.03]) is None
    assert max(w.evidence for w in s.watched) > SearchParams().evidence  # they beat the estimate, but together


def test_a_re_initialization_keeps_the_watched_places_and_their_evidence(lab_map_path):
    """reset() (every (re-)initialization) forgets the suspect run only: the watched place and its summed evidence
    (3 frames at +0.3 a frame, about 0.9) carry on against the new estimate, and the search is due again at once."""
    grid = load_map(lab_map_path)
    s, out = _follow_frames(grid, 0.3, frames=3)
    assert all(w is None for w, _ in out) and len(s.watched) == 1
    ev = s.watched[0].evidence
    assert 0.9 <= ev < 1.0
    assert s.due(True) and not s.due(True)
    s.reset()
    assert len(s.watched) == 1 and s.watched[0].evidence == ev and s.due(True)


def test_the_network_decides_between_watched_look_alikes():
    """Aliased corridor, the estimate far off, the search's look-alikes all watched (as above). With an accepted
    network output on one of them on every frame (the filter's heavy-tailed measurement: ε 0.3, σ 0.5 m, 0.2 rad),
    that place gains, per frame, the log-likelihood ratio of the measurement between it and the estimate, divided by
    the scan's nats per unit fit: by hand log((0.7 N(0) + 0.3 U) / (0.3 U)) / nats, the estimate and the other
    look-alikes lying at the floor 0.3 U. It leads the others by that alone and wins once the lead reaches the
    evidence (1.0 per beam); the same frames without the network never switch (above)."""
    grid, lf, s, wrong, gt, scans = _corridor(40)
    fits = lf.fit_function(scans[0], LIDAR.mount_pose)
    assert s.components(fits, float(fits(wrong[None])[0]), 0.3, np.eye(3), gt[0]) == [] and len(s.watched) >= 3
    chosen = s.watched[1].pose.copy()  # the network's place: a look-alike, carried by the robot's motion
    cov = np.diag([0.5**2, 0.5**2, 0.2**2])
    log_u = -math.log(float(grid.free_mask.sum()) * grid.resolution**2 * 2.0 * math.pi)
    n0 = 1.0 / ((2.0 * math.pi) ** 1.5 * 0.5 * 0.5 * 0.2)
    per_frame_nats = math.log((0.7 * n0 + 0.3 * math.exp(log_u)) / (0.3 * math.exp(log_u)))
    won, shares = None, []
    for k in range(1, 40):
        fits = lf.fit_function(scans[k], LIDAR.mount_pose)
        wrong_k = wrong + [0.08 * k, 0.0, 0.0]
        at = compose(chosen, relative(gt[0], gt[k]))
        won = s.follow(fits, wrong_k, float(fits(wrong_k[None])[0]), gt[k], -np.inf, grid.is_free,
                       [0.05, 0.05, 0.03], network_loglik([(at, cov, 1.0)], 0.3, log_u))
        shares.append(per_frame_nats / fits.nats)
        if won is not None:
            break
    assert won is not None and math.dist(won.pose[:2], at[:2]) < 0.1
    assert won.network == pytest.approx(sum(shares), rel=0.05)  # refined poses sit within a few cm of the mean
    assert won.frames == k and won.network >= SearchParams().evidence > won.network - shares[-1]  # the first frame
    assert "the network's" in won.reason(), (k, shares, won)
