"""``hybridloc import`` (bag + corrected log, CARMEN log) and the commands that read its output:
``relations`` and ``map build``, on the vendored Intel sample."""

import json
from pathlib import Path

import numpy as np
import pytest

from hybridloc.cli.main import main
from hybridloc.formats.sequence import read_sequence
from hybridloc.formats.tum import write_tum
from hybridloc.grid import load_map

DATA = Path(__file__).resolve().parents[1] / "data" / "intel"


def test_cli_import_relations_and_map_build(tmp_path, capsys):
    rel = DATA / "intel_sample.relations"
    seq = tmp_path / "dense"
    assert main(["import", "--log", str(DATA / "intel_sample.bag"), "--corrected-log",
                 str(DATA / "intel_sample.gfs.log"), "--out", str(seq)]) == 0
    s = read_sequence(seq)
    assert len(s) == 635 and s.gt is not None and s.meta["num_key_frames"] == 30
    capsys.readouterr()
    assert main(["relations", "--trajectory", str(seq), "--relations", str(rel), "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["n"] == 52 and 0.005 < res["trans_mean_m"] < 0.06
    # the same through a TUM file
    write_tum(tmp_path / "gt.tum", s.times, s.gt)
    assert main(["relations", "--trajectory", str(tmp_path / "gt.tum"), "--relations", str(rel), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["trans_mean_m"] == pytest.approx(res["trans_mean_m"], abs=1e-6)
    out = tmp_path / "m" / "sample.yaml"
    assert main(["map", "build", "--sequence", str(seq), "--resolution", "0.1", "--out", str(out)]) == 0
    g = load_map(out)
    assert g.resolution == 0.1 and g.occupied_mask.sum() > 200 and g.free_mask.sum() > 2000
    # the key scans end on walls of the map they helped build
    k = s.gt[::10]
    r = np.asarray(s.ranges[::10], float)
    ang = k[:, 2:3] + s.lidar.angles[None]
    ok = (r > 0.1) & (r < 20)
    xy = np.stack([k[:, 0:1] + np.cos(ang) * r, k[:, 1:2] + np.sin(ang) * r], -1)[ok]
    assert np.median(g.distance_at(xy)) <= 0.1


def test_cli_import_carmen_and_errors(tmp_path, capsys):
    assert main(["import", "--log", str(DATA / "intel_sample.gfs.log"), "--corrected",
                 "--out", str(tmp_path / "gfs")]) == 0
    s = read_sequence(tmp_path / "gfs")
    assert len(s) == 30 and np.all(np.diff(s.times) >= 0)
    bad = tmp_path / "bad.log"
    bad.write_text("FLASER 2 1.0\n")
    assert main(["import", "--log", str(bad), "--out", str(tmp_path / "x")]) == 1
    assert "bad.log:1: malformed FLASER" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
    assert main(["map", "build", "--sequence", str(tmp_path / "nope"), "--out", str(tmp_path / "m.yaml")]) == 1
    assert main(["relations", "--trajectory", str(tmp_path / "gfs"), "--relations",
                 str(DATA / "intel_sample.relations")]) == 1  # relative stamps: nothing matches
    assert "no relation" in capsys.readouterr().err
