"""CARMEN ``PARAM robot_front_laser_max`` / ``robot_rear_laser_max``: readings at or beyond it are no-returns."""

import numpy as np
import pytest

from hybridloc.errors import LogFormatError
from hybridloc.formats.carmen import read_carmen, write_carmen
from hybridloc.formats.convert import import_log
from hybridloc.sensors import Scan

POSE = "0 0 0 0 0 0"


def _log(tmp_path, params: str, name="p.log") -> object:
    p = tmp_path / name
    p.write_text(
        params
        + f"FLASER 5 50 49.99 50.1 60 3 {POSE} 10.0 host 0.0\n"
        + f"FLASER 5 1 2 3 4 50.00 {POSE} 10.5 host 0.5\n"
        + f"RLASER 3 7 8 9 {POSE} 11.0 host 1.0\n"
    )
    return p


def test_front_laser_max_makes_returns_at_or_beyond_it_no_returns(tmp_path):
    log = read_carmen(_log(tmp_path, "PARAM robot_front_laser_max 50 host 0.0\n"))
    assert log.params["robot_front_laser_max"].value == "50"
    front = log.laser("FLASER")
    assert [r.range_max_m for r in front] == [50.0, 50.0]
    assert np.isnan(log.laser("RLASER")[0].range_max_m)  # the rear laser has its own PARAM
    spec = log.lidar_spec("FLASER")
    assert spec.range_max_m == 50.0
    valid = Scan.from_spec(front[0].ranges, spec).valid
    assert valid.tolist() == [False, True, False, False, True]
    assert Scan.from_spec(front[1].ranges, spec).valid.tolist() == [True, True, True, True, False]
    assert log.lidar_spec("RLASER").range_max_m == pytest.approx(81.83)


def test_without_the_param_the_old_no_return_code_stays(tmp_path):
    log = read_carmen(_log(tmp_path, ""))
    spec = log.lidar_spec("FLASER")
    assert spec.range_max_m == pytest.approx(81.83) and log.params == {}
    assert Scan.from_spec(log.laser("FLASER")[0].ranges, spec).valid.all()


def test_rear_laser_max_and_a_value_float32_cannot_hold(tmp_path):
    log = read_carmen(_log(tmp_path, "PARAM robot_rear_laser_max 8 h 0\nPARAM robot_front_laser_max 50.1 h 0\n"))
    rear = log.laser("RLASER")[0]
    assert Scan.from_spec(rear.ranges, log.lidar_spec("RLASER")).valid.tolist() == [True, False, False]
    # 50.1 m read as float32 (50.099998) is still "at" the maximum
    front = Scan.from_spec(log.laser("FLASER")[0].ranges, log.lidar_spec("FLASER"))
    assert front.valid.tolist() == [True, True, False, False, True]


def test_the_sequence_written_from_the_log_keeps_the_maximum(tmp_path):
    seq = import_log(_log(tmp_path, "PARAM robot_front_laser_max 50 host 0.0\n"), tmp_path / "seq")
    assert seq.lidar.range_max_m == 50.0
    assert seq[0].scan.valid.tolist() == [False, True, False, False, True]


def test_a_malformed_value_names_the_line(tmp_path, caplog):
    p = _log(tmp_path, "# header\nPARAM robot_front_laser_max fifty host 0.0\n")
    with pytest.raises(LogFormatError, match=r"p\.log:2: PARAM robot_front_laser_max: expected a positive range"):
        read_carmen(p)
    log = read_carmen(p, strict=False)
    assert log.lidar_spec("FLASER").range_max_m == pytest.approx(81.83)
    assert log.skipped == [(2, "PARAM robot_front_laser_max: expected a positive range in metres, got 'fifty'")]
    assert "ignoring PARAM robot_front_laser_max" in caplog.text


def test_write_carmen_writes_params_first(tmp_path):
    log = read_carmen(_log(tmp_path, "PARAM robot_front_laser_max 50 host 0.0\n"))
    out = write_carmen(tmp_path / "w.log", log.lasers, params={"robot_front_laser_max": "50"})
    assert out.read_text().splitlines()[0].startswith("PARAM robot_front_laser_max 50 ")
    again = read_carmen(out)
    assert again.lidar_spec("FLASER").range_max_m == 50.0
    np.testing.assert_array_equal(again.laser("FLASER")[0].ranges, log.laser("FLASER")[0].ranges)
