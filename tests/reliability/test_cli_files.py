"""The CLI on damaged files: exit code 1 and one line on stderr naming the file, never a traceback."""

import shutil
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from relworld import examples, make_grid
from test_file_fuzz import MUTATION, mutate

from hybridloc.cli.main import main

INTEL = Path(__file__).resolve().parents[1] / "data" / "intel"


@pytest.fixture(scope="module")
def map_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("cm")
    make_grid().save(d / "room.yaml")
    return d


def _run(argv, capsys):
    rc = main(argv)
    err = capsys.readouterr().err
    return rc, err


@settings(max_examples=examples(20))
@given(which=st.sampled_from(["room.yaml", "room.pgm"]), m=MUTATION)
def test_map_info_on_damaged_map(map_dir, tmp_path_factory, capsys, which, m):
    d = tmp_path_factory.mktemp("c")
    for f in map_dir.iterdir():
        shutil.copy(f, d / f.name)
    mutate(d / which, m)
    rc, err = _run(["map", "info", str(d / "room.yaml")], capsys)
    assert rc in (0, 1)
    if rc == 1:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("hybridloc map: error:") and str(d) in lines[0], err


@settings(max_examples=examples(10))
@given(m=MUTATION)
def test_import_of_damaged_carmen_log(tmp_path_factory, capsys, m):
    d = tmp_path_factory.mktemp("ci")
    log = d / "intel.gfs.log"
    shutil.copy(INTEL / "intel_sample.gfs.log", log)
    mutate(log, m)
    rc, err = _run(["import", "--log", str(log), "--out", str(d / "seq")], capsys)
    assert rc in (0, 1), err
    if rc == 1:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and "error" in lines[0] and str(d) in lines[0], err
        assert not (d / "seq").exists()
