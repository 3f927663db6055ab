"""The seed paper's heteroscedastic loss (section 3.3) and its mixture-density form (issue 16).

Paper (K = 1)::

    L = 1/(2N) Σ_i [exp(−s_p,i) ‖p_i − p̂_i‖² + s_p,i] + 1/(2N) Σ_i [exp(−s_q,i) ‖q_i − q̂_i‖² + s_q,i]

with s = log σ² (one scalar per sample and branch, clamped in the model). During warm-up the
variance terms are dropped: L_warm = 1/(2N) Σ ‖p − p̂‖² + 1/(2N) Σ ‖q − q̂‖².

Mixture of K modes (weights π_k = softmax of the logits)::

    ℓ_k = −[½ e^{−s_p,k} ‖p − p̂_k‖² + ½ s_p,k] − [½ e^{−s_q,k} ‖q − q̂_k‖² + ½ s_q,k]
    L_mix = 1/N Σ_i −log Σ_k π_ik exp(ℓ_ik)          (log-sum-exp, stable)

For K = 1, π = 1 and L_mix is the paper's L term for term; :func:`mixture_nll` then calls
:func:`heteroscedastic_loss` itself, so K = 1 training is the paper's, bit for bit. Warm-up for
K > 1 is winner-takes-all: each frame trains only its closest mode (½‖p − p̂_k‖² + ½‖q − q̂_k‖², the
K = 1 warm-up term) and the weights learn which mode that was (cross-entropy); K = 1 gives L_warm.

Collapse guards (:func:`pose_loss`, docs/network_modes.md): after warm-up, β = ``train.mode_wta_weight``
× −ℓ_k* of each frame's closest mode k* (:func:`winner_takes_all_loss` with the log-variances) is added,
so every mode keeps learning its own frames with the paper's loss however small its responsibility;
optionally λ = ``train.mode_entropy_weight`` × :func:`usage_entropy` (entropy of the batch-mean weights)
is subtracted.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from hybridloc.errors import InputError

__all__ = ["heteroscedastic_loss", "mode_log_likelihoods", "mixture_nll_per_frame", "mixture_nll",
           "winner_takes_all_loss", "usage_entropy", "pose_loss"]


def _check(fn: str, items) -> None:
    for name, t, shape in items:
        if tuple(t.shape) != tuple(shape):
            raise InputError(f"{fn}: {name} expected shape {tuple(shape)}, got {tuple(t.shape)}")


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
    _check("heteroscedastic_loss", (("p_hat", p_hat, (n, 2)), ("q_hat", q_hat, (n, 2)), ("p", p, (n, 2)),
                                    ("q", q, (n, 2)), ("s_p", s_p, (n,)), ("s_q", s_q, (n,))))
    ep = ((p - p_hat) ** 2).sum(-1)
    eq = ((q - q_hat) ** 2).sum(-1)
    if not use_variance:
        return (ep.sum() + eq.sum()) / (2 * n)
    return ((torch.exp(-s_p) * ep + s_p).sum() + (torch.exp(-s_q) * eq + s_q).sum()) / (2 * n)


def _check_mixture(fn: str, p_hat, s_p, q_hat, s_q, logits, p, q) -> tuple[int, int]:
    if p_hat.ndim != 3:
        raise InputError(f"{fn}: p_hat expected shape (N, K, 2), got {tuple(p_hat.shape)}")
    n, k = p_hat.shape[:2]
    items = [("p_hat", p_hat, (n, k, 2)), ("q_hat", q_hat, (n, k, 2)), ("p", p, (n, 2)), ("q", q, (n, 2))]
    items += [(name, t, (n, k)) for name, t in (("s_p", s_p), ("s_q", s_q), ("logits", logits)) if t is not None]
    _check(fn, items)
    return n, k


def mode_log_likelihoods(p_hat, s_p, q_hat, s_q, p, q) -> torch.Tensor:
    """ℓ (N, K): the per-mode term of the paper's loss, negated (module docstring).

    Args: p_hat (N, K, 2), q_hat (N, K, 2) mode means (normalized units, [cos θ, sin θ]); s_p (N, K),
    s_q (N, K) log-variances; p (N, 2), q (N, 2) targets.
    """
    _check_mixture("mode_log_likelihoods", p_hat, s_p, q_hat, s_q, None, p, q)
    ep = ((p[:, None] - p_hat) ** 2).sum(-1)
    eq = ((q[:, None] - q_hat) ** 2).sum(-1)
    return -(0.5 * torch.exp(-s_p) * ep + 0.5 * s_p) - (0.5 * torch.exp(-s_q) * eq + 0.5 * s_q)


def mixture_nll_per_frame(p_hat, s_p, q_hat, s_q, logits, p, q) -> torch.Tensor:
    """−log Σ_k π_k exp(ℓ_k) per frame (N,); shapes as :func:`mode_log_likelihoods`, logits (N, K)."""
    _check_mixture("mixture_nll_per_frame", p_hat, s_p, q_hat, s_q, logits, p, q)
    ll = mode_log_likelihoods(p_hat, s_p, q_hat, s_q, p, q)
    return -torch.logsumexp(F.log_softmax(logits, dim=-1) + ll, dim=-1)


def winner_takes_all_loss(p_hat, q_hat, logits, p, q, cross_entropy: bool = True, s_p=None,
                          s_q=None) -> torch.Tensor:
    """Winner-takes-all loss of a mixture (scalar). Each frame picks its closest mode k* (smallest
    ½‖p − p̂_k‖² + ½‖q − q̂_k‖²) and trains only that mode: on that squared distance (warm-up), or, given the
    log-variances s_p, s_q (N, K), on the paper's per-mode loss −ℓ_k* (:func:`mode_log_likelihoods`). Plus
    (``cross_entropy``) the cross-entropy of the weights (logits (N, K)) to k*.
    p_hat, q_hat (N, K, 2); p, q (N, 2)."""
    _check_mixture("winner_takes_all_loss", p_hat, s_p, q_hat, s_q, logits, p, q)
    e = 0.5 * ((p[:, None] - p_hat) ** 2).sum(-1) + 0.5 * ((q[:, None] - q_hat) ** 2).sum(-1)  # N, K
    best = e.detach().argmin(-1)
    if s_p is not None and s_q is not None:
        e = -mode_log_likelihoods(p_hat, s_p, q_hat, s_q, p, q)
    loss = e.gather(1, best[:, None]).mean()
    return loss + F.cross_entropy(logits, best) if cross_entropy else loss


def mixture_nll(p_hat, s_p, q_hat, s_q, logits, p, q, use_variance: bool = True) -> torch.Tensor:
    """The mixture loss of a batch (scalar): mean of :func:`mixture_nll_per_frame`, or the winner-takes-all
    warm-up (``use_variance=False``). Shapes as :func:`mixture_nll_per_frame`. For K = 1 it is
    :func:`heteroscedastic_loss` (same value; computed by it, so K = 1 training is unchanged)."""
    n, k = _check_mixture("mixture_nll", p_hat, s_p, q_hat, s_q, logits, p, q)
    if k == 1:
        return heteroscedastic_loss(p_hat[:, 0], s_p[:, 0], q_hat[:, 0], s_q[:, 0], p, q, use_variance)
    if not use_variance:
        return winner_takes_all_loss(p_hat, q_hat, logits, p, q)
    return mixture_nll_per_frame(p_hat, s_p, q_hat, s_q, logits, p, q).mean()


def usage_entropy(logits) -> torch.Tensor:
    """H(π̄) (nats, scalar in [0, log K]): entropy of the batch-mean mixture weights, π̄ = 1/N Σ_i softmax(logits_i).
    High when every mode takes some frames (it does not ask each frame to be uncertain). logits (N, K)."""
    if logits.ndim != 2 or logits.shape[0] == 0:
        raise InputError(f"usage_entropy: logits expected shape (N, K) with N >= 1, got {tuple(logits.shape)}")
    pbar = torch.softmax(logits, dim=-1).mean(0)
    return -(pbar * torch.log(pbar.clamp_min(1e-12))).sum()


def pose_loss(out, p, q, use_variance: bool = True, entropy_weight: float = 0.0,
              wta_weight: float = 0.0) -> torch.Tensor:
    """Training loss of a model output: the paper's loss for a :class:`~hybridloc.net.model.NetOutput`
    (K = 1); for a ``MixtureOutput`` the mixture NLL − ``entropy_weight`` · :func:`usage_entropy`, plus after
    warm-up ``wta_weight`` × the closest mode's paper loss −ℓ_k* (:func:`winner_takes_all_loss`, no
    cross-entropy). p (N, 2) normalized positions, q (N, 2) [cos θ, sin θ]."""
    if len(out) == 4:
        return heteroscedastic_loss(out[0], out[1], out[2], out[3], p, q, use_variance=use_variance)
    loss = mixture_nll(*out, p, q, use_variance=use_variance)
    if entropy_weight > 0:
        loss = loss - entropy_weight * usage_entropy(out[4])
    if use_variance and wta_weight > 0:
        loss = loss + wta_weight * winner_takes_all_loss(out[0], out[2], out[4], p, q, cross_entropy=False,
                                                         s_p=out[1], s_q=out[3])
    return loss
