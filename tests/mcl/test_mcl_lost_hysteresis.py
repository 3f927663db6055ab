"""The one lost detector: fit hysteresis, re-judging a step, network disagreement; MCL status 'lost'."""

import math

import numpy as np
import pytest

from hybridloc.grid import load_map
from hybridloc.mcl import LostDetector, LostParams, MCLParams, MonteCarloLocalizer, mahalanobis
from hybridloc.sensors import LidarSpec, Scan

LIDAR = LidarSpec(num_beams=90, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 90, range_max_m=10.0)


def test_lost_after_consecutive_low_fits(lab_map_path):
    grid = load_map(lab_map_path)
    pose = np.array([1.0, 1.0, 0.0])
    good = Scan.from_spec(grid.raycast_poses(pose, LIDAR.angles, 10.0)[0].astype(np.float32), LIDAR)
    bad = Scan.from_spec(np.full(90, 9.5, np.float32), LIDAR)  # endpoints far from any wall: fit near the floor
    mcl = MonteCarloLocalizer(grid, MCLParams(n_particles=300, lost=LostParams(fit_after=3)),
                              np.random.default_rng(0), lidar=LIDAR)
    mcl.init_gaussian(pose, np.diag([1e-4, 1e-4, 1e-5]))
    odom = np.zeros(3)
    statuses, fits = [], []
    for scan in (good, bad, bad, bad):
        odom = odom + np.array([0.06, 0.0, 0.0])  # past update_min_d: every call is a filter step
        e = mcl.update(odom, scan)
        statuses.append(e.status)
        fits.append(e.fit)
    th = mcl.field_for(10.0).fit_level(LostParams().fit_fraction)
    assert fits[0] > th and all(f < th for f in fits[1:])  # the premise: three low fits in a row
    assert statuses[:3] == ["tracking", "tracking", "tracking"]  # one or two cluttered scans: not lost yet
    assert statuses[3] == "lost" and mcl.lost.low_fit_steps == 3
    mcl.init_gaussian(pose, np.diag([1e-4, 1e-4, 1e-5]))
    assert mcl.lost.low_fit_steps == 0 and not mcl.lost.suspect  # a (re-)initialization forgets the evidence


def test_detector_counts_rejudges_and_disagreements():
    d = LostDetector(LostParams(fit_after=2, disagree_mahalanobis=4.0, disagree_after=2))
    d.observe_fit(-3.0, -2.0)
    assert d.low_fit_steps == 1 and not d.low_fit
    d.observe_fit(-1.0, -2.0, same_step=True)  # a second estimate within the step re-judges it: not low after all
    assert d.low_fit_steps == 0
    d.observe_fit(-3.0, -2.0, same_step=True)  # ... and back
    assert d.low_fit_steps == 1
    d.observe_fit(-2.5, -2.0)
    assert d.low_fit and d.suspect
    d.observe_fit(float("nan"), -2.0)  # an undefined fit counts as low
    assert d.low_fit_steps == 3
    d.observe_fit(-2.0, -2.0)  # at the threshold is not low
    assert d.low_fit_steps == 0 and not d.suspect
    d.observe_network(5.0)
    assert not d.disagreeing
    d.observe_network(4.5)
    assert d.disagreeing and d.suspect
    d.observe_network(3.9)  # one agreeing pose resets the count
    assert d.disagreements == 0
    with pytest.raises(Exception, match="fit_after"):
        LostParams(fit_after=0)


def test_mahalanobis_hand_value():
    # d = (1, 0, pi/2 - (-pi/2) wrapped = pi); S = diag(0.5 + 0.5 + 1e-4, 1 + 1e-4, 0.1 + 1e-4)
    got = mahalanobis(np.array([1.0, 0.0, math.pi / 2]), np.diag([0.5, 1.0, 0.05]), np.array([0.0, 0.0, -math.pi / 2]),
                      np.diag([0.5, 0.0, 0.05]))
    assert got == pytest.approx(math.sqrt(1 / 1.0001 + math.pi**2 / 0.1001), rel=1e-12)


def test_fit_threshold_follows_the_sensor_and_the_model():
    from hybridloc.grid import OccupancyGrid
    from hybridloc.mcl import LikelihoodField, LikelihoodFieldParams

    grid = OccupancyGrid(np.zeros((10, 10), np.int16), 0.1, (0.0, 0.0, 0.0))
    p = LikelihoodFieldParams(z_hit=0.95, z_rand=0.05, sigma_hit_m=0.2, random_term="range")
    for rmax in (12.0, 80.0):
        lf = LikelihoodField(grid, p, rmax)
        floor = math.log(0.05 / rmax)
        peak = math.log(0.95 / (0.2 * math.sqrt(2 * math.pi)) + 0.05 / rmax)
        assert lf.peak_log_lik == pytest.approx(peak, rel=1e-12)
        assert lf.fit_level(0.57) == pytest.approx(floor + 0.57 * (peak - floor), rel=1e-6)
    assert LikelihoodField(grid, p, 12.0).fit_level(0.55) == pytest.approx(-2.11, abs=0.01)
    assert LikelihoodField(grid, p, 80.0).fit_level(0.55) == pytest.approx(-2.97, abs=0.01)
    # the default uniform term spans 2 x max_distance: one threshold for every sensor
    d = LikelihoodFieldParams(z_hit=0.95, z_rand=0.05, sigma_hit_m=0.2, max_distance_m=2.0)
    assert LikelihoodField(grid, d, 12.0).fit_level(0.55) == LikelihoodField(grid, d, 80.0).fit_level(0.55)
    assert LikelihoodField(grid, d, 12.0).off_map_log_lik == pytest.approx(math.log(0.05 / 4.0), rel=1e-6)
