"""Acceptance experiments of issue 5 on the simulator's small presets (slow: pytest -m slow).

Same code as `hybridloc bench mcl_accuracy` (hybridloc.bench.mcl_accuracy); the datasets are simulated here.
"""

from pathlib import Path

import pytest

from hybridloc.bench.mcl_accuracy import global_localization_trials, tracking_accuracy
from hybridloc.schema import load_config

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.slow


@pytest.fixture(autouse=True, scope="module")
def _only_when_asked(request):
    """Minutes of CPU: run only with ``pytest -m slow``."""
    if "slow" not in (request.config.getoption("-m") or ""):
        pytest.skip("slow: run with pytest -m slow")


def _simulate(tmp_path_factory, world):
    from hybridloc.cli.main import main
    from hybridloc.formats.sequence import Dataset

    out = tmp_path_factory.mktemp(world) / "ds"
    assert main(["simulate", "--world", world, "--preset", "small", "--out", str(out), "--quiet",
                 "--no-plots"]) == 0
    d = Dataset(out)
    return [s for split in ("train", "val", "test") for s in d.sequences(split)]


@pytest.fixture(scope="module")
def restaurant(tmp_path_factory):
    return _simulate(tmp_path_factory, "restaurant")


@pytest.mark.parametrize("world", ["restaurant", "office"])
def test_tracking_accuracy(world, restaurant, tmp_path_factory):
    seqs = restaurant if world == "restaurant" else _simulate(tmp_path_factory, world)
    r = tracking_accuracy(seqs, load_config(ROOT / "configs/mcl/default.yaml").mcl)
    assert r["frames"] >= 200
    assert r["mean_pos_m"] <= 0.05, r
    assert r["mean_head_deg"] <= 1.0, r


def test_global_localization_restaurant(restaurant):
    g = global_localization_trials(restaurant, load_config(ROOT / "configs/mcl/global.yaml").mcl,
                                   trials=50, progress=False)
    assert g["rate"] >= 0.9, [r for r in g["records"] if not r["converged"]]
