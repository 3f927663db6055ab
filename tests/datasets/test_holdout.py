"""Fit and hold-out of a relation graph on a simulated two-lap log: the time offset, the solve against
the truth, k-fold hold-out errors (loop closures included), unscorable relations across an odometry gap."""

import numpy as np
import pytest
from relsim import simulate, simulate_smooth

from hybridloc.datasets.holdout import LOOP_CLOSURE_S, error_summary, fit_time_offset, holdout_error, solve_relations
from hybridloc.formats.relations import Relations, relation_error
from hybridloc.geometry import poses_at


@pytest.fixture(scope="module")
def sim():
    return simulate(seed=0)


def test_solve_beats_raw_odometry_and_keeps_the_relations(sim):
    fit = solve_relations(sim.stamps, sim.stamps, sim.odom, sim.relations, time_offset=False)
    assert fit.time_offset_s == 0.0 and fit.graph.num_nodes == sim.key.size
    key_truth = sim.truth[sim.key]
    raw = relation_error(sim.stamps, sim.odom, sim.relations)
    solved = relation_error(sim.stamps[sim.key], fit.poses, sim.relations)
    truth = relation_error(sim.stamps[sim.key], key_truth, sim.relations)
    assert raw.trans_mean_m > 0.3
    assert solved.n == truth.n == len(sim.relations)
    assert solved.trans_mean_m < 1.5 * truth.trans_mean_m + 0.002  # fits the relations about as well as the truth


def test_time_offset_is_recovered():
    sim = simulate_smooth(seed=1)
    # odometry messages at 20 Hz that run 0.12 s behind: odometry stamped t reports the pose of t - 0.12
    t_od = np.arange(sim.stamps[0], sim.stamps[-1], 0.05)
    poses = poses_at(sim.fine_stamps, sim.fine_poses, t_od - 0.12)
    dt, info = fit_time_offset(sim.stamps, t_od, poses, sim.relations, 0.001, 5.0)
    assert dt == pytest.approx(0.12, abs=0.01)
    assert info["nll"] < info["nll_at_0"]


def test_holdout_scores_every_relation_once(sim):
    h = holdout_error(sim.stamps, sim.stamps, sim.odom, sim.relations, folds=3, time_offset=False)
    assert h["n"] == len(sim.relations) and h["unscored"] == 0 and len(h["per_fold_trans_mean_m"]) == 3
    loops = np.abs(sim.relations.t2 - sim.relations.t1) > LOOP_CLOSURE_S
    assert h["loop_closures"]["n"] == loops.sum() > 0
    raw = relation_error(sim.stamps, sim.odom, sim.relations)
    # held out, a relation is predicted from the others and the odometry: far better than odometry alone
    assert h["trans_mean_m"] < 0.3 * raw.trans_mean_m
    assert h["trans_mean_m"] < 0.06 and h["loop_closures"]["trans_mean_m"] < 0.1
    again = holdout_error(sim.stamps, sim.stamps, sim.odom, sim.relations, folds=3, time_offset=False)
    assert again["trans_mean_m"] == h["trans_mean_m"]  # seeded folds: the same figures


def test_relations_that_alone_bridge_an_odometry_gap_are_not_scored(sim):
    # odometry missing between the key scans 40 and 80: only the relations there hold the graph together
    keep = (sim.stamps < sim.stamps[40]) | (sim.stamps > sim.stamps[80])
    h = holdout_error(sim.stamps, sim.stamps[keep], sim.odom[keep], sim.relations, folds=2, time_offset=False)
    assert h["unscored"] >= 1 and h["n"] + h["unscored"] == len(sim.relations)


def test_error_summary():
    s = error_summary([0.1, 0.3, 0.2], np.deg2rad([1.0, 2.0, 3.0]), [False, True, True])
    assert s["n"] == 3 and s["trans_mean_m"] == pytest.approx(0.2) and s["trans_max_m"] == 0.3
    assert s["rot_mean_deg"] == pytest.approx(2.0) and s["loop_closures"]["trans_mean_m"] == pytest.approx(0.25)
    assert error_summary([0.1], [0.0], [False])["loop_closures"] == {"n": 0}


def test_too_few_folds():
    from hybridloc.errors import InputError

    r = Relations(np.zeros(1), np.ones(1), np.zeros((1, 3)))
    with pytest.raises(InputError, match="at least 2 folds"):
        holdout_error(np.arange(3.0), np.arange(3.0), np.zeros((3, 3)), r, folds=1)
