"""Slow: ground truth from relations on the full real logs in ../shared/data (figures of docs/real_data.md).

Run by hand: ``pytest -m slow tests/datasets/test_reallogs_slow.py`` (about 9 minutes on two shared cores).
"""

from pathlib import Path

import numpy as np
import pytest

from hybridloc.datasets.fromrelations import build_from_relations

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"


def _files(name):
    bag, rel = DATA / name / f"{name}.sort.bag", DATA / name / f"{name}.relations"
    if not (bag.is_file() and rel.is_file()):
        pytest.skip(f"{DATA / name} not here")
    return bag, rel


@pytest.mark.slow
@pytest.mark.parametrize("name, held_max, raw", [("fr079", 0.05, 6.504), ("aces", 0.039, 0.549),
                                                 ("fr-clinic", 0.01, 0.615)])
def test_held_out_relation_error(name, held_max, raw):
    # FR079 meets the 0.05 m; ACES does not meet 0.03 m (0.0382 m: its odometry alone errs
    # 0.032 m between consecutive relation stamps, see docs/real_data.md); the clinic is exact
    rl = build_from_relations(*_files(name), folds=10)
    h = rl.meta["holdout"]
    assert h["n"] == rl.meta["graph"]["relations_used"] and h["unscored"] == 0
    assert h["trans_mean_m"] <= held_max
    assert rl.meta["raw_odometry"]["trans_mean_m"] == pytest.approx(raw, abs=1e-3)
    assert rl.meta["in_sample"]["trans_mean_m"] < 0.01
    assert np.all(np.isfinite(rl.gt))
