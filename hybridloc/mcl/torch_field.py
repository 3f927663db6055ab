"""The likelihood-field scan update in PyTorch (``LikelihoodFieldParams.backend: torch``), so the filter can
run its scan update on an accelerator without changing its callers (issue 18).

:class:`TorchScanKernel` takes the arguments of :func:`hybridloc.mcl.kernels.likelihood_field_numba` (or of
the code kernels) and returns the same (N,) float64 sums. It does the numba kernels' float32 arithmetic,
vectorized over particles × beams: cos θ and sin θ of θ in float32, the pose in cells plus one computed in
float64 and rounded, the endpoint rotated and truncated toward zero into the padded grid
(:func:`~hybridloc.mcl.kernels.pad_field`), a gather, and the sum over the beams in float64. It agrees with
the numba kernel to the order of the float32 sum and to endpoints within a few float32 ulps of a cell edge
(``tests/mcl/test_mcl_torch_field.py``).

The padded grid is copied to the device once per field (``nbytes`` of the field again, on the device);
particles and beams are copied per call. Particles go through in chunks of at most ``chunk_evals``
particle-beam evaluations, so the (chunk, B) temporaries stay small (64 MB at the default 4 M).

Only this module imports torch; ``import hybridloc.mcl`` does not (the architecture test holds it).
"""

from __future__ import annotations

import numpy as np

from hybridloc.errors import ConfigError

__all__ = ["TorchScanKernel", "torch_device"]


def torch_device(name: str):
    """``torch.device(name)``, or a ConfigError naming ``likelihood.device`` when torch or that device is missing."""
    try:
        import torch
    except ImportError as e:  # pragma: no cover - torch is a dependency of the network part
        raise ConfigError("likelihood.backend: 'torch' needs PyTorch installed (pip install torch)") from e
    try:
        dev = torch.device(name)
    except (RuntimeError, TypeError) as e:
        raise ConfigError(f"likelihood.device: not a torch device: {name!r}") from e
    if dev.type == "cuda" and not torch.cuda.is_available():
        raise ConfigError(f"likelihood.device: {name!r} asked for, but torch sees no CUDA device")
    return dev


class TorchScanKernel:
    """Callable with a numba scan kernel's arguments, computing the same sums with torch on ``device``.

    Args:
        grid: the padded per-cell grid (H + 1, W + 1): float32 log-likelihoods, or uint8 / uint16 codes.
        coded: True for a coded grid (then calls pass ``lo, step`` instead of ``off_map``).
        device: a torch device name ('cpu', 'cuda', 'cuda:1', ...).
        chunk_evals: particle-beam evaluations per chunk.
    """

    def __init__(self, grid: np.ndarray, coded: bool, device: str = "cpu", chunk_evals: int = 1 << 22):
        import torch

        self.device = torch_device(device)
        self.coded = bool(coded)
        self.chunk_evals = max(1, int(chunk_evals))
        self._h1, self._w1 = (int(v) for v in grid.shape)
        g = np.ascontiguousarray(grid).reshape(-1)
        # codes are summed exactly as integers (int32 covers 65535 x 32k beams); float32 stays float32
        self._flat = torch.from_numpy(g.astype(np.int32) if self.coded else g).to(self.device)

    def __call__(self, poses, bx, by, grid, origin_x, origin_y, inv_res, *tail) -> np.ndarray:
        import torch

        if grid.shape != (self._h1, self._w1):
            raise ValueError(f"TorchScanKernel: grid shape {grid.shape} is not the field's {(self._h1, self._w1)}")
        dev = self.device
        poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
        n, b = poses.shape[0], int(np.asarray(bx).shape[0])
        if n == 0 or b == 0:
            return np.zeros(n) if not self.coded else np.full(n, float(b) * float(tail[0]))
        bxt = torch.from_numpy(np.asarray(bx, dtype=np.float32)).to(dev)[None, :]
        byt = torch.from_numpy(np.asarray(by, dtype=np.float32)).to(dev)[None, :]
        # per particle, as the numba set-up: θ rounded to float32, the cells + 1 in float64 then rounded
        t = torch.from_numpy(poses[:, 2].astype(np.float32)).to(dev)
        gx = torch.from_numpy(((poses[:, 0] - origin_x) * inv_res + 1.0).astype(np.float32)).to(dev)
        gy = torch.from_numpy(((poses[:, 1] - origin_y) * inv_res + 1.0).astype(np.float32)).to(dev)
        c, s = torch.cos(t), torch.sin(t)
        out = torch.empty(n, dtype=torch.float64, device=dev)
        step = max(1, self.chunk_evals // b)
        lim_x, lim_y = float(self._w1), float(self._h1)
        for lo in range(0, n, step):
            hi = min(n, lo + step)
            ci, si = c[lo:hi, None], s[lo:hi, None]
            ex = gx[lo:hi, None] + (ci * bxt - si * byt)
            ey = gy[lo:hi, None] + (si * bxt + ci * byt)
            # int32 truncation lands in [0, W + 1) exactly for x in (-1, W + 1): the numba bounds test
            inside = (ex > -1.0) & (ex < lim_x) & (ey > -1.0) & (ey < lim_y)
            ix = torch.where(inside, ex, 0.0).to(torch.int64)  # truncation toward zero, as int32() in numba
            iy = torch.where(inside, ey, 0.0).to(torch.int64)
            vals = self._flat[iy * self._w1 + ix]
            if self.coded:
                out[lo:hi] = torch.where(inside, vals, 0).sum(dim=1, dtype=torch.int64).to(torch.float64)
            else:
                vals = torch.where(inside, vals, torch.tensor(float(tail[0]), dtype=torch.float32, device=dev))
                out[lo:hi] = vals.sum(dim=1, dtype=torch.float64)
        res = out.cpu().numpy()
        if self.coded:
            lo_v, step_v = float(tail[0]), float(tail[1])
            return float(b) * lo_v + step_v * res
        return res
