from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parents[1] / "data" / "intel"
FULL = Path("/work/shared/data/intel")


@pytest.fixture
def intel_sample() -> Path:
    return DATA
