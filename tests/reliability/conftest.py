"""Fixtures and hypothesis profiles of the reliability suite.

Profiles (select with ``HYPOTHESIS_PROFILE``):

* ``ci`` (default): a bounded number of examples per test so the whole suite runs in under three
  minutes on a 2-core machine; derandomized, so a CI failure reproduces.
* ``slow``: ten times more examples, random seeds, for manual runs
  (``HYPOTHESIS_PROFILE=slow .venv/bin/pytest tests/reliability``).

Run with ``--hypothesis-show-statistics`` to see how many cases each test generated.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

sys.path.insert(0, str(Path(__file__).resolve().parent))

import relworld  # noqa: E402
from relworld import examples  # noqa: E402,F401  (tests import it from relworld)

_COMMON = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture,
                                                      HealthCheck.data_too_large])
settings.register_profile("ci", max_examples=40, derandomize=True, print_blob=True, **_COMMON)
settings.register_profile("slow", max_examples=400, print_blob=True, **_COMMON)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def pytest_collection_modifyitems(config, items):
    """Slow tests of this folder run only when ``-m`` mentions slow (``pytest -m slow`` / ``-m "slow or not slow"``)."""
    if "slow" in (config.getoption("-m") or ""):
        return
    here = Path(__file__).resolve().parent
    skip = pytest.mark.skip(reason="slow: run with pytest -m slow")
    for item in items:
        if "slow" in item.keywords and here in Path(str(item.fspath)).resolve().parents:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def room_grid():
    return relworld.make_grid()


@pytest.fixture(scope="session")
def tiny_runs(tmp_path_factory):
    """Two trained tiny runs (fusion and scan-only, 2 epochs on 128 room frames, ~5 s each)."""
    root = tmp_path_factory.mktemp("runs")
    out = {}
    for mode in ("fusion", "scan"):
        relworld.train_tiny(root / mode, mode, epochs=2, n=128, seed=0)
        out[mode] = root / mode
    return out


@pytest.fixture(scope="session")
def fusion_predictor(tiny_runs):
    from hybridloc.net import Predictor

    return Predictor.load(tiny_runs["fusion"], mc_samples=4, seed=0)


@pytest.fixture(scope="session")
def scan_predictor(tiny_runs):
    from hybridloc.net import Predictor

    return Predictor.load(tiny_runs["scan"], mc_samples=4, seed=0)


@pytest.fixture
def seeded():
    return np.random.default_rng(2024)
