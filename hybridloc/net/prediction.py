"""What the predictor returns for one frame: :class:`Prediction` (the top-weight mode's fields, as before
issue 16) with every mode of the mixture in ``modes`` (:class:`ModePrediction`). Torch-free.

Units (as :mod:`hybridloc.net.predictor` explains): pose (3,) x, y (m), θ (rad, wrapped to (−π, π]);
u_p (m², trace of the 2×2 position covariance); u_q (dimensionless, ≈ rad² of heading);
heading_var_rad2 = u_q; weight in [0, 1], the mixture weights of a frame summing to 1.

A network with one mode (K = 1) gives ``modes`` = one ModePrediction equal to the top fields with
weight 1.0. A hand-made ``Prediction(pose, u_p, …, heading_var_rad2)`` (tests, wrappers) gets the same:
``modes`` defaults to that one mode. The top fields and ``modes[top_mode]`` are copies: code that edits
one (fault injection) edits both, or builds a new Prediction.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hybridloc.errors import InputError

__all__ = ["ModePrediction", "Prediction", "UNCERTAINTY_FIELDS", "select_top"]

UNCERTAINTY_FIELDS = ("u_p", "u_q", "u_p_epistemic", "u_p_aleatoric", "u_q_epistemic", "u_q_aleatoric",
                      "heading_var_rad2")


@dataclass
class ModePrediction:
    """One mode of a frame's mixture: pose (3,), the uncertainties of :class:`Prediction` and its weight."""

    pose: np.ndarray
    u_p: float
    u_q: float
    u_p_epistemic: float
    u_p_aleatoric: float
    u_q_epistemic: float
    u_q_aleatoric: float
    heading_var_rad2: float
    weight: float = 1.0


@dataclass
class Prediction:
    """One network output: the top-weight mode's pose and uncertainties, and all modes (see module docstring).

    ``modes`` (tuple of K ModePrediction, in the network's output-slot order); ``top_mode`` the index of the
    mode the top fields copy (highest finite weight among modes with a finite pose).
    """

    pose: np.ndarray
    u_p: float
    u_q: float
    u_p_epistemic: float
    u_p_aleatoric: float
    u_q_epistemic: float
    u_q_aleatoric: float
    heading_var_rad2: float
    modes: tuple = field(default=())
    top_mode: int = 0

    def __post_init__(self):
        if not self.modes:
            self.modes = (ModePrediction(np.array(self.pose, dtype=np.float64, copy=True),
                                         *(getattr(self, k) for k in UNCERTAINTY_FIELDS), weight=1.0),)
            self.top_mode = 0
        else:
            self.modes = tuple(self.modes)

    @property
    def weights(self) -> np.ndarray:
        """(K,) mixture weights in slot order."""
        return np.array([m.weight for m in self.modes], dtype=np.float64)

    @classmethod
    def from_modes(cls, modes, top_mode: int) -> Prediction:
        """A Prediction whose top fields copy ``modes[top_mode]``."""
        m = modes[top_mode]
        return cls(np.array(m.pose, dtype=np.float64, copy=True), *(getattr(m, k) for k in UNCERTAINTY_FIELDS),
                   modes=tuple(modes), top_mode=int(top_mode))


def select_top(mode_pose, mode_weight) -> np.ndarray:
    """Index (N,) of each frame's top mode: the highest finite weight among the modes with a finite pose;
    when no such mode has a finite weight, the first mode with a finite pose; 0 when none has one.

    Args: mode_pose (N, K, 3), mode_weight (N, K).
    """
    pose, w = np.asarray(mode_pose, dtype=np.float64), np.asarray(mode_weight, dtype=np.float64)
    if pose.ndim != 3 or pose.shape[2] != 3 or w.shape != pose.shape[:2]:
        raise InputError(f"select_top: expected mode_pose (N, K, 3) and mode_weight (N, K), got {pose.shape}, "
                         f"{w.shape}")
    ok = np.all(np.isfinite(pose), axis=2)
    score = np.where(ok & np.isfinite(w), w, -np.inf)
    top = np.argmax(score, axis=1)
    none = ~np.isfinite(score.max(axis=1, initial=-np.inf))
    top[none] = np.argmax(ok[none], axis=1)
    return top.astype(np.int64)
