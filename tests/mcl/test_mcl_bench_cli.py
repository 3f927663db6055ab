"""The bench command discovers hybridloc/bench/*.py targets; the C++ reference output is parsed."""

import shutil

import pytest

from hybridloc.bench import mcl, targets
from hybridloc.cli.main import build_parser


def test_bench_mcl_is_a_discovered_target():
    assert "mcl" in targets()
    args = build_parser().parse_args(["bench", "mcl", "--quick", "--particles", "1000", "--beams", "60"])
    assert args.func is mcl.run and args.quick and args.particles == [1000] and args.beams == [60]


@pytest.mark.skipif(shutil.which("g++") is None or not mcl.CPP_REF.is_file(), reason="no g++ or lf_ref.cpp")
def test_cpp_reference_builds_and_reports():
    ref = mcl.cpp_reference(str(mcl.CPP_REF), 2000, 60)
    assert ref is not None and ref["ms"] > 0 and ref["mevals"] > 0
    assert mcl.cpp_reference("/nonexistent/lf_ref.cpp", 10, 10) is None
