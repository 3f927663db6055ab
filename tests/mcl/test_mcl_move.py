"""Resample-move helpers (hybridloc.mcl.move): the copies of a resampled set evaluated once per parent."""

import numpy as np
from mcl_simhelp import LIDAR, lab_grid, scans, trajectory

from hybridloc.mcl import MCLParams, MonteCarloLocalizer
from hybridloc.mcl.move import log_lik_of_copies
from hybridloc.sensors import Scan

GRID = lab_grid()
GT = trajectory()


def test_copies_are_evaluated_once_per_parent():
    """log_lik_of_copies: the values of the full evaluation bit for bit, from one evaluation per distinct index."""
    lf = MonteCarloLocalizer(GRID, MCLParams(), np.random.default_rng(0), LIDAR).field_for(LIDAR.range_max_m)
    rng = np.random.default_rng(3)
    parents = GT[40] + rng.normal(0, [0.3, 0.3, 0.1], (50, 3))
    idx = np.sort(rng.integers(0, 50, 400))
    e = lf.endpoints(Scan.from_spec(scans(GRID, GT[40:41], LIDAR, rng)[0], LIDAR), LIDAR.mount_pose)
    seen = []

    def target(x):
        seen.append(x.shape[0])
        return lf.log_likelihood_endpoints(x, e)

    got = log_lik_of_copies(parents, idx, target)
    np.testing.assert_array_equal(got, lf.log_likelihood_endpoints(parents[idx], e))
    assert seen == [np.unique(idx).shape[0]] and seen[0] <= 50
    assert np.ptp(got) > 1.0  # the parents differ in fit
    shuffled = rng.permutation(idx)  # unsorted indices work too
    np.testing.assert_array_equal(log_lik_of_copies(parents, shuffled, target),
                                  lf.log_likelihood_endpoints(parents[shuffled], e))
