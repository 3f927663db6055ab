"""The torch scan update (LikelihoodFieldParams.backend: torch) held to the numba kernels on CPU: seeded random
input with off-map poses, the coded fields, the hand-computed 5x5 sums, and a tracking run that equals numba's."""

import math
from dataclasses import replace

import numpy as np
import pytest
from kernel_slack import boundary_beams, kernel_tolerance
from mcl_simhelp import LIDAR, lab_grid, noisy_odometry, scans, trajectory
from test_mcl_kernels import ENDPOINTS, L0, L1, L2, LOFF, PARAMS, five_by_five

from hybridloc.errors import ConfigError
from hybridloc.mcl import LikelihoodField, LikelihoodFieldParams, MCLParams, MonteCarloLocalizer
from hybridloc.mcl.kernels import likelihood_codes_numba, likelihood_field_numba, pad_field
from hybridloc.sensors import Scan

torch = pytest.importorskip("torch")
from hybridloc.mcl.torch_field import TorchScanKernel  # noqa: E402


def _random_input(n=3000, b=97, seed=7):
    rng = np.random.default_rng(seed)
    poses = np.column_stack([rng.uniform(-2, 7, n), rng.uniform(-1, 7, n), rng.uniform(-4, 4, n)])  # some off-map
    return rng, poses, rng.uniform(-80, 80, b), rng.uniform(-80, 80, b)


@pytest.mark.parametrize("chunk", [1 << 22, 500])  # one chunk, and many chunks of 5 particles
def test_torch_equals_numba_float32_field(chunk):
    rng, poses, bx, by = _random_input()
    llf = np.log(0.05 / 12 + 0.95 * rng.random((120, 90))).astype(np.float32)
    off = np.float32(math.log(0.05 / 12))
    args = (poses, bx, by, pad_field(llf, off), -0.3, 0.2, 20.0, off)
    ref = likelihood_field_numba(*args)
    got = TorchScanKernel(args[3], coded=False, chunk_evals=chunk)(*args)
    near = boundary_beams(poses, bx, by, -0.3, 0.2, 20.0)
    assert got.dtype == np.float64 and got.shape == ref.shape
    assert np.all(np.abs(got - ref) <= kernel_tolerance(np.append(llf, off), bx.shape[0], near))
    assert np.median(np.abs(got - ref)) < 1e-3 and np.ptp(ref) > 10


def test_torch_equals_numba_coded_field():
    rng, poses, bx, by = _random_input()
    codes = pad_field(rng.integers(0, 65536, (120, 90)).astype(np.uint16), 0)
    args = (poses, bx, by, codes, -0.3, 0.2, 20.0, -4.38, 7.7e-5)
    ref = likelihood_codes_numba(*args)
    got = TorchScanKernel(codes, coded=True)(*args)
    near = boundary_beams(poses, bx, by, -0.3, 0.2, 20.0)
    assert np.all(np.abs(got - ref) <= 1e-9 + near * 7.7e-5 * 65535)
    assert np.mean(np.abs(got - ref) < 1e-9) > 0.85  # exact integer sums wherever no endpoint sits on an edge


@pytest.mark.parametrize("storage", ["float32", "uint16"])
def test_torch_backend_hand_computed(storage):
    p = replace(PARAMS, storage=storage, backend="torch")
    lf = LikelihoodField(five_by_five(), p, range_max_m=10.0)
    poses = np.array([[0.5, 2.5, 0.0], [4.5, 2.5, math.pi], [4.5, 2.5, -math.pi], [100.0, -50.0, 0.3]])
    out = lf.log_likelihood_endpoints(poses, ENDPOINTS)
    want = [L0 + L1 + L2 + LOFF] * 3 + [4 * LOFF]
    np.testing.assert_allclose(out, want, rtol=0, atol=4 * lf.max_error_per_beam + 1e-5)
    assert lf.log_likelihood_endpoints(np.zeros((0, 3)), ENDPOINTS).shape == (0,)


def test_torch_backend_tracks_like_numba():
    """lab_small, 40 steps of the simulated run, the same seed: the two backends' estimates agree to 1 cm. They agree
    to 1e-7 m for the first 6 steps; after that a last-bit difference of the two kernels' float32 sums that flips one
    resampling pick moves the estimate by millimetres (2-7 mm here since the default motion model has no blind
    heavy tail and moves shares of the cloud by scan odometry; under 1 mm before)."""
    grid = lab_grid()
    gt = trajectory()[:40]
    odo = noisy_odometry(gt, np.random.default_rng(1))
    ranges = scans(grid, gt, LIDAR, np.random.default_rng(2))
    sc = [Scan.from_spec(r, LIDAR, stamp=0.1 * i) for i, r in enumerate(ranges)]
    est = {}
    for backend in ("numba", "torch"):
        params = MCLParams(n_particles=500, likelihood=LikelihoodFieldParams(max_beams=60, backend=backend))
        loc = MonteCarloLocalizer(grid, params, np.random.default_rng(0), LIDAR)
        loc.init_gaussian(gt[0], np.diag([0.05**2, 0.05**2, 0.02**2]))
        est[backend] = np.array([loc.update(o, s).pose for o, s in zip(odo, sc)])
    assert np.abs(est["torch"] - est["numba"])[:6].max() < 1e-5
    assert np.abs(est["torch"] - est["numba"]).max() < 1e-2
    assert np.abs(est["numba"][-1, :2] - gt[-1, :2]).max() < 0.2  # and it tracks


def test_bad_backend_and_device_are_config_errors():
    with pytest.raises(ConfigError, match="likelihood.backend"):
        LikelihoodFieldParams(backend="jax")
    with pytest.raises(ConfigError, match="likelihood.device"):
        LikelihoodField(five_by_five(), replace(PARAMS, backend="torch", device="nonsense"), range_max_m=10.0)
