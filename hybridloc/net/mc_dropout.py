"""MC dropout (seed paper section 3.3): mode switching, cached sampling, and the moment formulas.

- :func:`mc_dropout_mode` puts the model in eval mode and only its dropout modules in train mode,
  restoring every module's previous mode on exit (BatchNorm keeps its running statistics).
- :func:`sample_cached` runs the encoders once and the dropout + heads T times, batched.
- :func:`sample_naive` runs T full forward passes (the reference the cached path is tested against).
- :func:`mc_moments` turns T samples into p*, q*, u_p, u_q and their parts:

      p* = 1/T Σ p̂_t,   u_p = 1/T Σ_t Σ_k (p̂_t,k − p*_k)²  +  1/T Σ_t exp(s_p,t)
                               └──── epistemic ────┘       └──── aleatoric ───┘

  The epistemic term is the paper's 1/T Σ [p̂_t² − (p*)²] summed over the two components, computed
  as a mean of squared deviations (never E[x²] − E[x]², which can go negative), clamped at 0. The
  same for q = [cos θ, sin θ]. Because the paper's loss fits exp(s) to ‖p − p̂‖² (both components
  together), both terms are "total over components" variances and add up.
- :func:`mc_mixture_moments` does the same per mode of a mixture head (K > 1): mode k of sample t is
  output slot k of that sample (the slots are fixed outputs of the heads, so a mode keeps its identity
  across dropout samples and no matching is needed); its moments are :func:`mc_moments` of slot k, and
  its weight is the mean over the T samples of its softmax weight.
"""

from __future__ import annotations

import contextlib

import torch
from torch import nn

from hybridloc.errors import InputError
from hybridloc.net.model import FusionLocNet, MaskedDropout, MixtureOutput, NetOutput
from hybridloc.net.moments import mixture_moments, moments

__all__ = ["mc_dropout_mode", "sample_cached", "sample_naive", "mc_moments", "mc_mixture_moments", "draw_masks",
           "as_mixture"]


@contextlib.contextmanager
def mc_dropout_mode(model: nn.Module):
    """Eval mode everywhere except dropout modules (train mode); previous modes restored on exit."""
    saved = [(m, m.training) for m in model.modules()]
    try:
        model.eval()
        for m in model.modules():
            if isinstance(m, (MaskedDropout, nn.Dropout)):
                m.train(True)
        yield model
    finally:
        for m, was in saved:
            m.training = was


def draw_masks(model: FusionLocNet, t: int, n: int, generator: torch.Generator | None) -> torch.Tensor:
    """Keep-masks (T, N, z_dim) for T MC samples of N frames, drawn from ``generator``."""
    return model.dropout.sample_mask((t, n, model.z_dim), generator)


@torch.no_grad()
def sample_cached(model: FusionLocNet, image, scan, masks: torch.Tensor) -> NetOutput | MixtureOutput:
    """T MC-dropout samples with the encoders run once: outputs with leading dims (T, N). masks (T, N, z_dim)."""
    if masks.ndim != 3 or masks.shape[2] != model.z_dim:
        raise InputError(f"sample_cached: masks expected (T, N, {model.z_dim}), got {tuple(masks.shape)}")
    with mc_dropout_mode(model):
        z = model.encode(image, scan)  # N, Z
        return model.heads(model.dropout(z.unsqueeze(0).expand(masks.shape[0], -1, -1), masks))


@torch.no_grad()
def sample_naive(model: FusionLocNet, image, scan, masks: torch.Tensor) -> NetOutput | MixtureOutput:
    """Reference: T full forward passes, pass t with masks[t] (T, N, z_dim). Same output layout as sample_cached."""
    outs = []
    with mc_dropout_mode(model):
        for t in range(masks.shape[0]):
            outs.append(model(image, scan, masks[t]))
    return type(outs[0])(*(torch.stack([o[i] for o in outs]) for i in range(len(outs[0]))))


def _numpy64(a):
    return (a.detach().cpu() if isinstance(a, torch.Tensor) else torch.as_tensor(a)).to(torch.float64).numpy()


def mc_moments(p_t, s_p_t, q_t, s_q_t) -> dict:
    """Moments of T samples (dim 0): :func:`hybridloc.net.moments.moments` (the one implementation, NumPy) on
    tensors.

    Args: p_t (T, N, 2), s_p_t (T, N), q_t (T, N, 2), s_q_t (T, N) (any float tensors/arrays).
    Returns dict of float64 tensors: p_star (N,2), q_star (N,2), u_p, u_p_epistemic, u_p_aleatoric,
    u_q, u_q_epistemic, u_q_aleatoric (each (N,)), all in the units of the inputs.
    """
    return {k: torch.from_numpy(v) for k, v in moments(*(_numpy64(a) for a in (p_t, s_p_t, q_t, s_q_t))).items()}


def as_mixture(out) -> MixtureOutput:
    """A :class:`NetOutput` (leading dims L) as a one-mode :class:`MixtureOutput` (mode dim of size 1 after L,
    logits 0); a MixtureOutput is returned as it is."""
    if len(out) == 5:
        return MixtureOutput(*out)
    p, s_p, q, s_q = out
    return MixtureOutput(p.unsqueeze(-2), s_p.unsqueeze(-1), q.unsqueeze(-2), s_q.unsqueeze(-1),
                         torch.zeros_like(s_p).unsqueeze(-1))


def mc_mixture_moments(p_t, s_p_t, q_t, s_q_t, logits_t) -> dict:
    """Per-mode moments of T samples of a mixture head (dim 0 = sample, dim 2 = mode slot):
    :func:`hybridloc.net.moments.mixture_moments` on tensors.

    Args: p_t (T, N, K, 2), s_p_t (T, N, K), q_t (T, N, K, 2), s_q_t (T, N, K), logits_t (T, N, K).
    Returns dict of float64 tensors: p_star, q_star (N, K, 2); u_p, u_p_epistemic, u_p_aleatoric, u_q,
    u_q_epistemic, u_q_aleatoric (N, K), each :func:`mc_moments` of that mode's slot; weight (N, K) =
    1/T Σ_t softmax(logits_t) (sums to 1 over K; NaN logits give NaN weights, passed through).
    """
    args = (_numpy64(a) for a in (p_t, s_p_t, q_t, s_q_t, logits_t))
    return {k: torch.from_numpy(v) for k, v in mixture_moments(*args).items()}
