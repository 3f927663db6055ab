"""``hybridloc groundtruth`` on the vendored Intel sample (raw bag + relations): the printed figures, the
sequence it writes, GTSAM agreement where installed, and a bad input naming the file with nothing written."""

from pathlib import Path

import pytest

from hybridloc.cli.main import main
from hybridloc.datasets.graphsolve import have_gtsam
from hybridloc.formats.relations import read_relations, relation_error, write_relations
from hybridloc.formats.sequence import read_sequence

DATA = Path(__file__).resolve().parents[1] / "data" / "intel"
BAG, REL = DATA / "intel_sample.bag", DATA / "intel_sample.relations"


def test_groundtruth_of_the_intel_sample(tmp_path, capsys):
    out = tmp_path / "gt"
    assert main(["groundtruth", "--log", str(BAG), "--relations", str(REL), "--out", str(out), "--folds", "3"]) == 0
    text = capsys.readouterr().out
    assert "graph: 53 nodes, 52/52 relations (0 unmatched, 0 within one scan), 52 odometry edges" in text
    assert "held out (3-fold, seed 0, 0 not scorable):" in text and "raw odometry (all)" in text
    seq = read_sequence(out)
    assert len(seq) == 635 and seq.gt is not None
    h = seq.meta["holdout"]
    assert h["n"] == 52 and h["trans_mean_m"] <= seq.meta["raw_odometry"]["trans_mean_m"] + 1e-9
    assert f"translational mean {h['trans_mean_m']:.4f} m" in text
    fit = relation_error(seq.times, seq.gt, read_relations(REL), 0.001)
    assert fit.trans_mean_m == pytest.approx(seq.meta["in_sample"]["trans_mean_m"]) and fit.trans_mean_m < 0.02


@pytest.mark.skipif(not have_gtsam(), reason="optional gtsam not installed (pip install 'hybridloc[gtsam]')")
def test_gtsam_solver_agrees_with_scipy(tmp_path, capsys):
    out = tmp_path / "gt"
    assert main(["groundtruth", "--log", str(BAG), "--relations", str(REL), "--out", str(out), "--folds", "0",
                 "--solver", "gtsam"]) == 0
    assert "gtsam vs scipy: largest pose difference" in capsys.readouterr().out
    a = read_sequence(out).meta["solver_agreement"]
    assert a["max_dxy_m"] < 1e-4 and a["max_dtheta_rad"] < 1e-5


def test_relations_matching_no_scan_fail_with_the_file_named(tmp_path, capsys):
    r = read_relations(REL)
    r.t1, r.t2 = r.t1 - 3600.0, r.t2 - 3600.0
    bad = write_relations(tmp_path / "early.relations", r)
    out = tmp_path / "gt"
    assert main(["groundtruth", "--log", str(BAG), "--relations", str(bad), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert "hybridloc groundtruth: error:" in err and "early.relations" in err and "intel_sample.bag" in err
    assert "none of the 52 relations has both stamps within 1 ms of a scan" in err
    assert not out.exists()
