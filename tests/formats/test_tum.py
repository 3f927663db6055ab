"""TUM trajectory files: round trip, evo compatibility, malformed lines."""

import math

import numpy as np
import pytest

from hybridloc.errors import InputError, LogFormatError
from hybridloc.formats.tum import read_tum, write_tum


def test_round_trip(tmp_path, rng):
    t = 976052857.0 + np.cumsum(rng.uniform(0.05, 0.2, 50))
    p = np.column_stack([rng.normal(0, 10, 50), rng.normal(0, 10, 50), rng.uniform(-math.pi, math.pi, 50)])
    p[0, 2] = math.pi
    path = write_tum(tmp_path / "traj.tum", t, p)
    t2, p2 = read_tum(path)
    np.testing.assert_allclose(t2, t, rtol=0, atol=1e-6)
    np.testing.assert_allclose(p2[:, :2], p[:, :2], atol=1e-8)
    np.testing.assert_allclose(np.angle(np.exp(1j * (p2[:, 2] - p[:, 2]))), 0.0, atol=1e-8)


def test_evo_reads_our_file(tmp_path):
    from evo.tools import file_interface

    t = np.array([1.0, 2.0, 3.0])
    p = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, math.pi / 2], [3.0, -1.0, -2.5]])
    traj = file_interface.read_tum_trajectory_file(str(write_tum(tmp_path / "t.tum", t, p)))
    np.testing.assert_allclose(traj.timestamps, t)
    np.testing.assert_allclose(traj.positions_xyz, np.column_stack([p[:, :2], np.zeros(3)]), atol=1e-9)
    # evo keeps quaternions as w x y z: a rotation by theta about z is (cos t/2, 0, 0, sin t/2)
    np.testing.assert_allclose(traj.orientations_quat_wxyz[:, 0], np.cos(p[:, 2] / 2), atol=1e-9)
    np.testing.assert_allclose(traj.orientations_quat_wxyz[:, 3], np.sin(p[:, 2] / 2), atol=1e-9)


def test_reads_evo_written_file(tmp_path):
    from evo.core.trajectory import PoseTrajectory3D
    from evo.tools import file_interface

    q = np.array([[1.0, 0, 0, 0], [math.cos(0.3), 0, 0, math.sin(0.3)]])  # wxyz, yaw 0 and 0.6
    traj = PoseTrajectory3D(np.array([[1.0, 2.0, 0.0], [3.0, 4.0, 0.0]]), q, np.array([10.0, 11.0]))
    file_interface.write_tum_trajectory_file(str(tmp_path / "e.tum"), traj)
    t, p = read_tum(tmp_path / "e.tum")
    np.testing.assert_allclose(t, [10.0, 11.0])
    np.testing.assert_allclose(p, [[1.0, 2.0, 0.0], [3.0, 4.0, 0.6]], atol=1e-9)


@pytest.mark.parametrize("line, msg", [("1 2 3 0 0 0 1", "expected 8 fields"),
                                       ("1 2 x 0 0 0 0 1", "a field is not a number"),
                                       ("1 2 3 0 0 0 0 0", "zero quaternion"), ("1 inf 3 0 0 0 0 1", "non-finite")])
def test_malformed(tmp_path, line, msg):
    p = tmp_path / "bad.tum"
    p.write_text("# header\n0 0 0 0 0 0 0 1\n" + line + "\n")
    with pytest.raises(LogFormatError, match=rf"bad.tum:3: {msg}"):
        read_tum(p)


def test_bad_arrays(tmp_path):
    with pytest.raises(InputError, match="2 stamps but 3 poses"):
        write_tum(tmp_path / "x.tum", [0, 1], np.zeros((3, 3)))
    with pytest.raises(InputError, match="finite"):
        write_tum(tmp_path / "x.tum", [0.0], [[np.nan, 0, 0]])
