"""The measured serial / multi-threaded choice (hybridloc.threadchoice) and the kernels it switches:
each kernel's two builds must agree bit for bit, so that the choice changes only the time."""

import math
import time

import numpy as np
import pytest

from hybridloc import threadchoice
from hybridloc.errors import ConfigError
from hybridloc.threadchoice import ThreadChoice


def _slow(x):
    time.sleep(0.003)
    return ("serial", x)


def _fast(x):
    return ("parallel", x)


@pytest.fixture
def two_threads(monkeypatch):
    monkeypatch.delenv("HYBRIDLOC_THREADS", raising=False)
    monkeypatch.setattr(threadchoice, "_threads", lambda: 2)


def test_alternates_then_keeps_the_faster_build(two_threads):
    tc = ThreadChoice("k", floor=10, trials=2)
    # serial first, then alternating: s, p, s, p; both measured twice, then the faster (parallel) is fixed
    assert [tc.run(100, _slow, _fast, i)[0] for i in range(4)] == ["serial", "parallel", "serial", "parallel"]
    assert [tc.run(100, _slow, _fast, 9)[0] for _ in range(3)] == ["parallel"] * 3
    (row,) = tc.report()
    assert row["sizes"] == (64, 127) and row["choice"] == "parallel"
    assert row["serial_ms"] >= 3.0 > row["parallel_ms"]
    # the faster build wins whichever it is: here the serial one
    tc2 = ThreadChoice("k", floor=10, trials=1)
    tc2.run(100, _fast, _slow, 0), tc2.run(100, _fast, _slow, 0)
    assert tc2.run(100, _fast, _slow, 0)[0] == "parallel"  # _fast passed as the serial build: it is kept
    assert tc2.report()[0]["choice"] == "serial"


def test_a_build_slowed_during_its_trials_is_rechecked_and_then_chosen(two_threads):
    """The other core busy through the first trials: two threads measure slower than one. The rechecks (every
    4th call here) time the parallel build again, and once it runs at its real speed it is chosen."""
    calls = {"parallel": 0}

    def parallel(x):
        calls["parallel"] += 1
        time.sleep(0.008 if calls["parallel"] <= 2 else 0.0)  # slowed in both trials, fast afterwards
        return ("parallel", x)

    tc = ThreadChoice("k", floor=10, trials=2, recheck=4)
    first = [tc.run(100, _slow, parallel, 0)[0] for _ in range(4)]
    assert first == ["serial", "parallel", "serial", "parallel"] and tc.report()[0]["choice"] == "serial"
    after = [tc.run(100, _slow, parallel, 0)[0] for _ in range(8)]
    # calls 1-3 after the choice: serial; the 4th a recheck of the parallel build (now 0 ms), chosen from then
    # on; the 8th a recheck of the serial build (still the slower)
    assert after == ["serial"] * 3 + ["parallel"] * 4 + ["serial"]
    row = tc.report()[0]
    assert row["choice"] == "parallel" and row["parallel_ms"] < 3.0 <= row["serial_ms"] and row["rechecks"] == 2
    assert calls["parallel"] == 2 + 4
    # recheck 0: the first choice stays
    calls["parallel"] = 0
    tc0 = ThreadChoice("k", floor=10, trials=2, recheck=0)
    assert [tc0.run(100, _slow, parallel, 0)[0] for _ in range(12)][4:] == ["serial"] * 8
    with pytest.raises(ValueError):
        ThreadChoice("k", floor=0, recheck=-1)


def test_size_classes_are_measured_separately_and_the_floor_is_serial(two_threads):
    tc = ThreadChoice("k", floor=50, trials=1)
    assert [tc.run(49, _slow, _fast, 0)[0] for _ in range(3)] == ["serial"] * 3  # below the floor: no trials
    assert tc.report() == []
    tc.run(100, _slow, _fast, 0), tc.run(100, _slow, _fast, 0)  # class 64..127 decided
    assert tc.run(100, _slow, _fast, 0)[0] == "parallel"
    assert tc.run(1000, _slow, _fast, 0)[0] == "serial"  # class 512..1023: its first trial, serial
    assert [r["choice"] for r in tc.report()] == ["parallel", "measuring"]
    tc.reset()
    assert tc.report() == [] and tc.run(100, _slow, _fast, 0)[0] == "serial"


def test_one_numba_thread_and_forced_builds(monkeypatch):
    monkeypatch.delenv("HYBRIDLOC_THREADS", raising=False)
    monkeypatch.setattr(threadchoice, "_threads", lambda: 1)
    tc = ThreadChoice("k", floor=0, trials=1)
    assert [tc.run(10**6, _slow, _fast, 0)[0] for _ in range(3)] == ["serial"] * 3
    monkeypatch.setattr(threadchoice, "_threads", lambda: 2)
    monkeypatch.setenv("HYBRIDLOC_THREADS", "parallel")
    assert tc.run(10, _slow, _fast, 0)[0] == "parallel" and tc.report() == []
    monkeypatch.setenv("HYBRIDLOC_THREADS", "serial")
    assert tc.run(10**6, _slow, _fast, 0)[0] == "serial"
    monkeypatch.setenv("HYBRIDLOC_THREADS", "two")
    with pytest.raises(ConfigError, match="HYBRIDLOC_THREADS"):
        tc.run(10, _slow, _fast, 0)
    with pytest.raises(ValueError):
        ThreadChoice("k", floor=-1)


# ---------------------------------------------------------------- the kernels' two builds agree bit for bit
SIZES = [(1, 1), (17, 180), (3000, 97), (5000, 180), (40000, 60)]


@pytest.mark.parametrize("n,b", SIZES)
def test_scan_kernels_serial_equals_parallel_bit_for_bit(n, b):
    from hybridloc.mcl.kernels import (
        likelihood_codes_numba,
        likelihood_codes_numba_serial,
        likelihood_field_numba,
        likelihood_field_numba_serial,
        pad_field,
    )

    rng = np.random.default_rng(n + b)
    llf = np.log(0.05 / 12 + 0.95 * rng.random((120, 90))).astype(np.float32)
    poses = np.column_stack([rng.uniform(-2, 7, n), rng.uniform(-1, 7, n), rng.uniform(-4, 4, n)])  # some off-map
    bx, by = rng.uniform(-80, 80, b), rng.uniform(-80, 80, b)
    off = np.float32(math.log(0.05 / 12))
    args = (poses, bx, by, pad_field(llf, off), -0.3, 0.2, 20.0, off)
    serial, parallel = likelihood_field_numba_serial(*args), likelihood_field_numba(*args)
    np.testing.assert_array_equal(serial, parallel)
    assert n < 100 or np.ptp(serial) > 10  # many different cells, not a constant
    codes = rng.integers(0, 65535, (120, 90)).astype(np.uint16)
    cargs = (poses, bx, by, pad_field(codes, 0), -0.3, 0.2, 20.0, -6.2, 1e-4)
    np.testing.assert_array_equal(likelihood_codes_numba_serial(*cargs), likelihood_codes_numba(*cargs))


def test_kde_and_ray_builds_agree_bit_for_bit():
    from hybridloc import raycast as rc
    from hybridloc.hybrid.proposal import _log_kde_parallel, _log_kde_serial

    rng = np.random.default_rng(3)
    x = np.column_stack([rng.uniform(0, 10, (20000, 2)), rng.uniform(-3, 3, 20000)])
    ref = np.column_stack([rng.uniform(0, 10, (64, 2)), rng.uniform(-3, 3, 64)])
    lw, h = np.full(64, -math.log(64)), np.array([0.3, 0.3, 0.2])
    cols = tuple(np.ascontiguousarray(ref[:, c]) for c in range(3))
    kde = _log_kde_serial(x, *cols, lw, h)
    np.testing.assert_array_equal(kde, _log_kde_parallel(x, *cols, lw, h))
    assert np.isfinite(kde).mean() > 0.5
    occ = rng.random((300, 300)) < 0.02
    cells, th, beams = rng.uniform(1, 299, (3000, 2)), rng.uniform(-3, 3, 3000), np.linspace(-1.5, 1.5, 60)
    fans = rc.cast_fans_serial(cells, th, beams, 200.0, occ)
    np.testing.assert_array_equal(fans, rc.cast_fans_parallel(cells, th, beams, 200.0, occ))
    assert 1.0 < np.median(fans) < 100.0
    rays = rc.cast_rays_serial(cells, th, 200.0, occ)
    np.testing.assert_array_equal(rays, rc.cast_rays_parallel(cells, th, 200.0, occ))


def test_motion_kernel_builds_agree_bit_for_bit():
    from hybridloc.mcl.motion import move_particles_kernel, move_particles_kernel_parallel

    rng = np.random.default_rng(4)
    n = 30000
    start = np.column_stack([rng.uniform(0, 10, n), rng.uniform(0, 8, n), rng.uniform(-3.1, 3.1, n)])
    from hybridloc.mcl.streams import ZIGGURAT

    key = np.uint64(987654321)
    step = (0.3, 0.25, -0.2, 0.05, 0.02, 0.04, 0.5, 0.5, 9.5, 7.5)  # rot1 trans rot2, their std, bounds
    a, b = start.copy(), start.copy()
    alt = np.array([[0.1, 0.2, -0.1, 0.01, 0.02, 0.01]])  # and a scan-odometry alternative for 10 % of them
    move_particles_kernel(a, key, 0.05, 5.0, *step[:6], *step[6:], *ZIGGURAT, alt, 0.1)
    move_particles_kernel_parallel(b, key, 0.05, 5.0, *step[:6], *step[6:], *ZIGGURAT, alt, 0.1)
    np.testing.assert_array_equal(a, b)
    assert np.abs(a - start).max() > 0.1 and a[:, 0].min() == 0.5 and a[:, 1].max() == 7.5  # moved, and clipped


@pytest.mark.parametrize("n,m", [(50_000, 50_000), (30_001, 77_777), (90_000, 25_000)])
def test_systematic_merge_builds_agree_with_the_index_path(monkeypatch, n, m):
    """systematic_gather's merge over fixed chunks, serial and parallel: the outputs of systematic_from_uniforms,
    for peaked weights with runs of zeros (chunks that own no output) and u0 near 1."""
    from hybridloc.mcl.resampling import systematic_from_uniforms, systematic_gather

    rng = np.random.default_rng(n + m)
    w = rng.random(n) ** 12
    w[rng.random(n) < 0.3] = 0.0
    w[n // 3: n // 2] = 0.0
    poses = np.column_stack([np.arange(n, dtype=float), rng.normal(size=n), rng.normal(size=n)])
    for u0 in (0.0, 0.37, 1.0 - 2.0**-53):
        want = poses[systematic_from_uniforms(w, u0, m)]
        for force in ("serial", "parallel"):
            monkeypatch.setenv("HYBRIDLOC_THREADS", force)
            out = np.full((m, 3), np.nan)
            systematic_gather(w, u0, poses, out)
            np.testing.assert_array_equal(out, want)


def test_estimate_statistics_builds_agree_bit_for_bit(monkeypatch):
    """heaviest_cluster's statistics passes, serial and parallel (fixed chunks summed in order): the same bits, for
    weighted and for all-zero weights (equal weights), with the θ mean wrapping at ±π."""
    from hybridloc.mcl.cluster import heaviest_cluster, weighted_mean_cov

    rng = np.random.default_rng(6)
    poses = np.column_stack([rng.normal(3, 0.2, 40000), rng.normal(2, 0.2, 40000), rng.normal(3.0, 0.3, 40000)])
    poses[:, 2] = np.arctan2(np.sin(poses[:, 2]), np.cos(poses[:, 2]))
    for w in (rng.random(40000), np.zeros(40000)):
        runs = []
        for force in ("serial", "parallel"):
            monkeypatch.setenv("HYBRIDLOC_THREADS", force)
            runs.append(heaviest_cluster(poses, w))
        np.testing.assert_array_equal(runs[0].pose, runs[1].pose)
        np.testing.assert_array_equal(runs[0].cov, runs[1].cov)
        np.testing.assert_array_equal(runs[0].members, runs[1].members)
        ref_w = w if w.sum() > 0 else np.ones(40000)
        m = runs[0].members
        mean, cov = weighted_mean_cov(poses[m], ref_w[m])
        np.testing.assert_allclose(runs[0].pose, mean, rtol=0, atol=1e-12)
        np.testing.assert_allclose(runs[0].cov, cov, rtol=0, atol=1e-12)
        assert abs(abs(runs[0].pose[2]) - 3.0) < 0.05  # near ±π: the circular mean


def test_likelihood_field_measured_choice_equals_both_fixed_choices(monkeypatch):
    """LikelihoodField with the default (measured) choice returns what the fixed serial and the fixed parallel
    switch return, on every call, while the choice is measured and after."""
    from dataclasses import replace

    from hybridloc.grid import OccupancyGrid
    from hybridloc.mcl import LikelihoodField, LikelihoodFieldParams
    from hybridloc.mcl.likelihood import THREADS

    monkeypatch.delenv("HYBRIDLOC_THREADS", raising=False)
    rng = np.random.default_rng(5)
    data = np.where(rng.random((200, 160)) < 0.03, 100, 0).astype(np.int16)
    grid = OccupancyGrid(data, 0.05, (0.0, 0.0, 0.0))
    p = LikelihoodFieldParams(max_beams=0)
    assert p.parallel_min_evals is None
    auto = LikelihoodField(grid, p, range_max_m=12.0)
    ser = LikelihoodField(grid, replace(p, parallel_min_evals=10**12), range_max_m=12.0)
    par = LikelihoodField(grid, replace(p, parallel_min_evals=0), range_max_m=12.0)
    poses = np.column_stack([rng.uniform(0, 8, 2000), rng.uniform(0, 10, 2000), rng.uniform(-3, 3, 2000)])
    e = rng.uniform(-4, 4, (60, 2))
    THREADS[False].reset()
    for _ in range(2 * THREADS[False].trials + 2):
        a = auto.log_likelihood_endpoints(poses, e)
        np.testing.assert_array_equal(a, ser.log_likelihood_endpoints(poses, e))
        np.testing.assert_array_equal(a, par.log_likelihood_endpoints(poses, e))
    if threadchoice._threads() >= 2:
        assert [r["choice"] for r in THREADS[False].report()] in (["serial"], ["parallel"])
