"""Sequence writer: the same input gives the same bytes; bad frames, exceptions, empty and killed
writers leave nothing that reads as a sequence (and keep an older one)."""

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
from seqdata import CAM, LIDAR, MAP

from hybridloc.errors import InputError, SequenceError
from hybridloc.formats.sequence import SequenceWriter, is_sequence_dir, read_sequence, write_sequence


def test_same_input_same_bytes(tmp_path, frames):
    for name in ("a", "b"):
        rng = np.random.default_rng(5)
        d = tmp_path / name
        d.mkdir()
        write_sequence(d / "seq", LIDAR, CAM, MAP, *frames(4, rng), meta={"k": 1})
    for f in sorted(os.listdir(tmp_path / "a" / "seq")):
        assert (tmp_path / "a" / "seq" / f).read_bytes() == (tmp_path / "b" / "seq" / f).read_bytes(), f


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"ranges": np.ones(7)}, "ranges must be 8"),
        ({"odom": [0, 0]}, "odom"),
        ({"odom": [0, np.nan, 0]}, "finite"),
        ({"image": np.zeros((4, 6, 3), np.float32)}, "image must be uint8"),
        ({"image": None}, "needs an image"),
        ({"t": float("nan")}, "finite"),
        ({"t": -1.0}, "earlier"),
        ({"gt": None}, "gt given for some"),
    ],
)
def test_bad_frames_are_refused_and_leave_nothing(tmp_path, kwargs, match):
    good = {"t": 0.0, "ranges": np.ones(8), "odom": [0, 0, 0], "gt": [0, 0, 0],
            "image": np.zeros((4, 6, 3), np.uint8)}
    with pytest.raises(InputError, match=match), SequenceWriter(tmp_path / "s", LIDAR, CAM, MAP) as w:
        w.append(**good)
        w.append(**{**good, **kwargs})
    assert not (tmp_path / "s").exists()
    assert os.listdir(tmp_path) == []  # the partial directory was removed too


def test_exception_keeps_the_old_sequence(tmp_path, frames):
    rng = np.random.default_rng(1)
    write_sequence(tmp_path / "s", LIDAR, None, None, *frames(3, rng)[:3])
    with pytest.raises(RuntimeError), SequenceWriter(tmp_path / "s", LIDAR, None, None) as w:
        w.append(0.0, np.ones(8), [0, 0, 0])
        raise RuntimeError("boom")
    assert len(read_sequence(tmp_path / "s")) == 3


def test_empty_sequence_is_refused(tmp_path):
    with pytest.raises(SequenceError, match="no frames"), SequenceWriter(tmp_path / "s", LIDAR, None, None):
        pass
    assert not (tmp_path / "s").exists()


_KILL_SCRIPT = textwrap.dedent(
    """
    import sys, numpy as np
    from hybridloc.formats.sequence import SequenceWriter
    from hybridloc.sensors import LidarSpec
    with SequenceWriter(sys.argv[1], LidarSpec(num_beams=8, angle_increment_rad=0.7), None, None) as w:
        i = 0
        while True:
            w.append(i * 0.1, np.ones(8), [i, 0, 0])
            i += 1
            if i == 50:
                print("writing", flush=True)
    """
)


def test_killed_writer_leaves_no_valid_sequence(tmp_path):
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-c", _KILL_SCRIPT, str(out)], stdout=subprocess.PIPE,
                            cwd=Path(__file__).resolve().parents[3])
    try:
        assert proc.stdout.readline().strip() == b"writing"
        time.sleep(0.2)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    assert proc.returncode == -signal.SIGKILL
    assert not out.exists()
    partial = [p for p in tmp_path.iterdir()]
    assert len(partial) == 1 and partial[0].name.startswith(".killed.") and partial[0].name.endswith(".partial")
    assert not is_sequence_dir(partial[0])
    with pytest.raises(SequenceError, match="cut off"):
        read_sequence(partial[0])
    with pytest.raises(SequenceError):
        read_sequence(out)
