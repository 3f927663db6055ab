"""Relations reader and the Kümmerle relation metric (hand-computed cases, the real Intel sample)."""

import math

import numpy as np
import pytest

from hybridloc.errors import InputError, LogFormatError
from hybridloc.formats.relations import (
    Relations,
    lookup_poses,
    read_relations,
    relation_error,
    write_relations,
)
from hybridloc.geometry import relative


def test_reads_the_real_intel_sample(intel_sample):
    rel = read_relations(intel_sample / "intel_sample.relations")
    assert len(rel) == 52
    # first line: 976052905.167303 976052911.885496 -0.056990 -0.128430 0 0 0 -1.682210
    assert rel.t1[0] == pytest.approx(976052905.167303) and rel.t2[0] == pytest.approx(976052911.885496)
    np.testing.assert_allclose(rel.delta[0], [-0.056990, -0.128430, -1.682210])


@pytest.mark.parametrize(
    "text, msg",
    [
        ("1 2 0.1 0 0 0 0 0.1\n1 2 0.1 0 0\n", r":2: expected 8 fields .* got 5"),
        ("1 2 0.1 0 0 0 0 0.1\n1 2 0.1 0 0 0 0", r":2: expected 8 fields .*\(truncated last line\)"),
        ("1 2 0.1 zero 0 0 0 0.1\n", r":1: a field is not a number"),
        ("1 2 0.1 nan 0 0 0 0.1\n", r":1: non-finite"),
        ("# only a comment\n", r"no relations"),
    ],
)
def test_malformed_files_name_the_line(tmp_path, text, msg):
    p = tmp_path / "r.relations"
    p.write_text(text)
    with pytest.raises(LogFormatError, match=msg):
        read_relations(p)


def _square():
    t = np.array([0.0, 1.0, 2.0])
    gt = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, math.pi / 2]])
    pairs = [(0, 1), (1, 2), (0, 2)]
    rel = Relations(np.array([t[a] for a, _ in pairs]), np.array([t[b] for _, b in pairs]),
                    np.stack([relative(gt[a], gt[b]) for a, b in pairs]))
    return t, gt, rel


def test_ground_truth_scores_zero(tmp_path):
    t, gt, rel = _square()
    p = write_relations(tmp_path / "sq.relations", rel)
    res = relation_error(t, gt, read_relations(p))
    assert res.n == res.n_total == 3
    assert res.trans_mean_m == pytest.approx(0.0, abs=1e-6) and res.rot_mean_deg == pytest.approx(0.0, abs=1e-4)


def test_perturbed_copy_hand_computed():
    # Move the last pose by (+0.3, +0.4) m in the world and turn it by +0.1 rad.
    # Relation 0->1 is untouched: error 0. Relations 1->2 and 0->2 (frames at heading 0) see the
    # end point moved by (0.3, 0.4): eps = R(-pi/2) (0.3, 0.4) = (0.4, -0.3), |eps| = 0.5 m, and
    # a 0.1 rad rotation error. So translational mean 1/3 m, std sqrt(((1/3)^2 + 2 (1/6)^2) / 3)
    # = sqrt(1/18) m; rotational mean 2/3 * 0.1 rad = 3.8197 deg, std 0.1 * sqrt(2)/3 rad.
    t, gt, rel = _square()
    est = gt.copy()
    est[2] += [0.3, 0.4, 0.1]
    res = relation_error(t, est, rel)
    np.testing.assert_allclose(res.trans_errors_m, [0.0, 0.5, 0.5], atol=1e-12)
    assert res.trans_mean_m == pytest.approx(1 / 3)
    assert res.trans_std_m == pytest.approx(math.sqrt(1 / 18))
    assert res.rot_mean_deg == pytest.approx(math.degrees(0.2 / 3))
    assert res.rot_std_deg == pytest.approx(math.degrees(0.1 * math.sqrt(2) / 3))
    # a rigid motion of the whole trajectory changes no relation
    from hybridloc.geometry import compose

    moved = compose(np.array([5.0, -2.0, 2.0]), gt)
    assert relation_error(t, moved, rel).trans_mean_m == pytest.approx(0.0, abs=1e-9)


def test_lookup_nearest_and_interpolate():
    t = np.array([0.0, 1.0, 2.0])
    p = np.array([[0.0, 0.0, 3.0], [1.0, 2.0, -3.0], [2.0, 2.0, 0.0]])
    out, ok = lookup_poses(t, p, [0.0004, 0.5, 1.0009, 2.5], tolerance_s=0.001)
    assert ok.tolist() == [True, False, True, False]
    np.testing.assert_array_equal(out[0], p[0])
    assert np.all(np.isnan(out[1]))
    out, ok = lookup_poses(t, p, [0.5, 2.5], tolerance_s=0.6, mode="interpolate")
    assert ok.tolist() == [True, False]
    # halfway between theta 3 and -3 along the short arc (through pi): pi
    np.testing.assert_allclose(out[0], [0.5, 1.0, math.pi])
    with pytest.raises(InputError, match="sorted"):
        lookup_poses(t[::-1], p, [0.5])


def test_unmatched_relations_are_skipped():
    t, gt, rel = _square()
    res = relation_error(t + 10.0, gt, rel)
    assert res.n == 0 and res.n_total == 3 and math.isnan(res.trans_mean_m)
    res = relation_error(t[:2], gt[:2], rel)
    assert res.n == 1 and res.used.tolist() == [True, False, False]
