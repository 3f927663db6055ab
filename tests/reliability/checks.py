"""Invariants every estimate and particle set must satisfy, whatever the input was, and the hostile values
the property-based tests draw from."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from hybridloc.errors import HybridlocError

STATUSES = {"uninitialized", "tracking", "lost", "recovering"}

# ranges: NaN, ±inf, negative, zero, below range_min, at/above range_max, huge, and plausible returns
HOSTILE_RANGE = st.one_of(
    st.sampled_from([np.nan, np.inf, -np.inf, -1.0, -1e30, 0.0, 0.01, 0.05, 8.0, 1e6, 1e30, 3.4e38]),
    st.floats(0.06, 7.9, allow_nan=False),
    st.floats(allow_nan=True, allow_infinity=True, width=32),
)
# odometry values: NaN, inf, kilometre jumps, ordinary motion
HOSTILE_ODOM_VALUE = st.one_of(
    st.sampled_from([np.nan, np.inf, -np.inf, 1e3, -5e3, 1e7, 1e300]),
    st.floats(-2.0, 2.0, allow_nan=False),
    st.floats(-10 * math.pi, 10 * math.pi, allow_nan=False),
)


def hostile_ranges(n: int):
    return hnp.arrays(np.float64, n, elements=HOSTILE_RANGE)


def check_pose(pose, what="pose"):
    pose = np.asarray(pose)
    assert pose.shape == (3,), (what, pose.shape)
    assert np.all(np.isfinite(pose)), (what, pose)
    assert -math.pi < pose[2] <= math.pi + 1e-12, (what, pose)


def check_cov(cov, what="cov"):
    cov = np.asarray(cov)
    assert cov.shape == (3, 3), (what, cov.shape)
    assert np.all(np.isfinite(cov)), (what, cov)
    assert np.allclose(cov, cov.T, rtol=1e-9, atol=1e-12), (what, cov)
    lam = np.linalg.eigvalsh(0.5 * (cov + cov.T))
    assert lam.min() >= -1e-9 * max(1.0, abs(lam.max())), (what, lam)


def check_estimate(est, grid=None):
    """Pose finite and wrapped, covariance symmetric PSD, status known, fit and ess not NaN."""
    check_pose(est.pose)
    check_cov(est.cov)
    assert est.status in STATUSES, est.status
    assert not math.isnan(est.fit), est
    assert not math.isnan(est.ess) and est.ess >= 0, est.ess
    assert isinstance(est.flags, tuple)
    if grid is not None and est.status != "uninitialized":
        x0, y0, x1, y1 = grid.bounds
        # the reported pose may be moved by odometry since the last filter step, so only its finiteness
        # is a hard invariant; a tracking estimate must lie on the map
        if est.status == "tracking":
            assert x0 - 1.0 <= est.pose[0] <= x1 + 1.0 and y0 - 1.0 <= est.pose[1] <= y1 + 1.0, est.pose


def check_particles(mcl):
    """Particles finite, inside the map bounds, headings wrapped; log-weights normalized, never NaN."""
    if not mcl.initialized:
        return
    p = mcl.poses
    x0, y0, x1, y1 = mcl.grid.bounds
    assert np.all(np.isfinite(p)), "non-finite particle"
    assert np.all((p[:, 0] >= x0) & (p[:, 0] <= x1) & (p[:, 1] >= y0) & (p[:, 1] <= y1)), "particle off the map"
    assert np.all((p[:, 2] > -math.pi) & (p[:, 2] <= math.pi + 1e-12)), "heading not wrapped"
    lw = mcl.log_weights
    assert not np.isnan(lw).any(), "NaN log-weight"
    assert abs(float(np.logaddexp.reduce(lw))) < 1e-6, "log-weights not normalized"


def outcome(fn, *args, **kw):
    """Call fn: return ('ok', result) or ('error', HybridlocError); anything else propagates (a bug)."""
    try:
        return "ok", fn(*args, **kw)
    except HybridlocError as e:
        assert str(e).strip(), "empty error message"
        return "error", e
