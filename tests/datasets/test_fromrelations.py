"""Ground truth from relations, end to end on a tiny hand-made bag: the sequence and its figures, the
varying-beam case, and the three bad inputs (each a clear error naming the file, nothing written)."""

import numpy as np
import pytest
from relsim import bag_of, simulate

from hybridloc.datasets.fromrelations import build_from_relations, import_relations
from hybridloc.errors import LogFormatError
from hybridloc.formats.relations import Relations, relation_error, write_relations
from hybridloc.formats.rosbag import write_bag


@pytest.fixture(scope="module")
def sim():
    return simulate(seed=3)


@pytest.fixture(scope="module")
def files(sim, tmp_path_factory):
    d = tmp_path_factory.mktemp("rel")
    return write_bag(d / "sim.bag", bag_of(sim)), write_relations(d / "sim.relations", sim.relations)


def test_sequence_with_dense_ground_truth(sim, files, tmp_path):
    bag, rel = files
    seq, rl = import_relations(bag, rel, tmp_path / "seq", folds=2, time_offset=False)
    assert len(seq) == sim.stamps.size and seq.gt is not None and seq.header["version"] == 1
    np.testing.assert_allclose(seq.odom, sim.odom, atol=1e-9)  # raw odometry, as `hybridloc import` writes it
    m = seq.meta
    assert m["graph"]["nodes"] == sim.key.size and m["graph"]["relations_used"] == len(sim.relations)
    assert m["holdout"]["n"] == len(sim.relations) and m["holdout"]["folds"] == 2
    assert m["holdout"]["trans_mean_m"] < 0.2 * m["raw_odometry"]["trans_mean_m"]
    np.testing.assert_array_equal(rl.key_idx, sim.key)
    # the dense ground truth passes through the solved nodes and fits the relations
    np.testing.assert_allclose(np.asarray(seq.gt)[sim.key], rl.key_poses, atol=1e-9)
    assert relation_error(seq.times, seq.gt, sim.relations).trans_mean_m == pytest.approx(
        m["in_sample"]["trans_mean_m"])
    assert m["in_sample"]["trans_mean_m"] < 0.01
    keys, _ = import_relations(bag, rel, tmp_path / "keys", keyframes_only=True, folds=0, time_offset=False)
    assert len(keys) == sim.key.size and keys.meta["holdout"] is None


def test_varying_beams_keep_their_angles(sim, tmp_path):
    b = bag_of(sim, beams=9)
    n = sim.stamps.size
    b.scan_num_beams = np.where(np.arange(n) % 2 == 0, 9, 8)
    b.scan_angle_min = np.where(np.arange(n) % 2 == 0, -1.0, -0.875)
    b.ranges[1::2, 8] = np.nan
    bag = write_bag(tmp_path / "v.bag", b)
    rel = write_relations(tmp_path / "v.relations", sim.relations)
    seq, _ = import_relations(bag, rel, tmp_path / "seq", folds=0, time_offset=False)
    assert seq.header["version"] == 2 and seq.meta["beams_per_scan"] == [8, 9]
    assert seq[1].scan.angle_min == pytest.approx(-0.875) and seq[2].scan.angle_min == pytest.approx(-1.0)


def test_relations_that_match_no_scan(sim, files, tmp_path):
    bag, _ = files
    r = sim.relations
    rel = write_relations(tmp_path / "late.relations", Relations(r.t1 + 5000.0, r.t2 + 5000.0, r.delta))
    with pytest.raises(LogFormatError, match=r"late\.relations \(with .*sim\.bag\): none of the \d+ relations has "
                                             r"both stamps within 1 ms of a scan"):
        import_relations(bag, rel, tmp_path / "out", folds=0)
    assert not (tmp_path / "out").exists()


def test_bag_without_odometry(sim, files, tmp_path):
    _, rel = files
    bag = write_bag(tmp_path / "noodom.bag", bag_of(sim, odom=False))
    with pytest.raises(LogFormatError, match=r"noodom\.bag: no nav_msgs/Odometry topic and no odom -> base_link"):
        import_relations(bag, rel, tmp_path / "out", folds=0)
    assert not (tmp_path / "out").exists()


def test_graph_with_a_part_cut_off(tmp_path):
    sim = simulate(seed=4, loops=False)
    b = bag_of(sim)
    gap = (b.odom_stamps > sim.stamps[150]) & (b.odom_stamps < sim.stamps[200])
    b.odom_stamps, b.odom_poses = b.odom_stamps[~gap], b.odom_poses[~gap]
    r = sim.relations
    across = (r.t1 < sim.stamps[150]) & (r.t2 > sim.stamps[150])
    rel = write_relations(tmp_path / "cut.relations", r.subset(~across))
    bag = write_bag(tmp_path / "gap.bag", b)
    with pytest.raises(LogFormatError, match=r"cut\.relations \(with .*gap\.bag\): the pose graph falls apart into "
                                             r"2 parts: \d+ of \d+ relation stamps are tied to the rest by no "
                                             r"relation and no odometry .*: 100\.000, 100\.800, .*\(38 in all\)"):
        build_from_relations(bag, rel, folds=0)
    with pytest.raises(LogFormatError, match="falls apart"):
        import_relations(bag, rel, tmp_path / "out", folds=0)
    assert not (tmp_path / "out").exists()


def test_not_a_bag(tmp_path, files):
    _, rel = files
    log = tmp_path / "x.log"
    log.write_text("FLASER 1 1.0 0 0 0 0 0 0 1.0 h 1.0\n")
    with pytest.raises(LogFormatError, match=r"x\.log: not a ROS bag"):
        build_from_relations(log, rel)


def test_gtsam_solver_without_gtsam_is_a_clear_error(files, monkeypatch):
    import sys

    from hybridloc.errors import ConfigError

    monkeypatch.setitem(sys.modules, "gtsam", None)  # as if the optional package were not installed
    with pytest.raises(ConfigError, match=r"needs the optional gtsam package: pip install 'hybridloc\[gtsam\]'"):
        build_from_relations(*files, solver="gtsam")
