from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parents[1] / "data" / "intel"


@pytest.fixture(scope="session")
def intel_sample() -> Path:
    """The vendored Intel sample (tests/data/intel; see its README)."""
    return DATA
