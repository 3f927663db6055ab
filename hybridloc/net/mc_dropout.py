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
"""

from __future__ import annotations

import contextlib

import torch
from torch import nn

from hybridloc.net.model import FusionLocNet, MaskedDropout, NetOutput

__all__ = ["mc_dropout_mode", "sample_cached", "sample_naive", "mc_moments", "draw_masks"]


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
def sample_cached(model: FusionLocNet, image, scan, masks: torch.Tensor) -> NetOutput:
    """T MC-dropout samples with the encoders run once: outputs with leading dims (T, N)."""
    with mc_dropout_mode(model):
        z = model.encode(image, scan)  # N, Z
        return model.heads(model.dropout(z.unsqueeze(0).expand(masks.shape[0], -1, -1), masks))


@torch.no_grad()
def sample_naive(model: FusionLocNet, image, scan, masks: torch.Tensor) -> NetOutput:
    """Reference: T full forward passes, pass t with masks[t]. Same output layout as sample_cached."""
    outs = []
    with mc_dropout_mode(model):
        for t in range(masks.shape[0]):
            outs.append(model(image, scan, masks[t]))
    return NetOutput(*(torch.stack([o[i] for o in outs]) for i in range(4)))


def mc_moments(p_t, s_p_t, q_t, s_q_t) -> dict:
    """Moments of T samples (dim 0).

    Args: p_t (T, N, 2), s_p_t (T, N), q_t (T, N, 2), s_q_t (T, N) (any float tensors/arrays).
    Returns dict of tensors: p_star (N,2), q_star (N,2), u_p, u_p_epistemic, u_p_aleatoric,
    u_q, u_q_epistemic, u_q_aleatoric (each (N,)), all in the units of the inputs.
    """
    p_t, s_p_t, q_t, s_q_t = (torch.as_tensor(a, dtype=torch.float64) for a in (p_t, s_p_t, q_t, s_q_t))
    out = {}
    for name, x, s in (("p", p_t, s_p_t), ("q", q_t, s_q_t)):
        mean = x.mean(0)
        epi = ((x - mean) ** 2).mean(0).sum(-1).clamp_min(0.0)
        ale = torch.exp(s).mean(0)
        out[f"{name}_star"] = mean
        out[f"u_{name}_epistemic"] = epi
        out[f"u_{name}_aleatoric"] = ale
        out[f"u_{name}"] = epi + ale
    return out
