"""Shared fixtures: hand-sized grids and seeded generators."""

from pathlib import Path

import numpy as np
import pytest

from hybridloc.grid import OccupancyGrid

REPO = Path(__file__).resolve().parents[1]
MAPS = REPO / "maps"


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


@pytest.fixture
def grid5():
    """5x5 grid at 1 m, origin (0, 0), one occupied cell at (ix=2, iy=2) (centre (2.5, 2.5))."""
    d = np.zeros((5, 5), dtype=np.int16)
    d[2, 2] = 100
    return OccupancyGrid(d, 1.0, (0.0, 0.0, 0.0))


@pytest.fixture
def lab_map_path():
    return MAPS / "lab_small.yaml"
