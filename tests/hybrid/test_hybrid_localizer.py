"""HybridLocalizer.step / update without a trained network: tracking, hostile inputs, seeding,
resample-move, and injection from network outputs given to update()."""

import math
import re

import numpy as np
import pytest
from hybridhelp import LIDAR, aliased_corridor, localizer, path, pred, scans_along

from hybridloc.errors import InputError
from hybridloc.grid import OccupancyGrid, load_map
from hybridloc.hybrid import (
    HybridLocalizer,
    HybridParams,
    InitParams,
    InjectionParams,
    MoveParams,
    NetworkOutput,
    SwitchParams,
)
from hybridloc.mcl import ClusterParams, LikelihoodFieldParams, MCLParams, MotionParams, ScanOdometryParams, mahalanobis


def test_tracking_without_network_and_hostile_inputs(lab_map_path):
    grid = load_map(lab_map_path)
    gt = path()
    scans = scans_along(grid, gt)
    loc = localizer(grid)
    e = loc.step(None, scans[0], gt[0])
    assert e.status == "uninitialized" and np.all(np.isfinite(e.pose)) and "no network" in e.reason
    loc.initialize(gt[0], np.diag([0.01, 0.01, 0.005]))
    errs = []
    for k in range(1, len(gt)):
        e = loc.step(None, scans[k], gt[k])  # perfect odometry in the map frame
        errs.append(np.hypot(*(e.pose[:2] - gt[k, :2])))
        assert np.all(np.isfinite(e.pose)) and np.all(np.isfinite(e.cov))
    assert np.mean(errs) < 0.08 and e.status == "tracking"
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
    gt = path(20)
    scans = scans_along(grid, gt)
    out = []
    for _ in range(2):
        loc = localizer(grid)
        loc.initialize(gt[0], np.diag([0.05, 0.05, 0.01]))
        out.append(np.array([loc.step(None, s, g).pose for s, g in zip(scans, gt)]))
    np.testing.assert_array_equal(out[0], out[1])


def test_resample_move_after_initialization_and_after_a_jump(lab_map_path):
    """Initialized 0.3 m off the truth with a cloud too tight to contain it, the localizer with
    resample-move steps is within 5 cm after 10 frames; with move.steps=0 it is still > 10 cm off.
    A jump of the estimate (here: a teleport of the cloud) restarts the moves."""
    grid = load_map(lab_map_path)
    gt = path(40)
    scans = scans_along(grid, gt)
    errs = {}
    # scan odometry off: its second and third candidates also move shares of the cloud 0.2 m and more, which
    # finds the truth here by themselves (0.007 m after 10 frames without resample-move); this is resample-move's test
    # and the estimate's refinement off: from the cloud 0.13 m off it reports the truth (0.008 m) either way
    no_so = MCLParams(n_particles=1000, scan_odometry=ScanOdometryParams(enabled=False),
                      cluster=ClusterParams(refine=False))
    for steps in (0, 40):
        loc = localizer(grid, mcl=no_so, move=MoveParams(steps=steps))
        loc.initialize(gt[0] + np.array([0.3, -0.2, 0.05]), np.diag([0.02**2, 0.02**2, 0.01**2]))
        for k in range(1, 11):
            e = loc.step(None, scans[k], gt[k])
        errs[steps] = float(np.hypot(*(e.pose[:2] - gt[10, :2])))
        assert ("move_ms" in e.timings_ms) == (steps > 0)
    assert errs[40] < 0.05 and errs[0] > 0.1, errs  # measured 0.019 vs 0.134 m
    loc = localizer(grid, move=MoveParams(steps=3))
    loc.initialize(gt[0], np.diag([0.02**2, 0.02**2, 0.01**2]))
    for k in range(1, 6):
        e = loc.step(None, scans[k], gt[k])
    assert "move_ms" not in e.timings_ms  # the three steps after the initialization are used up
    loc.mcl.init_gaussian(gt[6] + np.array([1.0, 0.0, 0.0]), np.diag([0.02**2, 0.02**2, 0.01**2]))
    e = loc.step(None, scans[6], gt[6])
    assert "move_ms" in e.timings_ms  # the estimate jumped by 1 m: moves again


def _corridor_with_alcoves():
    """A 14 x 2 m corridor at 0.05 m with alcoves every 3 m along its north wall, and one extra alcove
    at x = 1 m: poses 3 m apart see nearly the same scan, and near the west end the extra alcove
    makes the true pose fit better than its look-alike."""
    res = 0.05
    d = np.full((int(3.0 / res), int(14.0 / res)), 100, np.int16)
    d[int(0.1 / res):int(2.0 / res), int(0.1 / res):int(13.9 / res)] = 0
    for x0 in (1.0, 3.5, 6.5, 9.5, 12.5):
        d[int(2.0 / res):int(2.6 / res), int(x0 / res):int((x0 + 0.6) / res)] = 0
    return OccupancyGrid(d, res, (0.0, 0.0, 0.0))


def test_broad_network_pose_metres_away_is_injected_even_when_mahalanobis_agrees():
    """The estimate is parked on a look-alike 3 m east of the truth. The network pose lies at the truth
    with u_p = 2 m2, so its Mahalanobis distance (about 1.5) "agrees" with the estimate. Injecting
    particles from it anyway (``injection.agree_dist_m`` = 1 m) lets the filter find the truth in most
    seeds; with the old rule (agreeing = no injection, ``agree_dist_m`` = inf) it mostly stays on
    look-alikes."""
    grid = _corridor_with_alcoves()
    gt = np.array([[2.0 + 0.02 * k, 1.0, 0.0] for k in range(100)])
    scans = scans_along(grid, gt)
    outputs = [NetworkOutput(pred(g, u_p=2.0, u_q=0.05), True) for g in gt]
    # the scan model as when the rule was measured (the book's uniform term z_rand / range_max, 60 independent
    # beams, Gaussian motion noise, wheel odometry alone): a deep floor separates the look-alike from the truth by
    # the one extra alcove
    mcl = MCLParams(n_particles=1000, motion=MotionParams(outlier_fraction=0.0),
                    likelihood=LikelihoodFieldParams(random_term="range", max_beams=60, correlation_length_m=0.0),
                    scan_odometry=ScanOdometryParams(enabled=False))
    found = {}
    for dist in (1.0, math.inf):
        found[dist] = 0
        for seed in range(1, 7):
            hp = HybridParams(injection=InjectionParams(agree_dist_m=dist))
            loc = HybridLocalizer(grid, None, None, LIDAR, mcl, hp, np.random.default_rng(seed))
            loc.initialize(gt[0] + np.array([3.0, 0.0, 0.0]), np.diag([0.05**2, 0.05**2, 0.02**2]))
            e0 = loc.mcl.estimate()
            assert mahalanobis(gt[0], np.diag([0.5, 0.5, 0.05]) * 4.0, e0.pose, e0.cov) < 4.0
            for k in range(len(gt)):
                e = loc.update(scans[k], gt[k], outputs[k])
            found[dist] += int(np.hypot(*(e.pose[:2] - gt[-1, :2])) < 0.1)
    assert found[1.0] >= 5 and found[math.inf] <= 2, found  # measured 5 of 6 vs 2 of 6


def test_update_initializes_from_an_accepted_output_and_flags_bad_ones(lab_map_path):
    grid = load_map(lab_map_path)
    gt = path(3)
    scans = scans_along(grid, gt)
    loc = localizer(grid)
    e = loc.update(scans[0], gt[0], NetworkOutput(pred(gt[0]), False))
    assert e.status == "uninitialized" and e.reason == "waiting for an accepted network pose"
    e = loc.update(scans[0], gt[0], NetworkOutput(pred([np.nan, 0, 0]), True))
    assert "bad_network_output" in e.flags and e.status == "uninitialized" and np.all(np.isfinite(e.pose))
    e = loc.update(scans[1], gt[1], NetworkOutput(pred(gt[1]), True))
    # 2000 particles spread, resampled to n_particles
    assert e.reason.startswith("init: first accepted network pose") and e.n_particles == 1000
    assert loc.events[0]["step"] == 3 and e.network_accepted and e.u_p == pytest.approx(0.08)


def test_cold_start_is_verified_by_the_scan(lab_map_path):
    """An accepted network pose initializes only where the scan confirms it. A confident pose that the scan
    contradicts (heading flipped: the walls are behind the robot) is passed over; the next confirmed output
    starts the filter, and after ``init.uniform_after`` scans without one the start is global."""
    grid = load_map(lab_map_path)
    gt = path(6)
    scans = scans_along(grid, gt)
    good = localizer(grid)
    e = good.update(scans[0], gt[0], NetworkOutput(pred(gt[0]), True))
    assert "(verified: a refined hypothesis fits the scan at" in e.reason and "network_start_rejected" not in e.flags
    assert math.dist(e.pose[:2], gt[0][:2]) < 0.2
    flipped = [g + np.array([0.0, 0.0, math.pi]) for g in gt]
    bad = localizer(grid, init=InitParams(uniform_after=3))
    e = bad.update(scans[0], gt[0], NetworkOutput(pred(flipped[0]), True))
    assert e.status == "uninitialized" and "network_start_rejected" in e.flags and not bad.events
    m = re.search(r"best refined fit (-?[0-9.]+) < lost level (-?[0-9.]+) per beam", e.reason)
    lf = bad.mcl.field_for(LIDAR.range_max_m)
    assert m and float(m[1]) < float(m[2]) == pytest.approx(lf.fit_level(bad.mcl_params.lost.fit_fraction), abs=0.01)
    # the truth's own fit is far above the level the flipped hypothesis missed
    assert lf.fit_function(scans[0], LIDAR.mount_pose)(gt[:1])[0] > float(m[2]) + 1.0
    # the next output, right this time, starts the filter there
    e = bad.update(scans[1], gt[1], NetworkOutput(pred(gt[1]), True))
    assert "(verified:" in e.reason and math.dist(e.pose[:2], gt[1][:2]) < 0.2
    # never confirmed: uniform after 3 scans (two rejected outputs and a scan with none accepted)
    lost = localizer(grid, init=InitParams(uniform_after=3))
    for k, out in enumerate([NetworkOutput(pred(flipped[0]), True), NetworkOutput(pred(flipped[1]), True), None]):
        e = lost.update(scans[k], gt[k], out)
        assert (e.status == "uninitialized") == (k < 2)
    assert e.reason == "init: uniform over free space (no confirmed network output in 3 scans, 2 accepted but " \
                       "not confirmed by the scan)" and lost.events[0]["pose"] is None
    # init.verify off: the same output initializes as before, at the flipped pose (switch.half_turns off) ...
    blind = localizer(grid, init=InitParams(verify=False))
    e = blind.update(scans[0], gt[0], NetworkOutput(pred(flipped[0]), True))
    assert e.reason == "init: first accepted network pose (u_p=0.08 m2)" and abs(abs(e.pose[2]) - math.pi) < 0.3
    # ... and with half_turns the same step's switch check turns the flipped start round onto the truth
    turning = localizer(grid, init=InitParams(verify=False), switch=SwitchParams(half_turns=True))
    e = turning.update(scans[0], gt[0], NetworkOutput(pred(flipped[0]), True))
    assert [ev["reason"].split(";")[0] for ev in turning.events] == ["init: first accepted network pose (u_p=0.08 m2)",
                                                                     "reinit: scan fit"]
    assert "a mode turned by half a turn" in e.reason and math.dist(e.pose[:2], gt[0][:2]) < 0.2
    assert abs(math.remainder(e.pose[2] - gt[0][2], 2 * math.pi)) < 0.1


def test_no_accepted_output_starts_uniform_after_init_uniform_after_scans(lab_map_path):
    grid = load_map(lab_map_path)
    gt = path(30)
    scans = scans_along(grid, gt)
    loc, patient = localizer(grid, init=InitParams(uniform_after=5)), localizer(grid, init=InitParams(uniform_after=0))
    for k in range(30):
        out = NetworkOutput(pred(gt[k], u_p=50.0), False)  # never accepted
        e, w = loc.update(scans[k], gt[k], out), patient.update(scans[k], gt[k], out)
        assert (e.status == "uninitialized") == (k < 4)
        assert w.status == "uninitialized"
    assert loc.events[0]["step"] == 5
    assert loc.events[0]["reason"] == "init: uniform over free space (no confirmed network output in 5 scans)"
    assert not loc.mcl.anneal.active and loc.mcl.params.anneal_ess_fraction > 0  # whole scans (docs/hybrid_params.md)
    # a frame without a scan does not count as a scan waited for
    late = localizer(grid, init=InitParams(uniform_after=2))
    assert late.update(None, gt[0], None).status == "uninitialized"
    assert late.update(scans[1], gt[1], None).status == "uninitialized"
    assert late.update(scans[2], gt[2], None).status != "uninitialized"
    assert late.events[0]["reason"].endswith("(no confirmed network output in 2 scans)")


def _two_modes(pose, far, u_p=0.08, u_q=0.01):
    """A mixture output: mode 0 at ``pose`` (weight 0.8, accepted), mode 1 at ``far`` (weight 0.2, rejected)."""
    from hybridloc.net.prediction import ModePrediction, Prediction

    def mode(p, w):
        return ModePrediction(np.asarray(p, float), u_p, u_q, u_p / 2, u_p / 2, u_q / 2, u_q / 2, u_q, w)

    return NetworkOutput(Prediction.from_modes((mode(pose, 0.8), mode(far, 0.2)), 0), True, (0,))


def test_the_network_takes_the_robot_off_a_look_alike_the_scan_cannot_tell_apart():
    """The estimate starts on a look-alike 4 m from the truth in a corridor that repeats every 4 m; a mixture
    network (K = 2), accepted on every frame, puts its accepted mode at the truth. With
    ``switch.network_confirmations`` = 3 the three disagreeing outputs (frames 0-2) make the estimate suspect,
    the truth becomes a network hypothesis on frame 2 and wins on frame 5 after three more agreeing outputs, in
    every seed. With 0 (only a hypothesis that beats the estimate on the scan wins), and with the same outputs
    from a one-pose network (which may not decide between look-alikes), no switch happens: the estimate is
    still 4 m off at frame 5 in every seed (with 0, the mixture proposal and the network measurement found the
    truth later in three of the four seeds, at frames 6, 10 and 13, and not within 20 frames in the fourth:
    measured with the one-pose outputs). With ``switch.half_turns`` the same: the corridor looks alike turned by half a
    turn, so the turned candidates, which the scan does not prefer by a nat, leave the network's heading standing."""
    grid = aliased_corridor()
    gt = np.array([[15.0 + 0.05 * k, 1.5, 0.0] for k in range(8)])
    scans = scans_along(grid, gt)
    far = np.array([30.0, 1.5, 0.0])
    for nc, mixture, half_turns in ((3, True, False), (3, True, True), (0, True, False), (3, False, False)):
        for seed in range(4):
            hp = HybridParams(switch=SwitchParams(network_confirmations=nc, half_turns=half_turns))
            loc = HybridLocalizer(grid, None, None, LIDAR, MCLParams(n_particles=1000), hp, np.random.default_rng(seed))
            loc.initialize(gt[0] + np.array([4.0, 0.0, 0.0]), np.diag([0.05**2, 0.05**2, 0.02**2]))
            err = []
            for k in range(6):
                out = _two_modes(gt[k], far) if mixture else NetworkOutput(pred(gt[k]), True)
                e = loc.update(scans[k], gt[k], out)
                err.append(float(np.hypot(*(e.pose[:2] - gt[k, :2]))))
            switched = [ev for ev in loc.events[1:] if "look-alike place" in ev["reason"]]
            if nc and mixture:
                assert len(switched) == 1 and switched[0]["step"] == 6, (seed, loc.events)
                assert min(err[:5]) > 3.9 and err[5] < 0.1, (seed, err)
            else:
                assert not switched and min(err) > 3.9, (nc, mixture, seed, err)
