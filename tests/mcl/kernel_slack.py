"""How far a compiled scan kernel may differ from its NumPy reference: the float32 sum, plus every beam whose
endpoint lies so close to a cell boundary that a fused multiply-add can move it across (hybridloc.mcl.kernels)."""

import numpy as np


def boundary_beams(poses, bx, by, origin_x, origin_y, inv_res, tol_cells: float = 2e-4) -> np.ndarray:
    """(N,) count of each pose's beams whose endpoint (exact, float64) is within ``tol_cells`` of a cell edge."""
    poses = np.asarray(poses, dtype=np.float64)
    c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    gx = ((poses[:, 0] - origin_x) * inv_res)[:, None]
    gy = ((poses[:, 1] - origin_y) * inv_res)[:, None]
    bx, by = np.asarray(bx, float)[None, :], np.asarray(by, float)[None, :]
    ex, ey = gx + c * bx - s * by, gy + s * bx + c * by
    near = (np.abs(ex - np.rint(ex)) < tol_cells) | (np.abs(ey - np.rint(ey)) < tol_cells)
    return near.sum(axis=1)


def kernel_tolerance(values, b: int, near: np.ndarray) -> np.ndarray:
    """(N,) allowed |kernel - reference|: the float32 running-sum bound (b - 1) u Σ|x| (u = 2^-24; Higham,
    Accuracy and Stability, eq. 4.4) plus the value range of the grid for each beam near a cell edge."""
    values = np.asarray(values, dtype=np.float64)
    vmax = float(np.abs(values).max())
    return (b - 1) * 2.0**-24 * b * vmax + near * float(np.ptp(values))
