"""Status 'lost' needs cluster.lost_after consecutive filter steps with a fit below cluster.lost_fit."""

import math

import numpy as np

from hybridloc.grid import load_map
from hybridloc.mcl import ClusterParams, MCLParams, MonteCarloLocalizer
from hybridloc.sensors import LidarSpec, Scan

LIDAR = LidarSpec(num_beams=90, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 90, range_max_m=10.0)


def test_lost_after_consecutive_low_fits(lab_map_path):
    grid = load_map(lab_map_path)
    pose = np.array([1.0, 1.0, 0.0])
    good = Scan.from_spec(grid.raycast_poses(pose, LIDAR.angles, 10.0)[0].astype(np.float32), LIDAR)
    bad = Scan.from_spec(np.full(90, 9.5, np.float32), LIDAR)  # endpoints far from any wall: fit near the floor
    mcl = MonteCarloLocalizer(grid, MCLParams(n_particles=300, cluster=ClusterParams(lost_after=3)),
                              np.random.default_rng(0), lidar=LIDAR)
    mcl.init_gaussian(pose, np.diag([1e-4, 1e-4, 1e-5]))
    odom = np.zeros(3)
    statuses, fits = [], []
    for scan in (good, bad, bad, bad):
        odom = odom + np.array([0.06, 0.0, 0.0])  # past update_min_d: every call is a filter step
        e = mcl.update(odom, scan)
        statuses.append(e.status)
        fits.append(e.fit)
    lost_fit = ClusterParams().lost_fit
    assert fits[0] > lost_fit and all(f < lost_fit for f in fits[1:])  # the premise: three low fits in a row
    assert statuses[:3] == ["tracking", "tracking", "tracking"]  # one or two cluttered scans: not lost yet
    assert statuses[3] == "lost"
