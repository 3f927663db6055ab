"""Property-based tests of MonteCarloLocalizer's public entry points under hostile input.

Outcome rule: a HybridlocError subclass with a message, or a documented fallback visible in
``Estimate.flags`` / ``status``; never another exception, never NaN in a pose or covariance,
particles always finite, inside the map bounds and with normalized log-weights.
"""

import math

import numpy as np
import pytest
from checks import (
    HOSTILE_ODOM_VALUE,
    check_estimate,
    check_particles,
    hostile_ranges,
    outcome,
)
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from relworld import BEAMS, LIDAR, examples, free_poses, ranges_at

from hybridloc.errors import InputError
from hybridloc.mcl import AugmentedParams, KLDParams, MCLParams, MonteCarloLocalizer
from hybridloc.sensors import Scan

N = 150


def WILD_FLOAT(bound):
    return st.one_of(st.floats(-bound, bound), st.sampled_from([np.nan, np.inf, -np.inf]))


def make_mcl(grid, seed=0, augmented=False, kld=False):
    p = MCLParams(n_particles=N, augmented=AugmentedParams(enabled=augmented),
                  kld=KLDParams(enabled=kld, min_particles=50, max_particles=300))
    mcl = MonteCarloLocalizer(grid, p, np.random.default_rng(seed), lidar=LIDAR)
    return mcl


def started(grid, seed=0, **kw):
    mcl = make_mcl(grid, seed, **kw)
    pose = free_poses(grid, 1, seed)[0]
    mcl.init_gaussian(pose, np.diag([0.1, 0.1, 0.05]))
    return mcl, pose


@settings(max_examples=examples(60))
@given(r=hostile_ranges(BEAMS), stamp=st.one_of(st.none(), st.floats(allow_nan=True, allow_infinity=True)))
def test_correct_with_any_ranges(room_grid, r, stamp):
    mcl, _ = started(room_grid)
    scan = Scan.from_spec(r, LIDAR, stamp=stamp)
    mcl.correct(scan)
    check_particles(mcl)
    est = mcl.estimate()
    check_estimate(est, room_grid)
    if not scan.valid.any():
        assert "no_valid_beams" in est.flags


@settings(max_examples=examples(40))
@given(odoms=st.lists(hnp.arrays(np.float64, 3, elements=HOSTILE_ODOM_VALUE), min_size=1, max_size=8),
       stamps=st.lists(st.floats(-5, 5, allow_nan=False), min_size=8, max_size=8),
       faults=st.lists(st.sampled_from(["ok", "nan", "zeros", "huge", "stuck"]), min_size=8, max_size=8),
       augmented=st.booleans(), kld=st.booleans())
def test_update_sequence_with_hostile_odometry_and_scans(room_grid, odoms, stamps, faults, augmented, kld):
    """Steps with NaN / kilometre-jump odometry, time going backwards or repeating, NaN / zero / huge scans."""
    mcl, pose = started(room_grid, augmented=augmented, kld=kld)
    good = ranges_at(room_grid, pose[None])[0]
    last = None
    for k, o in enumerate(odoms):
        f = faults[k]
        r = {"ok": good, "nan": np.full(BEAMS, np.nan), "zeros": np.zeros(BEAMS), "huge": np.full(BEAMS, 1e30),
             "stuck": good}[f]
        est = mcl.update(o, Scan.from_spec(r, LIDAR, stamp=stamps[k]))
        check_particles(mcl)
        check_estimate(est, room_grid)
        if last is not None and stamps[k] < last:
            assert "time_backwards" in est.flags  # the whole update is skipped
            continue
        last = stamps[k]
        if not np.all(np.isfinite(o)):
            assert "odom_invalid" in est.flags


@settings(max_examples=examples(40))
@given(odoms=st.lists(hnp.arrays(np.float64, 3, elements=HOSTILE_ODOM_VALUE), min_size=1, max_size=6))
def test_predict_with_hostile_odometry(room_grid, odoms):
    mcl, _ = started(room_grid)
    for o in odoms:
        mcl.predict(o)
        check_particles(mcl)
        check_estimate(mcl.estimate())


def test_kilometre_odometry_jump_is_flagged_not_applied(room_grid):
    mcl, pose = started(room_grid)
    scan = Scan.from_spec(ranges_at(room_grid, pose[None])[0], LIDAR)
    mcl.update(np.zeros(3), scan)
    before = mcl.estimate().pose
    est = mcl.update(np.array([2000.0, -1500.0, 0.0]), scan)
    assert "odom_jump" in est.flags
    assert np.hypot(*(est.pose[:2] - before[:2])) < 0.5
    check_particles(mcl)


@settings(max_examples=examples(60))
@given(ll=hnp.arrays(np.float64, N, elements=st.floats(allow_nan=True, allow_infinity=True)))
def test_reweight_with_any_values(room_grid, ll):
    mcl, _ = started(room_grid)
    mcl.reweight(ll)
    check_particles(mcl)
    est = mcl.estimate()
    check_estimate(est)
    if np.isnan(ll).any():
        assert "nan_log_lik" in est.flags
    if not np.any(ll[~np.isnan(ll)] > -np.inf):
        assert "all_weights_-inf" in est.flags


@settings(max_examples=examples(30))
@given(shape=st.sampled_from([(), (0,), (N - 1,), (N + 1,), (N, 1), (1, N)]))
def test_reweight_wrong_shape(room_grid, shape):
    mcl, _ = started(room_grid)
    with pytest.raises(InputError, match="reweight"):
        mcl.reweight(np.zeros(shape))


@settings(max_examples=examples(60))
@given(poses=hnp.arrays(np.float64, hnp.array_shapes(min_dims=1, max_dims=3, min_side=0, max_side=6),
                        elements=WILD_FLOAT(1e9)),
       with_w=st.booleans(), replace=st.booleans(), seed=st.integers(0, 3))
def test_inject_any_poses(room_grid, poses, with_w, replace, seed):
    """Poses outside the map are clipped into its bounds; NaN or a wrong shape is an InputError."""
    mcl, _ = started(room_grid, seed)
    g = np.random.default_rng(seed)
    lw = None
    if with_w and poses.ndim == 2:
        lw = g.choice([0.0, -1.0, -np.inf, np.nan, 50.0, -1e300], size=poses.shape[0])
    kind, _ = outcome(mcl.inject, poses, lw, replace)
    ok_shape = poses.ndim == 2 and poses.shape[1] == 3 and poses.shape[0] > 0
    if not ok_shape or not np.all(np.isfinite(poses)):
        assert kind == "error"
    else:
        assert kind == "ok"
        check_particles(mcl)
        check_estimate(mcl.estimate())


@settings(max_examples=examples(40))
@given(mean=hnp.arrays(np.float64, 3, elements=WILD_FLOAT(1e6)),
       cov=hnp.arrays(np.float64, (3, 3), elements=WILD_FLOAT(1e3)))
def test_init_gaussian_any_mean_and_cov(room_grid, mean, cov):
    """Means off the map still give particles inside the bounds; NaN / non-PSD covariances are InputErrors."""
    mcl = make_mcl(room_grid)
    kind, err = outcome(mcl.init_gaussian, mean, cov)
    if not (np.all(np.isfinite(mean)) and np.all(np.isfinite(cov))):
        assert kind == "error"
    if kind == "ok":
        check_particles(mcl)
        check_estimate(mcl.estimate())


BAD_RANGES = [
    np.zeros(0), np.zeros(BEAMS - 1), np.zeros(BEAMS + 1), np.zeros((BEAMS, 1)), np.zeros((2, BEAMS)),
    np.array(["1.0"] * BEAMS), np.array([None] * BEAMS, dtype=object), np.full(BEAMS, 1.0 + 2.0j),
    np.ones(BEAMS, dtype=bool), [[]], "ranges", None,
]


@pytest.mark.parametrize("ranges", BAD_RANGES, ids=lambda r: f"{type(r).__name__}-{getattr(r, 'shape', '')}-"
                         f"{getattr(r, 'dtype', '')}")
def test_bad_ranges_are_input_errors(ranges):
    with pytest.raises(InputError, match="scan"):
        Scan.from_spec(ranges, LIDAR)


def test_scan_of_another_sensor_is_refused(room_grid):
    mcl, _ = started(room_grid)
    other = Scan(np.ones(BEAMS * 2, np.float32), -math.pi, math.pi / BEAMS, 0.05, 8.0)
    with pytest.raises(InputError, match="beams"):
        mcl.correct(other)
    with pytest.raises(InputError, match="beams"):
        mcl.update(np.zeros(3), other)
    with pytest.raises(InputError, match="Scan"):
        mcl.correct(np.ones(BEAMS))


@pytest.mark.parametrize("odom", [None, np.zeros(2), np.zeros((3, 1)), "abc", [1, 2, 3, 4]],
                         ids=["none", "len2", "3x1", "str", "len4"])
def test_bad_odometry_shape_is_input_error(room_grid, odom):
    mcl, pose = started(room_grid)
    scan = Scan.from_spec(ranges_at(room_grid, pose[None])[0], LIDAR)
    with pytest.raises(InputError, match="odom"):
        mcl.update(odom, scan)


@settings(max_examples=examples(20))
@given(seed=st.integers(0, 10_000), n=st.integers(1, 40))
def test_long_random_run_keeps_invariants(room_grid, seed, n):
    """Random motion including reversals and spins; weights stay normalized, headings wrapped."""
    g = np.random.default_rng(seed)
    mcl, pose = started(room_grid, seed % 4, augmented=bool(seed % 2))
    odom = np.zeros(3)
    for _ in range(n):
        odom = odom + g.normal(0, [0.3, 0.3, 1.5])
        r = ranges_at(room_grid, pose[None], g)[0]
        r[g.random(BEAMS) < 0.3] = np.nan
        est = mcl.update(odom, Scan.from_spec(r, LIDAR))
        check_particles(mcl)
        check_estimate(est)


@settings(max_examples=examples(60))
@given(n=st.integers(1, 60), spread=st.sampled_from([0.0, 1e-9, 0.01, 1.0, 1e3, 1e6]),
       centre=st.sampled_from([(4.0, 3.0, math.pi), (4.0, 3.0, -math.pi + 1e-9), (0.0, 0.0, 0.0), (1e6, -1e6, 3.0)]),
       wkind=st.sampled_from(["uniform", "one", "tiny", "zeros", "spiky"]), seed=st.integers(0, 100))
def test_cluster_estimate_is_symmetric_psd_and_wrapped(n, spread, centre, wkind, seed):
    """The heaviest-cluster estimate of degenerate sets (one pose repeated, headings straddling ±π, 1e6 m
    coordinates, weights all zero or one hot) has a finite symmetric PSD covariance and a wrapped heading."""
    from hybridloc.geometry import wrap_angle
    from hybridloc.mcl import heaviest_cluster

    g = np.random.default_rng(seed)
    poses = np.asarray(centre) + g.normal(0, 1, (n, 3)) * [spread, spread, min(spread, 0.3)]
    poses[:, 2] = wrap_angle(poses[:, 2])
    w = {"uniform": np.ones(n), "one": np.eye(n)[0], "tiny": np.full(n, 1e-300), "zeros": np.zeros(n),
         "spiky": g.random(n) ** 40}[wkind]
    c = heaviest_cluster(poses, w)
    from checks import check_cov, check_pose

    check_pose(c.pose, "cluster pose")
    check_cov(c.cov, "cluster cov")
    assert 0.0 <= c.weight <= 1.0 + 1e-9


@settings(max_examples=examples(40))
@given(n=st.integers(1, 300), sigma=st.sampled_from([0.3, 1.0, 3.0]), seed=st.integers(0, 10_000))
def test_sparse_cluster_labels_equal_dense_ones(n, sigma, seed):
    """The sparse labelling (used when the occupied bins span more than 8 M bins, e.g. particles kilometres
    apart, where the dense volume raised MemoryError) partitions the bins exactly like the dense one."""
    from hybridloc.mcl import cluster as C

    g = np.random.default_rng(seed)
    poses = g.normal(0, sigma, (n, 3))
    poses[:, 2] = np.angle(np.exp(3j * poses[:, 2]))
    cells, _, _ = C.bin_cells(poses, 0.5, math.radians(10), 36)
    uniq = np.unique(cells, axis=0)
    _, a = np.unique(C._label_bins_dense(uniq, 36), return_inverse=True)
    _, b = np.unique(C._label_bins_sparse(uniq, 36), return_inverse=True)
    pairs = set(zip(a.ravel().tolist(), b.ravel().tolist()))
    assert len(pairs) == len(set(a.ravel().tolist())) == len(set(b.ravel().tolist()))
