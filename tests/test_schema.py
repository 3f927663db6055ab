"""The one config schema: every shipped file loads through it and runs through ``hybridloc replay
--config``; unknown sections and keys are errors naming the file and the key."""

from pathlib import Path

import pytest

from hybridloc.cli.main import main
from hybridloc.errors import ConfigError
from hybridloc.resources import resource_path
from hybridloc.schema import SECTIONS, Config, config_to_dict, load_config

CONFIGS = sorted(resource_path("configs").rglob("*.yaml"))


def test_every_shipped_config_loads():
    assert len(CONFIGS) >= 7
    for f in CONFIGS:
        cfg = load_config(f)
        assert isinstance(cfg, Config) and cfg.source == str(f)
    assert load_config(resource_path("configs", "mcl/amcl.yaml")).amcl.kld.enabled
    assert load_config(resource_path("configs", "net/small.yaml")).net.name == "small"
    assert load_config(None).mcl.lost.fit_fraction == 0.55  # configs/hybrid/default.yaml


def test_round_trip_and_defaults(tmp_path):
    import yaml

    cfg = load_config(resource_path("configs", "mcl/amcl.yaml"))
    f = tmp_path / "again.yaml"
    f.write_text(yaml.safe_dump(config_to_dict(cfg)))
    again = load_config(f)
    assert again.mcl == cfg.mcl and again.hybrid == cfg.hybrid and again.amcl == cfg.amcl
    assert load_config({"mcl": {}}).amcl_params().kld.enabled  # no amcl section: derived from mcl
    assert set(config_to_dict(cfg)) <= set(SECTIONS)


@pytest.mark.parametrize("text, match", [
    ("mlc:\n  n_particles: 10\n", r"bad\.yaml: unknown section\(s\) \['mlc'\]"),
    ("mcl:\n  n_particle: 10\n", r"bad\.yaml: mcl: unknown field\(s\) \['n_particle'\]"),
    ("hybrid:\n  gate: {enabld: true}\n", r"bad\.yaml: hybrid: field 'gate': unknown field\(s\) \['enabld'\]"),
    ("hybrid:\n  inject_fraction: 0.1\n", r"unknown field\(s\) \['inject_fraction'\]"),  # the old flat keys
    ("mcl: 3\n", r"section 'mcl' must be a mapping"),
    ("net:\n  model: {mode: radar}\n", r"mode"),
])
def test_unknown_or_bad_keys_name_file_and_key(tmp_path, text, match):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(ConfigError, match=match):
        load_config(f)


@pytest.fixture(scope="module")
def short_sequence(tmp_path_factory):
    from hybridloc.apps.demo import demo_sequence

    return demo_sequence(tmp_path_factory.mktemp("seq"), seed=5, frames=40, progress=False)


@pytest.mark.parametrize("config", CONFIGS, ids=lambda p: str(Path(p).relative_to(resource_path("configs"))))
def test_every_shipped_config_runs_through_replay(config, short_sequence, tmp_path, capsys):
    method = "amcl" if load_config(config).amcl is not None else "hybrid"
    rc = main(["replay", "--sequence", str(short_sequence), "--model", str(resource_path("models", "restaurant_small")),
               "--config", str(config), "--method", method, "--quiet", "--out", str(tmp_path / "r")])
    assert rc == 0
    assert f"method {method}: 40 steps" in capsys.readouterr().out
    assert (tmp_path / "r" / "metrics.json").is_file()
