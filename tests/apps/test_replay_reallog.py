"""Replay of a real log: the TUM files keep the log's own stamps, so the relations match them; --relations
puts the relation error into metrics.json and the summary; --bag writes the ROS 2 result bag."""

import json
from pathlib import Path

import numpy as np
import pytest

from hybridloc.cli.main import main
from hybridloc.resources import resource_path

DATA = Path(__file__).resolve().parents[1] / "data" / "intel"


@pytest.fixture(scope="module")
def intel_seq(tmp_path_factory):
    from hybridloc.datasets import import_intel

    out = tmp_path_factory.mktemp("intel") / "seq"
    return import_intel(DATA / "intel_sample.bag", DATA / "intel_sample.gfs.log", out,
                        map_yaml=resource_path("maps", "intel.yaml"))


def test_replay_of_a_real_log_keeps_its_stamps_and_scores_relations(intel_seq, tmp_path, capsys):
    from hybridloc.formats.tum import read_tum

    rel = DATA / "intel_sample.relations"
    out = tmp_path / "r"
    assert main(["replay", "--sequence", str(intel_seq.path), "--method", "mcl", "--relations", str(rel),
                 "--tolerance-s", "0.001", "--bag", str(tmp_path / "bag"), "--quiet", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    t, _ = read_tum(out / "estimate.tum")
    assert t[0] == pytest.approx(float(intel_seq.times[0]), abs=1e-6) and t[0] > 9e8  # ipc stamps, not 0
    m = json.loads((out / "metrics.json").read_text())["relations"]
    assert m["n"] > 10 and m["trans_mean_m"] < 0.1 and "relations:" in text
    assert main(["relations", "--trajectory", str(out / "estimate.tum"), "--relations", str(rel)]) == 0
    assert f"{m['n']}/" in capsys.readouterr().out
    assert (tmp_path / "bag" / "metadata.yaml").is_file()
    assert main(["replay", "--sequence", str(intel_seq.path), "--method", "mcl", "--bag", str(tmp_path / "bag"),
                 "--quiet", "--out", str(tmp_path / "r2")]) == 1  # the bag exists: refused before any work
    assert "refusing to overwrite" in capsys.readouterr().err and not (tmp_path / "r2").exists()
    np.testing.assert_allclose(read_tum(out / "groundtruth.tum")[0], np.asarray(intel_seq.times), atol=1e-6)
