"""The kidnap job: files written, the report returned, and the command line's defaults are the experiment's."""

import json
from pathlib import Path

import pytest
from lab_data import lab_dataset

from hybridloc.apps.kidnap import kidnap
from hybridloc.errors import ConfigError
from hybridloc.eval.kidnap import KidnapConfig
from hybridloc.grid import load_map

LAB_MAP = Path(__file__).resolve().parents[2] / "maps" / "lab_small.yaml"


@pytest.fixture(scope="module")
def lab_data(tmp_path_factory):
    return lab_dataset(tmp_path_factory.mktemp("labds") / "ds", load_map(LAB_MAP), LAB_MAP, n=2, frames=120)


def test_kidnap_job_writes_the_report(lab_data, tmp_path):
    cfg = tmp_path / "loc.yaml"
    cfg.write_text("mcl:\n  n_particles: 300\nhybrid: {}\n")
    rep = kidnap(lab_data, tmp_path / "rep", config=cfg, workers=1, progress=False, methods=("mcl", "amcl"),
                 trials=1, kidnaps_per_trial=1, segment_s=12.0, cold_start=False, seed=5)
    assert rep.config.mcl.n_particles == 300 and rep.config.seed == 5 and len(rep.results) == 1
    assert rep.summary["mcl"]["kidnaps"] == 1 and rep.results[0]["seed"] == 5
    for f in ("results.json", "summary.md", "summary.png"):
        assert (rep.out / f).is_file(), f
    saved = json.loads((rep.out / "results.json").read_text())
    assert saved["config"]["mcl"]["n_particles"] == 300 and saved["model"] is None
    assert saved["summary"]["amcl"]["kidnaps"] == 1
    assert (rep.out / "summary.md").read_text() == rep.markdown and "| amcl | " in rep.markdown


def test_network_methods_need_a_model_and_params_come_from_the_config(lab_data, tmp_path):
    with pytest.raises(ConfigError, match="need --model"):
        kidnap(lab_data, tmp_path / "r", methods=("hybrid",), trials=1, progress=False)
    with pytest.raises(ConfigError, match="config="):
        kidnap(lab_data, tmp_path / "r", mcl=None)
    with pytest.raises(ConfigError, match="no sequences with ground truth"):
        kidnap(lab_data, tmp_path / "r", split="train")


def test_command_line_defaults_are_the_dataclass_defaults():
    from hybridloc.cli.main import build_parser

    a = build_parser().parse_args(["kidnap", "--data", "d", "--out", "o"])
    d = KidnapConfig()
    assert (tuple(a.methods), a.trials, a.kidnaps, a.segment_s, a.budget_s, a.seed, not a.no_cold_start) == (
        d.methods, d.trials, d.kidnaps_per_trial, d.segment_s, d.budget_s, d.seed, d.cold_start)
    assert (a.split, a.mc_samples, a.workers, a.backend) == ("test", 32, 2, "process")
