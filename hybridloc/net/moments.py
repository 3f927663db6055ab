"""From T MC-dropout samples to predictions, without torch (shared by both predictors).

- :func:`moments` turns T samples into p*, q*, u_p, u_q and their parts (the paper's eq. for the total
  variance: epistemic = the variance of the T means summed over the 2 components, aleatoric = the mean of
  exp(log-variance)); :func:`mixture_moments` does it per mode slot of a mixture head (K > 1) and adds the
  weights, 1/T Σ_t softmax(logits_t). :func:`hybridloc.net.mc_dropout.mc_moments` is the same on tensors.
- :func:`new_arrays`, :func:`store_moments`, :func:`finish_arrays` fill the arrays of ``predict_arrays``
  (normalized units → metres and radians, the top mode chosen), :func:`predictions` makes the
  :class:`~hybridloc.net.prediction.Prediction` objects of ``predict_batch``.
"""

from __future__ import annotations

import numpy as np

from hybridloc.errors import InputError
from hybridloc.geometry import wrap_angle
from hybridloc.net.prediction import UNCERTAINTY_FIELDS, ModePrediction, Prediction, select_top

__all__ = ["U_KEYS", "moments", "mixture_moments", "new_arrays", "store_moments", "finish_arrays", "predictions"]

U_KEYS = ("u_p", "u_q", "u_p_epistemic", "u_p_aleatoric", "u_q_epistemic", "u_q_aleatoric")


def moments(p_t, s_p_t, q_t, s_q_t) -> dict:
    """Moments of T samples (axis 0): p_t (T, N, 2), s_p_t (T, N), q_t (T, N, 2), s_q_t (T, N) (any float
    arrays) → float64 arrays p_star, q_star (N, 2) and u_p, u_p_epistemic, u_p_aleatoric, u_q, u_q_epistemic,
    u_q_aleatoric (N,), in the units of the inputs."""
    out = {}
    for name, x, s in (("p", p_t, s_p_t), ("q", q_t, s_q_t)):
        x = np.asarray(x, dtype=np.float64)
        mean = x.mean(0)
        epi = np.maximum(((x - mean) ** 2).mean(0).sum(-1), 0.0)
        ale = np.exp(np.asarray(s, dtype=np.float64)).mean(0)
        out[f"{name}_star"] = mean
        out[f"u_{name}_epistemic"] = epi
        out[f"u_{name}_aleatoric"] = ale
        out[f"u_{name}"] = epi + ale
    return out


def mixture_moments(p_t, s_p_t, q_t, s_q_t, logits_t) -> dict:
    """Per-mode moments of T samples of a mixture head (axis 0 = sample, axis 2 = mode slot): p_t (T, N, K, 2),
    s_p_t (T, N, K), q_t (T, N, K, 2), s_q_t (T, N, K), logits_t (T, N, K) → :func:`moments` of each slot
    ((N, K, 2) and (N, K)) plus weight (N, K) = 1/T Σ_t softmax(logits_t) (NaN logits give NaN weights)."""
    p_t, s_p_t, q_t, s_q_t, logits_t = (np.asarray(a, dtype=np.float64) for a in (p_t, s_p_t, q_t, s_q_t, logits_t))
    if p_t.ndim != 4 or p_t.shape[-1] != 2:
        raise InputError(f"mc_mixture_moments: p_t expected (T, N, K, 2), got {tuple(p_t.shape)}")
    t, n, k = p_t.shape[:3]
    for name, a, shape in (("q_t", q_t, (t, n, k, 2)), ("s_p_t", s_p_t, (t, n, k)), ("s_q_t", s_q_t, (t, n, k)),
                           ("logits_t", logits_t, (t, n, k))):
        if tuple(a.shape) != shape:
            raise InputError(f"mc_mixture_moments: {name} expected {shape}, got {tuple(a.shape)}")
    flat = moments(p_t.reshape(t, n * k, 2), s_p_t.reshape(t, n * k), q_t.reshape(t, n * k, 2),
                   s_q_t.reshape(t, n * k))
    out = {key: v.reshape(n, k, *v.shape[1:]) for key, v in flat.items()}
    with np.errstate(invalid="ignore", over="ignore"):
        e = np.exp(logits_t - logits_t.max(-1, keepdims=True))
        out["weight"] = (e / e.sum(-1, keepdims=True)).mean(0)
    return out


def new_arrays(n: int, k: int) -> dict:
    """Empty per-mode arrays of ``predict_arrays`` for n frames and k modes (weights 1)."""
    res = {f"mode_{f}": np.empty((n, k)) for f in U_KEYS}
    res["mode_pose"] = np.empty((n, k, 3))
    res["mode_weight"] = np.ones((n, k))
    return res


def store_moments(samples, res: dict, sl: slice, scale: float, center) -> None:
    """Moments of one batch's T samples (p, s_p, q, s_q[, logits]: arrays or CPU tensors in normalized units)
    into the mode arrays of ``res`` at rows ``sl``: positions × scale + center (m), u_p × scale² (m²), the
    heading atan2 of q* (rad, wrapped)."""
    if len(samples) == 4:  # K = 1: the paper's moments, one mode of weight 1
        m = {key: v[:, None] for key, v in moments(*samples).items()}
    else:
        m = mixture_moments(*samples)
        res["mode_weight"][sl] = m["weight"]
    res["mode_pose"][sl, :, :2] = m["p_star"] * float(scale) + np.asarray(center, dtype=np.float64)
    q = m["q_star"]
    res["mode_pose"][sl, :, 2] = wrap_angle(np.arctan2(q[..., 1], q[..., 0]))
    s2 = float(scale) ** 2
    for key in U_KEYS:
        res[f"mode_{key}"][sl] = m[key] * s2 if key.startswith("u_p") else m[key]


def finish_arrays(res: dict, k: int) -> dict:
    """Complete ``res`` after every batch: heading variance, the top mode (N,) and its fields; InputError when
    a frame has no finite pose (corrupt weights or input)."""
    n = res["mode_pose"].shape[0]
    res["mode_heading_var_rad2"] = res["mode_u_q"].copy()
    finite = np.all(np.isfinite(res["mode_pose"]), axis=2)
    if not np.all(finite.any(axis=1) if k > 1 else finite):
        raise InputError("network produced a non-finite pose (corrupt weights or input)")
    top = np.zeros(n, dtype=np.int64) if k == 1 else select_top(res["mode_pose"], res["mode_weight"])
    res["top_mode"] = top
    rows = np.arange(n)
    res["pose"] = res["mode_pose"][rows, top]
    for f in UNCERTAINTY_FIELDS:
        res[f] = res[f"mode_{f}"][rows, top]
    return res


def predictions(a: dict, k: int) -> list[Prediction]:
    """The :class:`Prediction` of every frame of the arrays ``a`` of ``predict_arrays`` (k modes)."""
    out = []
    for i in range(a["pose"].shape[0]):
        modes = tuple(ModePrediction(a["mode_pose"][i, j].copy(), *(float(a[f"mode_{f}"][i, j])
                                                                     for f in UNCERTAINTY_FIELDS),
                                     weight=float(a["mode_weight"][i, j])) for j in range(k))
        out.append(Prediction(a["pose"][i].copy(), *(float(a[f][i]) for f in UNCERTAINTY_FIELDS), modes=modes,
                              top_mode=int(a["top_mode"][i])))
    return out
