"""Compact likelihood-field storage (LikelihoodFieldParams.storage uint16 / uint8): hand-computed codes on
the 5x5 map, the code kernels held to their NumPy reference, the scan log-likelihood held to the exact
float32 field within the stated bound, and tracking on lab_small with the compact field."""

import math
from dataclasses import replace

import numpy as np
import pytest
from kernel_slack import boundary_beams
from mcl_simhelp import LIDAR, lab_grid, noisy_odometry, scans, trajectory
from test_mcl_kernels import ENDPOINTS, L0, L1, L2, LOFF, PARAMS, five_by_five

from hybridloc.errors import ConfigError
from hybridloc.geometry import angle_diff
from hybridloc.mcl import LikelihoodField, LikelihoodFieldParams, MCLParams, MonteCarloLocalizer
from hybridloc.mcl.kernels import (
    likelihood_codes_numba,
    likelihood_codes_numba_serial,
    likelihood_codes_numpy,
    pad_field,
)
from hybridloc.sensors import Scan

# the 5x5 map of test_mcl_kernels: floor LOFF = log(0.01), peak L0 (an endpoint on the obstacle), so
# step = (L0 - LOFF) / 255 = 3.6083 / 255 = 0.014150 for uint8 and the codes of L1, L2 are
# (L1 - LOFF) / step = 220.9 -> 221, (L2 - LOFF) / step = 187.6 -> 188
STEP8 = (L0 - LOFF) / 255


def test_codes_hand_computed():
    lf = LikelihoodField(five_by_five(), replace(PARAMS, storage="uint8"), range_max_m=10.0)
    assert lf.llf is None and lf.codes.dtype == np.uint8 and lf.codes.shape == (5, 5)
    assert lf.code_step == pytest.approx(STEP8, rel=1e-6)
    assert (lf.codes[2, 2], lf.codes[2, 3], lf.codes[3, 3]) == (255, 221, 188)
    assert lf.max_error_per_beam == pytest.approx(STEP8 / 2, rel=1e-6)
    assert lf.nbytes == 36  # (5 + 1)² codes: the kernels read the grid with one pad row and column
    lf16 = LikelihoodField(five_by_five(), replace(PARAMS, storage="uint16"), range_max_m=10.0)
    assert lf16.codes.dtype == np.uint16 and lf16.codes[2, 2] == 65535 and lf16.nbytes == 72
    assert LikelihoodField(five_by_five(), PARAMS, range_max_m=10.0).nbytes == 144
    for q, exact in ((221, L1), (188, L2)):
        assert abs(lf.off_map_log_lik + q * lf.code_step - exact) <= lf.max_error_per_beam


@pytest.mark.parametrize("storage", ["uint16", "uint8"])
@pytest.mark.parametrize("reference,parallel_min_evals", [(False, 0), (False, 10**9), (True, 0)])
def test_hand_computed_sum(storage, reference, parallel_min_evals):
    p = replace(PARAMS, storage=storage, parallel_min_evals=parallel_min_evals)
    lf = LikelihoodField(five_by_five(), p, range_max_m=10.0)
    poses = np.array([[0.5, 2.5, 0.0], [4.5, 2.5, math.pi], [4.5, 2.5, -math.pi], [100.0, -50.0, 0.3]])
    out = lf.log_likelihood_endpoints(poses, ENDPOINTS, reference=reference)
    want = [L0 + L1 + L2 + LOFF] * 3 + [4 * LOFF]  # the last pose: every endpoint off the map, exactly the floor
    np.testing.assert_allclose(out, want, rtol=0, atol=4 * lf.max_error_per_beam + 1e-5)
    assert out[3] == pytest.approx(4 * lf.off_map_log_lik, abs=1e-12)
    if storage == "uint8":  # the bound is not slack: the codes of L1 and L2 are 0.1 and 0.45 step off
        assert abs(out[0] - want[0]) > 0.1 * lf.code_step


def test_code_kernels_equal_numpy_on_seeded_random_input():
    rng = np.random.default_rng(7)
    codes = rng.integers(0, 65536, (120, 90)).astype(np.uint16)
    n, b = 3000, 97
    poses = np.column_stack([rng.uniform(-2, 7, n), rng.uniform(-1, 7, n), rng.uniform(-4, 4, n)])
    bx, by = rng.uniform(-80, 80, b), rng.uniform(-80, 80, b)
    lo, step = -4.38, 7.7e-5
    near = boundary_beams(poses, bx, by, -0.3, 0.2, 20.0)  # beams a fused multiply-add may move across an edge
    assert np.mean(near > 0) < 0.15
    for grid in (codes, (codes >> 8).astype(np.uint8)):
        args = (poses, bx, by, pad_field(grid, 0), -0.3, 0.2, 20.0, lo, step)
        ref = likelihood_codes_numpy(*args)
        tol = 1e-9 + near * step * float(grid.max())
        assert np.all(np.abs(likelihood_codes_numba(*args) - ref) <= tol)
        assert np.all(np.abs(likelihood_codes_numba_serial(*args) - ref) <= tol)
        np.testing.assert_array_equal(likelihood_codes_numba(*args), likelihood_codes_numba_serial(*args))
        assert np.ptp(ref) / step > 5000  # the input spans many cells (codes) and off-map endpoints


@pytest.mark.parametrize("storage", ["uint16", "uint8"])
def test_scan_log_likelihood_matches_the_exact_field(storage):
    """lab_small, default model, 60 beams of a ray-cast scan, 2000 poses around the true one and
    everywhere: |compact - float32| <= K * (step / 2) + float32 round-off, for every pose."""
    grid = lab_grid()
    exact = LikelihoodField(grid, LikelihoodFieldParams(max_beams=60), LIDAR.range_max_m)
    compact = LikelihoodField(grid, LikelihoodFieldParams(max_beams=60, storage=storage), LIDAR.range_max_m)
    truth = np.array([4.0, 1.6, 0.3])
    r = grid.raycast_poses(truth, LIDAR.angles, LIDAR.range_max_m - 0.01)[0].astype(np.float32)
    e = exact.endpoints(Scan.from_spec(r, LIDAR))
    k = e.shape[0]
    rng = np.random.default_rng(0)
    x0, y0, x1, y1 = grid.bounds
    poses = np.vstack([truth + rng.normal(0, [0.3, 0.3, 0.1], (1000, 3)),
                       np.column_stack([rng.uniform(x0, x1, 1000), rng.uniform(y0, y1, 1000),
                                        rng.uniform(-math.pi, math.pi, 1000)])])
    a, b = exact.sum_log_likelihood(poses, e), compact.sum_log_likelihood(poses, e)
    bound = k * (compact.max_error_per_beam + 1e-6)
    assert np.abs(b - a).max() <= bound, (np.abs(b - a).max(), bound)
    assert np.argmax(a) == np.argmax(b) or abs(a.max() - b.max()) <= bound
    near = boundary_beams(poses, e[:, 0] / grid.resolution, e[:, 1] / grid.resolution, *grid.origin[:2],
                          1.0 / grid.resolution)
    tol = 1e-9 + near * (compact.peak_log_lik - compact.off_map_log_lik)
    assert np.all(np.abs(compact.sum_log_likelihood(poses, e, reference=True) - b) <= tol)


@pytest.mark.parametrize("storage", ["uint16", "uint8"])
def test_tracking_with_the_compact_field(storage):
    """The bounds of test_mcl_localizer's tracking test hold with the compact field too."""
    gt = trajectory()
    rng = np.random.default_rng(11)
    odom, ranges = noisy_odometry(gt, rng), scans(lab_grid(), gt, LIDAR, rng)
    p = MCLParams(n_particles=1000, likelihood=LikelihoodFieldParams(storage=storage))
    loc = MonteCarloLocalizer(lab_grid(), p, np.random.default_rng(0), LIDAR)
    loc.init_gaussian(gt[0], np.diag([0.05**2, 0.05**2, 0.03**2]))
    ep, eh = [], []
    for i in range(len(gt)):
        est = loc.update(odom[i], Scan.from_spec(ranges[i], LIDAR, stamp=0.1 * i))
        ep.append(float(np.hypot(*(est.pose[:2] - gt[i, :2]))))
        eh.append(abs(float(angle_diff(est.pose[2], gt[i, 2]))))
    assert np.mean(ep) <= 0.05 and math.degrees(np.mean(eh)) <= 1.0 and max(ep) < 0.15, (np.mean(ep), max(ep))
    assert loc.field_for(LIDAR.range_max_m).codes.dtype == np.dtype(storage)


def test_unknown_storage_is_a_config_error():
    with pytest.raises(ConfigError, match="likelihood.storage"):
        LikelihoodFieldParams(storage="float16")
