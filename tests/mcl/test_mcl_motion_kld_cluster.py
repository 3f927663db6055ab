"""Odometry motion model, KLD bound and heaviest-cluster estimate on hand-sized inputs."""

import math

import numpy as np
import pytest

from hybridloc.mcl import (
    KLDParams,
    MotionParams,
    heaviest_cluster,
    kld_bound,
    kld_prefix_size,
    odometry_delta,
    sample_odometry_motion,
)
from hybridloc.mcl.kld import bin_keys

NOISELESS = MotionParams(alpha1=0.0, alpha2=0.0, alpha3=0.0, alpha4=0.0)


def test_odometry_delta_hand_values():
    r1, t, r2 = odometry_delta([0, 0, 0], [1, 1, 0])
    assert (r1, t, r2) == pytest.approx((math.pi / 4, math.sqrt(2), -math.pi / 4))
    r1, t, r2 = odometry_delta([1, 2, math.pi / 2], [1, 2, math.pi])  # rotation in place
    assert (r1, t, r2) == pytest.approx((0.0, 0.0, math.pi / 2))
    r1, t, r2 = odometry_delta([0, 0, 0], [-1, 0, 0])  # straight back: rot1 = pi, rot2 = -pi
    assert t == pytest.approx(1.0) and abs(r1) == pytest.approx(math.pi)
    assert math.cos(r1 + r2) == pytest.approx(1.0)  # net heading change 0 (mod 2 pi)


def test_noiseless_motion_moves_each_particle_in_its_frame():
    poses = np.array([[2.0, 3.0, math.pi / 2], [0.0, 0.0, 0.0], [1.0, 1.0, -math.pi]])
    out = sample_odometry_motion(poses, [5, 5, 0], [6, 5, math.pi / 2], NOISELESS, np.random.default_rng(0))
    np.testing.assert_allclose(out, [[2.0, 4.0, math.pi], [1.0, 0.0, math.pi / 2], [0.0, 1.0, -math.pi / 2]],
                               atol=1e-12)


def test_translation_noise_statistics():
    p = MotionParams(alpha1=0.0, alpha2=0.0, alpha3=0.04, alpha4=0.0, noise_step_m=math.inf, outlier_fraction=0.0)
    poses = np.zeros((200_000, 3))
    out = sample_odometry_motion(poses, [0, 0, 0], [2, 0, 0], p, np.random.default_rng(1))
    # the book's model: trans ~ N(2, (sqrt(0.04) * 2)^2) = N(2, 0.4^2); no rotation noise
    assert out[:, 0].mean() == pytest.approx(2.0, abs=0.005)
    assert out[:, 0].std() == pytest.approx(0.4, rel=0.01)
    np.testing.assert_allclose(out[:, 1:], 0.0, atol=1e-12)
    # beyond noise_step_m = 0.25 the variance grows linearly: 0.04 * 2 * 0.25 = 0.02
    p = MotionParams(alpha1=0.0, alpha2=0.0, alpha3=0.04, alpha4=0.0, noise_step_m=0.25, outlier_fraction=0.0)
    out = sample_odometry_motion(poses, [0, 0, 0], [2, 0, 0], p, np.random.default_rng(1))
    assert out[:, 0].std() == pytest.approx(math.sqrt(0.02), rel=0.01)


def test_motion_noise_is_rate_invariant_beyond_the_noise_step():
    """Eight steps of 0.25 m and one step of 2 m spread the particles alike (translation noise only);
    with the book's model the single long step spreads them sqrt(8) times wider."""
    from hybridloc.mcl.motion import motion_noise_std

    p = MotionParams(alpha1=0.0, alpha2=0.0, alpha3=0.1, alpha4=0.0, noise_step_m=0.25)
    many = math.sqrt(8 * motion_noise_std(0.0, 0.25, 0.0, p)[1] ** 2)
    assert motion_noise_std(0.0, 2.0, 0.0, p)[1] == pytest.approx(many, rel=1e-12)
    book = MotionParams(alpha1=0.0, alpha2=0.0, alpha3=0.1, alpha4=0.0, noise_step_m=math.inf)
    assert motion_noise_std(0.0, 2.0, 0.0, book)[1] == pytest.approx(math.sqrt(8) * many, rel=1e-12)
    # below the step the book's model holds: sigma_rot1 = sqrt(a1 rot1² + a2 trans²)
    q = MotionParams(alpha1=0.2, alpha2=0.1, alpha3=0.0, alpha4=0.0)
    assert motion_noise_std(0.1, 0.2, 0.0, q)[0] == pytest.approx(math.sqrt(0.2 * 0.01 + 0.1 * 0.04), rel=1e-12)


def test_rotation_noise_statistics_and_backward_motion_is_not_a_half_turn():
    p = MotionParams(alpha1=0.01, alpha2=0.0, alpha3=0.0, alpha4=0.0, noise_step_rad=math.inf, outlier_fraction=0.0)
    poses = np.zeros((100_000, 3))
    out = sample_odometry_motion(poses, [0, 0, 0], [-1, 0, 0], p, np.random.default_rng(2))
    # reversing 1 m: rot1 = pi but its noise uses min(|rot1|, |pi - rot1|) = 0 -> no heading noise
    np.testing.assert_allclose(out[:, 2], 0.0, atol=1e-9)
    np.testing.assert_allclose(out[:, 0], -1.0, atol=1e-9)
    out = sample_odometry_motion(poses, [0, 0, 0], [0, 0, 1.0], p, np.random.default_rng(3))
    # in-place turn of 1 rad: sigma_rot2 = sqrt(0.01 * 1) = 0.1 rad
    assert out[:, 2].std() == pytest.approx(0.1, rel=0.02)


def test_same_seed_same_particles():
    p = MotionParams()
    poses = np.random.default_rng(0).normal(size=(100, 3))
    a = sample_odometry_motion(poses, [0, 0, 0], [0.3, 0.1, 0.2], p, np.random.default_rng(9))
    b = sample_odometry_motion(poses, [0, 0, 0], [0.3, 0.1, 0.2], p, np.random.default_rng(9))
    np.testing.assert_array_equal(a, b)
    c = sample_odometry_motion(poses, [0, 0, 0], [0.3, 0.1, 0.2], p, np.random.default_rng(10))
    assert not np.array_equal(a, c)  # another seed, other draws


def test_kld_bound_hand_values():
    # k = 2: 1/(2*0.05) * (1 - 2/9 + sqrt(2/9) * 2.3263)^3 = 10 * 1.8744^3 = 65.86 -> 66
    # k = 100: 99/0.1 * (1 - 0.0022447 + 0.047380 * 2.3263)^3 = 990 * 1.10798^3 = 1346.5 -> 1347
    np.testing.assert_array_equal(kld_bound([1, 2, 100]), [0, 66, 1347])


def test_kld_prefix_size_tight_and_spread():
    rng = np.random.default_rng(0)
    p = KLDParams(enabled=True, min_particles=100, max_particles=5000)
    tight = np.column_stack([rng.normal(1.2, 0.01, 5000), rng.normal(1.2, 0.01, 5000), rng.normal(0.05, 0.01, 5000)])
    assert kld_prefix_size(tight, p) == 100  # one bin -> the minimum
    spread = np.column_stack([rng.uniform(0, 40, 5000), rng.uniform(0, 40, 5000), rng.uniform(-3, 3, 5000)])
    assert kld_prefix_size(spread, p) == 5000  # thousands of bins -> the maximum
    mid = np.column_stack([rng.uniform(0, 2, 5000), rng.uniform(0, 2, 5000), rng.normal(0.05, 0.01, 5000)])
    n = kld_prefix_size(mid, p)  # 16 bins -> about n(16) = 192 particles
    assert n == int(kld_bound(16)[()])


def test_heaviest_cluster_bimodal_and_theta_wrap():
    rng = np.random.default_rng(0)
    a = np.column_stack([rng.normal(1, 0.05, 600), rng.normal(1, 0.05, 600),
                         math.pi + rng.normal(0, 0.05, 600)])  # straddles +-pi
    a[:, 2] = (a[:, 2] + math.pi) % (2 * math.pi) - math.pi
    b = np.column_stack([rng.normal(6, 0.05, 400), rng.normal(1, 0.05, 400), rng.normal(0, 0.05, 400)])
    poses = np.vstack([a, b])
    c = heaviest_cluster(poses, np.ones(1000))
    assert c.n_clusters == 2
    assert c.weight == pytest.approx(0.6)
    assert np.hypot(c.pose[0] - 1, c.pose[1] - 1) < 0.01  # not the mean of both modes (3, 1)
    assert abs(abs(c.pose[2]) - math.pi) < 0.01
    assert c.cov[2, 2] == pytest.approx(0.05**2, rel=0.15)  # wrapped residuals, not ~pi^2
    np.testing.assert_allclose(c.cov, c.cov.T)
    assert np.linalg.eigvalsh(c.cov).min() >= 0
    # weights decide: give the second mode 3x the weight per particle
    w = np.r_[np.ones(600), 3 * np.ones(400)]
    c2 = heaviest_cluster(poses, w)
    assert np.hypot(c2.pose[0] - 6, c2.pose[1] - 1) < 0.01 and c2.weight == pytest.approx(1200 / 1800)


def test_cluster_stats_equal_numpy_reference_and_both_bin_paths(monkeypatch):
    import hybridloc.mcl.cluster as cl
    from hybridloc.mcl import weighted_mean_cov

    rng = np.random.default_rng(4)
    poses = np.vstack([
        np.column_stack([rng.normal(3, 0.2, 3000), rng.normal(-2, 0.2, 3000), rng.normal(3.0, 0.3, 3000)]),
        np.column_stack([rng.uniform(10, 30, 500), rng.uniform(10, 30, 500), rng.uniform(-3, 3, 500)]),
    ])
    poses[:, 2] = (poses[:, 2] + math.pi) % (2 * math.pi) - math.pi
    w = rng.random(poses.shape[0])
    dense = heaviest_cluster(poses, w)
    mean, cov = weighted_mean_cov(poses[dense.members], w[dense.members])
    np.testing.assert_allclose(dense.pose, mean, atol=1e-12)
    np.testing.assert_allclose(dense.cov, cov, atol=1e-12)
    assert dense.members[:3000].all() and dense.members.sum() < 3100
    monkeypatch.setattr(cl, "_DENSE_MAX_BINS", 10)  # force the sort path
    sparse = heaviest_cluster(poses, w)
    np.testing.assert_array_equal(sparse.members, dense.members)
    np.testing.assert_allclose(sparse.pose, dense.pose, atol=1e-12)
    assert sparse.n_clusters == dense.n_clusters


def test_heavy_tailed_motion_noise():
    """5 % of the particles get 5x the spread: the translation noise is a contaminated Gaussian."""
    p = MotionParams(alpha1=0.0, alpha2=0.0, alpha3=0.01, alpha4=0.0, noise_step_m=math.inf, outlier_fraction=0.05,
                     outlier_scale=5.0)
    out = sample_odometry_motion(np.zeros((200_000, 3)), [0, 0, 0], [1, 0, 0], p, np.random.default_rng(4))
    e = out[:, 0] - 1.0  # sigma 0.1 m; 5 % at 0.5 m
    assert np.mean(np.abs(e) > 0.4) == pytest.approx(0.05 * 0.423, abs=0.002)  # P(|N(0, 0.5)| > 0.4) = 0.42
    assert np.std(e) == pytest.approx(math.sqrt(0.95 * 0.01 + 0.05 * 0.25), rel=0.02)


class _CountingRng:
    """Hands out the uniforms of a seeded generator and counts them."""

    def __init__(self, seed):
        self.rng, self.drawn, self.log = np.random.default_rng(seed), 0, []

    def random(self, size):
        u = self.rng.random(size)
        self.drawn += size
        self.log.append(u)
        return u

    def standard_exponential(self, size):
        self.bulk = size - 1
        return self.rng.standard_exponential(size)


@pytest.mark.parametrize("cloud", ["tight", "mid", "spread", "two_rooms"])
def test_kld_resample_is_the_prefix_rule_on_its_own_independent_draws(cloud):
    """Fox's sequential sampler: the poses it keeps are the draws (first index whose cumulative weight exceeds
    each uniform) up to the prefix length kld_prefix_size gives for the whole draw sequence; seeded."""
    from hybridloc.mcl.kld import kld_resample

    g = np.random.default_rng(3)
    n = 20_000
    poses = {"tight": np.column_stack([g.normal(1.2, 0.01, n), g.normal(1.2, 0.01, n), g.normal(0.05, 0.01, n)]),
             "mid": np.column_stack([g.uniform(0, 2, n), g.uniform(0, 2, n), g.normal(0.05, 0.01, n)]),
             "spread": np.column_stack([g.uniform(0, 40, n), g.uniform(0, 40, n), g.uniform(-3, 3, n)]),
             "two_rooms": np.column_stack([g.choice([2.0, 30.0], n) + g.normal(0, 0.5, n), g.normal(5, 0.5, n),
                                           g.normal(0.0, 0.05, n)])}[cloud]
    w = g.random(n) ** 4
    p = KLDParams(enabled=True, min_particles=100, max_particles=8000)
    rng = _CountingRng(7)
    out = kld_resample(poses, w, rng, p)
    u = np.concatenate(rng.log)
    c = np.cumsum(w) / w.sum()
    c[-1] = 1.0
    draws = poses[np.minimum(np.searchsorted(c, u, side="right"), n - 1)]
    counted = out.shape[0] - getattr(rng, "bulk", 0)
    np.testing.assert_array_equal(out[:counted], draws[:counted])
    if counted == out.shape[0]:
        assert out.shape[0] == kld_prefix_size(draws, p)
    else:  # the bins of the counted draws already ask for the maximum: the rest came in bulk
        assert cloud == "spread" and out.shape[0] == 8000
        k = np.unique(bin_keys(out[:counted], p.bin_x_m, p.bin_y_m, p.bin_theta_rad)).size
        assert kld_bound(k) >= 8000 > kld_bound(np.unique(bin_keys(out[:counted - 1], p.bin_x_m, p.bin_y_m,
                                                                              p.bin_theta_rad)).size)
    want = {"tight": 100, "mid": int(kld_bound(16)[()]), "spread": 8000}.get(cloud)
    if want is not None:
        assert out.shape[0] == want
    else:  # two rooms far apart: the bins of both count, between the tight and the spread case
        assert 100 < out.shape[0] < 8000
    np.testing.assert_array_equal(kld_resample(poses, w, _CountingRng(7), p), out)  # same seed, same set


def test_kld_resample_draws_what_it_keeps_not_the_maximum():
    """A tight cloud under a 1M maximum: 2,000 kept (the minimum) from at most 2,000 + chunk uniforms."""
    from hybridloc.mcl.kld import kld_resample

    g = np.random.default_rng(5)
    poses = np.column_stack([g.normal(3, 0.05, 50_000), g.normal(4, 0.05, 50_000), g.normal(0, 0.02, 50_000)])
    p = KLDParams(enabled=True, min_particles=2000, max_particles=1_000_000)
    rng = _CountingRng(1)
    out = kld_resample(poses, np.ones(50_000), rng, p)
    assert out.shape == (2000, 3) and rng.drawn == 2000
    # all-zero weights: equal weights, no NaN
    out0 = kld_resample(poses, np.zeros(50_000), _CountingRng(1), p)
    assert out0.shape == (2000, 3) and np.isfinite(out0).all()


def test_kld_resample_bulk_draws_follow_the_weights():
    """Three places far apart with weights 0.5 / 0.3 / 0.2 and 30 bins each: the bound soon asks for the maximum
    (20,000), and the bulk draws give each place its share within 4 binomial standard deviations."""
    from hybridloc.mcl.kld import kld_resample

    g = np.random.default_rng(8)
    centers = np.repeat([0.0, 50.0, 100.0], 3000)
    poses = np.column_stack([centers + g.uniform(0, 40, 9000), g.uniform(0, 40, 9000), g.uniform(-3, 3, 9000)])
    w = np.repeat([0.5, 0.3, 0.2], 3000) / 3000
    p = KLDParams(enabled=True, min_particles=100, max_particles=20_000)
    rng = _CountingRng(2)
    out = kld_resample(poses, w, rng, p)
    assert out.shape == (20_000, 3) and rng.bulk > 10_000
    share = np.array([np.mean(out[:, 0] < 45), np.mean((out[:, 0] > 45) & (out[:, 0] < 95)), np.mean(out[:, 0] > 95)])
    np.testing.assert_allclose(share, [0.5, 0.3, 0.2], atol=4 * math.sqrt(0.25 / 20_000))


def test_fused_cluster_kernels_match_the_numpy_path_bit_for_bit():
    """dense_index, heaviest_label and member_stats against the NumPy steps they replaced (bincount of the keys,
    nonzero, unravel, rank lookup; bincount of the weights per label, argmax), on tracking, global and two-room
    clouds."""
    from hybridloc.mcl import binning as B
    from hybridloc.mcl import cluster as C
    from hybridloc.mcl import weighted_mean_cov

    rng = np.random.default_rng(4)
    for t in range(40):
        n = int(rng.integers(1, 3000))
        if t % 3 == 0:
            p = np.column_stack([rng.normal(5, 0.3, n), rng.normal(3, 0.3, n), rng.normal(3.0, 0.3, n)])
        elif t % 3 == 1:
            p = np.column_stack([rng.uniform(0, 40, n), rng.uniform(0, 30, n), rng.uniform(-np.pi, np.pi, n)])
        else:
            p = np.column_stack([rng.choice([1.0, 9.0], n) + rng.normal(0, 0.2, n), rng.normal(2, 0.2, n),
                                 rng.normal(0, 0.1, n)])
        p[:, 2] = np.arctan2(np.sin(p[:, 2]), np.cos(p[:, 2]))
        w = rng.random(n) ** 3
        n_theta = 36
        cells, lo, hi = C.bin_cells(p, 0.5, math.radians(10), n_theta)
        shape = hi - lo + 1
        c = cells - lo
        keys = (c[:, 0] * shape[1] + c[:, 1]) * shape[2] + c[:, 2]
        occ_idx = np.nonzero(np.bincount(keys, minlength=int(np.prod(shape))) > 0)[0]
        uniq_ref = np.column_stack(np.unravel_index(occ_idx, tuple(int(v) for v in shape))) + lo
        pos = np.zeros(int(np.prod(shape)), dtype=np.int64)
        pos[occ_idx] = np.arange(occ_idx.shape[0])
        inv, uniq, bin_w = C.dense_index(p, w, 0.5, math.radians(10), n_theta, lo, shape)
        for build in (B._dense_index_serial, B._dense_index_parallel):  # the two builds INDEX_THREADS picks from
            for got, want in zip(build(p, w, 0.5, math.radians(10), n_theta, lo, shape), (inv, uniq, bin_w)):
                np.testing.assert_array_equal(got, want)
        np.testing.assert_array_equal(uniq, uniq_ref)
        np.testing.assert_array_equal(inv, pos[keys])
        _, bin_label = np.unique(C._label_bins(uniq, n_theta), return_inverse=True)
        lab = bin_label.reshape(-1)[inv]
        tot = np.bincount(lab, weights=w)
        np.testing.assert_array_equal(bin_w, np.bincount(inv, weights=w))  # particle order within a bin
        best, tot_best = C.heaviest_label(bin_w, bin_label.reshape(-1), int(tot.shape[0]))
        assert best == int(np.argmax(tot)) and tot_best == pytest.approx(tot[best], rel=1e-12)
        members = np.zeros(n, dtype=bool)
        mean, cov = C.member_stats(p, w, bin_label.reshape(-1), inv, best, members)
        np.testing.assert_array_equal(members, lab == best)
        m_ref, c_ref = weighted_mean_cov(p[members], w[members])
        np.testing.assert_allclose(mean, m_ref, rtol=0, atol=1e-12)
        np.testing.assert_allclose(cov, c_ref, rtol=0, atol=1e-12)


def test_a_few_particles_spread_over_a_building_take_the_sparse_path(monkeypatch):
    """500 tracking particles plus 25 injected over 100 x 100 m: the sort + graph path (the dense box would hold
    1.4 M bins) gives the dense path's estimate, and the dense path is not taken."""
    from hybridloc.mcl import cluster as C

    rng = np.random.default_rng(9)
    p = np.vstack([np.column_stack([rng.normal(40, 0.1, 500), rng.normal(60, 0.1, 500), rng.normal(1, 0.03, 500)]),
                   np.column_stack([rng.uniform(0, 100, 25), rng.uniform(0, 100, 25), rng.uniform(-3, 3, 25)])])
    w = np.r_[np.full(500, 1.0), np.full(25, 0.5)]
    calls, dense_index = [], C.dense_index
    monkeypatch.setattr(C, "dense_index", lambda *a: calls.append(1) or dense_index(*a))
    sparse = C.heaviest_cluster(p, w)
    assert calls == []  # the box of 200 x 200 x 36 bins was not scanned
    monkeypatch.undo()
    monkeypatch.setattr(C, "_DENSE_BINS_PER_ITEM", 10**9)
    dense = C.heaviest_cluster(p, w)
    np.testing.assert_allclose(sparse.pose, dense.pose, rtol=0, atol=1e-12)
    np.testing.assert_allclose(sparse.cov, dense.cov, rtol=0, atol=1e-12)
    assert sparse.weight == pytest.approx(dense.weight) and sparse.n_clusters == dense.n_clusters >= 20
    assert abs(sparse.pose[0] - 40) < 0.05 and sparse.weight > 0.9
