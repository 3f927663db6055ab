"""Fixtures for the sequence-format tests (data in seqdata.py)."""

import numpy as np
import pytest
from seqdata import CAM, LIDAR, MAP, make_frames

from hybridloc.formats.sequence import write_sequence


@pytest.fixture
def frames():
    """Factory ``frames(n, rng)``: see :func:`make_frames`."""
    return make_frames


@pytest.fixture
def small_sequence(tmp_path):
    """A 5-frame sequence with every field at ``tmp_path / "s"``."""
    return write_sequence(tmp_path / "s", LIDAR, CAM, MAP, *make_frames(5, np.random.default_rng(2)))
