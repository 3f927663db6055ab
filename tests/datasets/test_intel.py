"""The Intel join on the vendored sample (and, marked slow, the full data): key frames, dense ground truth,
the sequence it imports into, and its relation error."""

import math
from pathlib import Path

import numpy as np
import pytest

from hybridloc.datasets.groundtruth import keyframe_holdout_error
from hybridloc.datasets.intel import build_intel, import_intel, intel_frames
from hybridloc.errors import LogFormatError
from hybridloc.formats.carmen import read_carmen
from hybridloc.formats.relations import read_relations, relation_error

FULL = Path(__file__).resolve().parents[3] / "shared" / "data" / "intel"  # ../shared beside the repo


@pytest.fixture(scope="module")
def sample_log(intel_sample):
    """The sample joined once for the module (tests must not modify it)."""
    return build_intel(intel_sample / "intel_sample.bag", intel_sample / "intel_sample.gfs.log")


def test_build_intel_on_the_real_sample(intel_sample, sample_log):
    rl = sample_log
    assert rl.stamps.shape == (635,) and rl.key_idx.shape == (30,)
    assert rl.key_idx[:3].tolist() == [168, 180, 187]
    # key scans keep their corrected pose exactly, and their ranges are those of the log
    np.testing.assert_allclose(rl.gt[rl.key_idx], rl.key_poses, atol=1e-9)
    arr = read_carmen(intel_sample / "intel_sample.gfs.log").laser_arrays()
    np.testing.assert_allclose(np.sort(arr["laser_poses"][:, 0]), np.sort(rl.key_poses[:, 0]))
    assert rl.lidar.angle_increment_rad == pytest.approx(math.pi / 180)
    assert rl.meta["bag_angle_increment_rad"] == pytest.approx(math.pi / 179, rel=1e-6)
    h = keyframe_holdout_error(rl.key_idx, rl.key_poses, rl.odom, rl.stamps)
    assert h["n"] == 14 and 0.0 < h["trans_mean_m"] < 0.1
    assert rl.gt_inside.sum() == 632 - 168 + 1 and rl.meta["odom_messages_dropped_out_of_order"] == 0


def test_intel_frames_dense_or_key_frames_only(sample_log):
    rl = sample_log
    dense = intel_frames(rl)
    np.testing.assert_array_equal(dense.times, rl.stamps)
    np.testing.assert_array_equal(dense.gt, rl.gt)
    np.testing.assert_array_equal(dense.odom, rl.odom)
    assert dense.meta["keyframes_only"] is False and dense.meta["num_key_frames"] == 30
    keys = intel_frames(rl, keyframes_only=True)
    np.testing.assert_array_equal(keys.times, rl.stamps[rl.key_idx])
    np.testing.assert_array_equal(keys.ranges, rl.ranges[rl.key_idx])
    np.testing.assert_array_equal(keys.gt, rl.key_poses)
    assert keys.meta["keyframes_only"] is True and keys.lidar == rl.lidar


def test_import_intel_writes_the_joined_sequence(intel_sample, sample_log, tmp_path):
    seq = import_intel(intel_sample / "intel_sample.bag", intel_sample / "intel_sample.gfs.log", tmp_path / "k",
                       keyframes_only=True, angle_increment_rad=0.0175)
    assert len(seq) == 30 and seq.lidar.angle_increment_rad == 0.0175
    np.testing.assert_array_equal(seq.gt, sample_log.key_poses)
    np.testing.assert_array_equal(seq.times, sample_log.stamps[sample_log.key_idx])
    assert seq.meta["bag"] == str(intel_sample / "intel_sample.bag") and seq.meta["keyframes_only"] is True
    with pytest.raises(LogFormatError, match="nope.bag: log or bag not found"):
        import_intel(tmp_path / "nope.bag", intel_sample / "intel_sample.gfs.log", tmp_path / "x")


def test_build_intel_refuses_a_log_of_other_scans(intel_sample, tmp_path):
    short = tmp_path / "short.log"
    short.write_text("FLASER 3 1 2 3 0.1 0.2 0.3 0.1 0.2 0.3 101.0 host 1.0\n")
    with pytest.raises(LogFormatError, match="short.log: FLASER has 3 beams, the bag's scans 180"):
        build_intel(intel_sample / "intel_sample.bag", short)
    none = tmp_path / "none.log"
    none.write_text("ODOM 1.5 -2 0.25 0.3 0.1 0 100.5 host 0.5\n")
    with pytest.raises(LogFormatError, match="none.log: no FLASER lines"):
        build_intel(intel_sample / "intel_sample.bag", none)


def test_real_sample_dense_ground_truth_scores_centimetres(intel_sample):
    """Dense ground truth on the real sample: all 52 relations found, error of a few cm (not 0, not metres)."""
    rl = build_intel(intel_sample / "intel_sample.bag", intel_sample / "intel_sample.gfs.log")
    rel = read_relations(intel_sample / "intel_sample.relations")
    dense = relation_error(rl.stamps, rl.gt, rel, tolerance_s=0.001)
    raw = relation_error(rl.stamps, rl.odom, rel, tolerance_s=0.001)
    assert dense.n == 52
    assert 0.005 < dense.trans_mean_m < 0.06
    # over these first two minutes raw odometry has not drifted much in position yet, but in heading
    assert dense.rot_mean_deg < raw.rot_mean_deg


@pytest.mark.slow
@pytest.mark.skipif(not FULL.is_dir(), reason="full Intel data not present")
def test_full_intel_facts(tmp_path):
    """The README's measured facts: corrected 0.036 m / 0.56 deg and raw odometry 3.25 m / 17.8 deg on the
    97 relations between corrected scans; raw odometry 7.38 m on all 2,984."""
    rl = build_intel(FULL / "intel.sort.bag", FULL / "intel.gfs.log")
    rel = read_relations(FULL / "intel.relations")
    keys = relation_error(rl.stamps[rl.key_idx], rl.key_poses, rel, tolerance_s=0.001)
    raw = relation_error(rl.stamps[rl.key_idx], rl.odom[rl.key_idx], rel, tolerance_s=0.001)
    allraw = relation_error(rl.stamps, rl.odom, rel, tolerance_s=0.001)
    assert keys.n == raw.n == 97 and allraw.n == 2984
    assert keys.trans_mean_m == pytest.approx(0.036, abs=0.0005) and keys.rot_mean_deg == pytest.approx(0.56, abs=0.01)
    assert raw.trans_mean_m == pytest.approx(3.25, abs=0.005) and raw.rot_mean_deg == pytest.approx(17.8, abs=0.05)
    assert allraw.trans_mean_m == pytest.approx(7.38, abs=0.005)
