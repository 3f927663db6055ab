"""Real-data joins on hand-sized arrays: scan matching, odometry cleaning, dense ground truth, hold-out error."""

import math

import numpy as np
import pytest

from hybridloc.datasets.groundtruth import (
    clean_odometry,
    dense_ground_truth,
    keyframe_holdout_error,
    match_scans,
)
from hybridloc.errors import InputError, LogFormatError
from hybridloc.geometry import compose


def test_match_scans(rng):
    raw = np.round(rng.uniform(0.1, 10, (20, 5)), 2).astype(np.float32)
    raw[3, 1] = 81.83
    key = raw[[3, 7, 15]].astype(np.float64) + 0.001  # rounding to 0.01 m absorbs this
    key[0, 1] = np.inf  # "no return" codes compare equal
    np.testing.assert_array_equal(match_scans(key, raw), [3, 7, 15])
    with pytest.raises(LogFormatError, match=r"1 key scan\(s\) match no raw scan \(first: \[1\]\)"):
        match_scans(np.stack([raw[3], raw[3] + 1]), raw)
    dup = np.vstack([raw, raw[7:8]])
    with pytest.raises(LogFormatError, match=r"1 match several \(first: \[0\]\)"):
        match_scans(raw[7:8], dup)
    with pytest.raises(InputError, match="same B"):
        match_scans(raw[:2, :4], raw)


def test_clean_odometry_drops_out_of_order_messages():
    # straight drive at 0.03 m per message; message 5 carries the pose of message 0 (stamped late)
    x = 0.03 * np.arange(12)
    x[5] = 0.0
    poses = np.column_stack([x, np.zeros(12), np.zeros(12)])
    t, p = clean_odometry(np.arange(12.0), poses, spike_m=0.1)
    assert t.tolist() == [0, 1, 2, 3, 4, 6, 7, 8, 9, 10, 11]
    np.testing.assert_array_equal(p[:, 0], np.delete(x, 5))
    # a 0.03 m wiggle is below the threshold and stays
    poses[5, 0] = 0.03 * 5 - 0.03
    assert clean_odometry(np.arange(12.0), poses, spike_m=0.1)[0].shape == (12,)


def test_dense_ground_truth_undoes_a_scale_error():
    # The robot drives straight along x at 1 m per scan; odometry under-reads by 10 %. Key frames
    # at scans 0 and 10 are exact. The correction 1 m is distributed by distance: exact everywhere.
    n = 16
    truth = np.column_stack([np.arange(n, dtype=float), np.zeros(n), np.zeros(n)])
    odom = truth * [0.9, 1, 1]
    gt, inside = dense_ground_truth([0, 10], truth[[0, 10]], odom)
    np.testing.assert_allclose(gt[:11], truth[:11], atol=1e-12)
    assert inside[:11].all() and not inside[11:].any()
    # after the last key frame: odometry from it (0.9 m per scan)
    np.testing.assert_allclose(gt[11:, 0], 10 + 0.9 * np.arange(1, 6))


def test_dense_ground_truth_hits_key_frames_and_distributes_a_heading_correction():
    # odometry turns by 0.1 rad in place at scan 0..2 then drives; key frames say the true turn was 0.2.
    odom = np.array([[0, 0, 0], [0, 0, 0.05], [0, 0, 0.1], [1, 0, 0.1]], float)
    odom[3] = compose(odom[2], [1.0, 0, 0])
    keys = np.array([[0.0, 0.0, 0.0], [math.cos(0.2), math.sin(0.2), 0.2]])
    gt, _ = dense_ground_truth([0, 3], keys, odom, rot_weight_m_per_rad=1.0)
    np.testing.assert_allclose(gt[0], keys[0], atol=1e-12)
    np.testing.assert_allclose(gt[3], keys[1], atol=1e-12)
    # motion parameter s: 0, 0.05, 0.1, 1.1 (1 m + 0.1 rad); gt heading in between is
    # odometry heading + s/1.1 of the 0.1 rad correction (D's rotation)
    np.testing.assert_allclose(gt[1, 2], 0.05 + 0.1 * 0.05 / 1.1, atol=1e-12)
    np.testing.assert_allclose(gt[2, 2], 0.1 + 0.1 * 0.1 / 1.1, atol=1e-12)
    with pytest.raises(InputError, match="strictly increasing"):
        dense_ground_truth([3, 0], keys, odom)


def test_dense_ground_truth_without_motion_uses_time():
    # the robot stands still (odometry constant) while the key frames move it 1 m: the time fraction
    odom = np.zeros((3, 3))
    keys = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    gt, _ = dense_ground_truth([0, 2], keys, odom, stamps=[0.0, 3.0, 4.0])
    np.testing.assert_allclose(gt[:, 0], [0.0, 0.75, 1.0], atol=1e-12)
    gt, _ = dense_ground_truth([0, 2], keys, odom)  # no stamps: held at A until the key frame
    np.testing.assert_allclose(gt[:, 0], [0.0, 0.0, 1.0], atol=1e-12)


def test_keyframe_holdout_error_hand_value():
    # straight along x at 1 m per scan; odometry exact except a 0.1 m sideways bump at scan 2.
    # Key frames (exact) at scans 0, 2, 4; holding out the one at scan 2 leaves gt_2 = odometry's
    # (2, 0.1): 0.1 m off, no rotation error.
    truth = np.column_stack([np.arange(5.0), np.zeros(5), np.zeros(5)])
    odom = truth.copy()
    odom[2, 1] = 0.1
    h = keyframe_holdout_error([0, 2, 4], truth[[0, 2, 4]], odom, every=2)
    assert h["n"] == 1
    assert h["trans_mean_m"] == pytest.approx(0.1, abs=1e-12) and h["trans_max_m"] == pytest.approx(0.1, abs=1e-12)
    assert h["rot_mean_deg"] == pytest.approx(0.0, abs=1e-12) and h["rot_max_deg"] == pytest.approx(0.0, abs=1e-12)
