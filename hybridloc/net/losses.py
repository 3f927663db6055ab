"""The seed paper's heteroscedastic loss (section 3.3)::

    L = 1/(2N) Σ_i [exp(−s_p,i) ‖p_i − p̂_i‖² + s_p,i] + 1/(2N) Σ_i [exp(−s_q,i) ‖q_i − q̂_i‖² + s_q,i]

with s = log σ² (one scalar per sample and branch, clamped in the model). During warm-up the
variance terms are dropped: L_warm = 1/(2N) Σ ‖p − p̂‖² + 1/(2N) Σ ‖q − q̂‖².
"""

from __future__ import annotations

import torch

from hybridloc.errors import InputError

__all__ = ["heteroscedastic_loss"]


def heteroscedastic_loss(p_hat, s_p, q_hat, s_q, p, q, use_variance: bool = True) -> torch.Tensor:
    """Loss of a batch.

    Args:
        p_hat (N, 2), q_hat (N, 2): predicted position (normalized units) and [cos θ, sin θ].
        s_p (N,), s_q (N,): predicted log-variances.
        p (N, 2), q (N, 2): targets.
        use_variance: False for the warm-up loss (s terms dropped, s gets no gradient).
    Returns: scalar tensor.
    """
    n = p_hat.shape[0]
    for name, t, shape in (("p_hat", p_hat, (n, 2)), ("q_hat", q_hat, (n, 2)), ("p", p, (n, 2)),
                           ("q", q, (n, 2)), ("s_p", s_p, (n,)), ("s_q", s_q, (n,))):
        if tuple(t.shape) != shape:
            raise InputError(f"heteroscedastic_loss: {name} expected shape {shape}, got {tuple(t.shape)}")
    ep = ((p - p_hat) ** 2).sum(-1)
    eq = ((q - q_hat) ** 2).sum(-1)
    if not use_variance:
        return (ep.sum() + eq.sum()) / (2 * n)
    return ((torch.exp(-s_p) * ep + s_p).sum() + (torch.exp(-s_q) * eq + s_q).sum()) / (2 * n)
