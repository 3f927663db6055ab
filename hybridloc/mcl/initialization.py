"""Initial particle sets: a Gaussian around a pose, clipped to free space, or uniform over free space."""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from hybridloc.errors import InputError, MapError

__all__ = ["floats", "particle_count", "gaussian_free_poses", "mixture_free_poses", "uniform_free_poses",
           "particles_in", "clip_wrap"]


def floats(x, name: str) -> np.ndarray:
    """np.asarray(x, float64), with an InputError naming ``name`` instead of NumPy's TypeError/ValueError."""
    try:
        return np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected numbers, got {x!r:.80}") from None


def particle_count(n) -> int:
    """``n`` as a particle count >= 1 (InputError otherwise)."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise InputError(f"n: expected a particle count >= 1, got {n!r}")
    return int(n)


def gaussian_free_poses(grid, rng: np.random.Generator, mean, cov, n: int, redraws: int = 20) -> np.ndarray:
    """n poses (n, 3) drawn from N(mean (3,), cov (3, 3)), full covariance (x-θ terms kept).

    Draws outside free space are redrawn (up to ``redraws`` rounds), then replaced by copies of accepted
    draws; if none is free, they are kept. InputError for a non-finite mean or a covariance that is not
    a finite, symmetric positive semi-definite (3, 3) matrix.
    """
    mean = floats(mean, "init_gaussian: mean")
    cov = floats(cov, "init_gaussian: cov")
    if mean.shape != (3,) or not np.all(np.isfinite(mean)):
        raise InputError(f"init_gaussian: mean must be 3 finite numbers, got {mean!r}")
    if cov.shape != (3, 3) or not np.all(np.isfinite(cov)):
        raise InputError(f"init_gaussian: cov must be a finite (3, 3) matrix, got shape {cov.shape}")
    cov = 0.5 * (cov + cov.T)
    lam, vec = np.linalg.eigh(cov)
    if lam.min() < -1e-9 * max(1.0, abs(lam.max())):
        raise InputError(f"init_gaussian: cov is not positive semi-definite (eigenvalues {lam})")
    root = vec * np.sqrt(np.clip(lam, 0.0, None))
    poses = mean + rng.standard_normal((n, 3)) @ root.T
    ok = grid.is_free(poses[:, :2])
    for _ in range(redraws):
        if ok.all():
            break
        bad = np.nonzero(~ok)[0]
        poses[bad] = mean + rng.standard_normal((bad.size, 3)) @ root.T
        ok[bad] = grid.is_free(poses[bad, :2])
    if not ok.all() and ok.any():
        bad = np.nonzero(~ok)[0]
        good = np.nonzero(ok)[0]
        poses[bad] = poses[rng.choice(good, size=bad.size)]
    return poses


def mixture_free_poses(grid, rng: np.random.Generator, means, covs, weights, n: int) -> np.ndarray:
    """n poses (n, 3) over Gaussians (means (K, 3), covs (K, 3, 3)): each gets its share n·w_k / Σ w (largest-
    remainder rounding, no draw) of :func:`gaussian_free_poses`."""
    w = floats(weights, "init_gaussian_mixture: weights")
    if w.ndim != 1 or w.shape[0] != len(means) or w.shape[0] != len(covs) or not np.all(w >= 0) or not w.sum() > 0:
        raise InputError(f"init_gaussian_mixture: need K means, K covs and K weights >= 0 with a positive sum; "
                         f"got {len(means)}, {len(covs)}, {w.shape}")
    raw = n * w / w.sum()
    counts = np.floor(raw).astype(int)
    counts[np.argsort(-(raw - counts), kind="stable")[: n - counts.sum()]] += 1
    return np.vstack([gaussian_free_poses(grid, rng, m, c, int(k)) for m, c, k in zip(means, covs, counts) if k > 0])


def uniform_free_poses(grid, rng: np.random.Generator, n: int, clearance_m: float) -> np.ndarray:
    """n poses (n, 3) uniform over free cells at least ``clearance_m`` (m) from obstacles (any free cell if
    none is that far), θ uniform, from the grid's cached free-cell index (O(n), not O(cells), per call).

    MapError naming the map if it has no free cell at all.
    """
    if grid.free_cell_index(clearance_m).size == 0:
        clearance_m = 0.0
    if grid.free_cell_index(0.0).size == 0:
        raise MapError(f"{grid.source or 'map'} ({grid.width} x {grid.height} cells): no free cell to draw "
                       "uniform poses from (init_uniform / uniform injection need free space)")
    return grid.sample_free_poses(n, rng, clearance_m)


def particles_in(poses, log_weights, where: str, n: int | None = None) -> tuple[np.ndarray, np.ndarray | None]:
    """Poses (M, 3) and log-weights (M,) (or None) handed to the filter, as float64 copies.

    InputError naming ``where`` unless the poses are a finite (M, 3) array with M >= 1 (M = ``n`` when
    given) and the log-weights have shape (M,); NaN log-weights count as -inf.
    """
    p = floats(poses, f"{where}: poses")
    if p.ndim != 2 or p.shape[1] != 3 or p.shape[0] == 0 or (n is not None and p.shape[0] != n) \
            or not np.all(np.isfinite(p)):
        want = f"({n}, 3)" if n is not None else "(M, 3) with M >= 1"
        raise InputError(f"{where}: poses must be a finite {want} array, got shape {p.shape}")
    if log_weights is None:
        return p.copy(), None
    lw = floats(log_weights, f"{where}: log_weights")
    if lw.shape != (p.shape[0],):
        raise InputError(f"{where}: log_weights must have shape ({p.shape[0]},), got {lw.shape}")
    return p.copy(), np.where(np.isnan(lw), -np.inf, lw)


@nb.njit(cache=True)
def clip_wrap(poses, lo, hi) -> None:
    """In place on poses (N, 3): x, y clipped to [lo, hi] (2,) as ``np.clip``, θ wrapped to (-π, π] by the
    arithmetic of :func:`hybridloc.geometry.wrap_angle` (the same bits), in one pass."""
    two_pi = 2.0 * math.pi
    for i in range(poses.shape[0]):
        poses[i, 0] = min(max(poses[i, 0], lo[0]), hi[0])
        poses[i, 1] = min(max(poses[i, 1], lo[1]), hi[1])
        w = (poses[i, 2] + math.pi) % two_pi - math.pi
        poses[i, 2] = w + two_pi if w <= -math.pi else w
