from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parents[1] / "data" / "intel"
FULL = Path(__file__).resolve().parents[3] / "shared" / "data" / "intel"  # ../shared beside the repo


@pytest.fixture
def intel_sample() -> Path:
    return DATA
