"""The bench command discovers hybridloc/bench/*.py targets; the vendored C++ reference builds and is parsed."""

import shutil
from pathlib import Path

import pytest

from hybridloc.bench import mcl, targets
from hybridloc.cli.main import build_parser


def test_every_benchmark_is_a_discovered_target():
    assert set(targets()) == {"globalloc", "grid", "hybrid", "mcl", "mcl_accuracy", "net", "reallogs", "search", "sim",
                              "soak"}
    args = build_parser().parse_args(["bench", "mcl", "--quick", "--particles", "1000", "--beams", "60"])
    assert args.func is mcl.run and args.quick and args.particles == [1000] and args.beams == [60]


def test_the_cpp_reference_is_vendored_beside_the_benchmark():
    assert mcl.CPP_REF.is_file() and mcl.CPP_REF.parent == Path(mcl.__file__).parent
    assert "int main" in mcl.CPP_REF.read_text()


@pytest.mark.skipif(shutil.which("g++") is None, reason="no g++")
def test_cpp_reference_builds_and_reports():
    ref = mcl.cpp_reference(str(mcl.CPP_REF), 2000, 60)
    assert ref is not None and ref["ms"] > 0 and ref["mevals"] > 0
    assert mcl.cpp_reference("/nonexistent/lf_ref.cpp", 10, 10) is None
