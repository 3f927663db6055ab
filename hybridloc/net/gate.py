"""Percentile gate on the network's uncertainties (seed paper section 3.4, DESIGN.md 4.1).

A gate at percentile P keeps a prediction when u_p <= t_p(P) and u_q <= t_q(P), where t(P) is the
P-th percentile (``numpy.percentile``, linear interpolation) of u_p / u_q over the validation split.
P = 100 keeps everything (no threshold), as the paper's "100 % th." column. Each threshold alone
keeps about P % of validation frames; both together keep between 2P − 100 % and P %.
The seed paper instead takes the percentiles over the test set itself (:func:`percentile_thresholds`
on the test uncertainties); the evaluation reports both protocols.

Per mode (a mixture network, K > 1, docs/network_modes.md): mode k of a prediction is accepted when
u_p,k <= t_p, u_q,k <= t_q and its weight >= ``weight_floor``; the thresholds are fitted on the
validation uncertainties of the top-weight mode (for K = 1, the only mode: as before). ``accept`` is
True when any mode is accepted; ``accepted_modes`` lists them, highest weight first. A NaN weight or
uncertainty is never accepted. For a one-mode prediction both reduce to the rule above (the weight,
1.0, always clears a floor <= 1).

``RUN/gate.json``::

    {"fitted_on": "val", "fitted_on_mode": "top", "n_frames": N, "u_p_unit": "m^2", "u_q_unit": "1 (≈ rad^2)",
     "weight_floor": 0.1,
     "thresholds": {"100": {"u_p": null, "u_q": null}, "90": {"u_p": .., "u_q": ..}, "80": .., "70": ..}}

Files written before the floor existed have no ``weight_floor``: they load with floor 0.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.errors import CheckpointError, ConfigError, InputError
from hybridloc.io_utils import atomic_write_text

__all__ = ["Gate", "percentile_thresholds", "fit_gate_file", "PERCENTILES", "DEFAULT_WEIGHT_FLOOR"]

PERCENTILES = (100, 90, 80, 70)
#: a mode below this mixture weight is not accepted (K > 1): a tenth of the frame's probability mass;
#: for K <= 8 it is below the uniform weight 1/K, so it only drops modes the network itself discounts
DEFAULT_WEIGHT_FLOOR = 0.1


def percentile_thresholds(u: np.ndarray, percentiles=PERCENTILES) -> dict[int, float]:
    """{P: P-th percentile of u} (inf for P = 100: no rejection). u (N,) finite, N >= 1."""
    u = np.asarray(u, dtype=np.float64)
    if u.ndim != 1 or u.size == 0 or not np.all(np.isfinite(u)):
        raise InputError(f"percentile_thresholds: expected a non-empty finite 1-D array, got shape {u.shape}")
    out = {}
    for p in percentiles:
        if not 0 < p <= 100:
            raise ConfigError(f"percentile must be in (0, 100], got {p}")
        out[int(p)] = float("inf") if p == 100 else float(np.percentile(u, p))
    return out


@dataclass
class Gate:
    """Thresholds u_p_max (m²) and u_q_max at one percentile, and the mixture-weight floor (0..1).
    accept(pred) -> bool, accepted_modes(pred) -> tuple of mode indices."""

    u_p_max: float
    u_q_max: float
    percentile: int = 70
    weight_floor: float = DEFAULT_WEIGHT_FLOOR

    def __post_init__(self):
        if not 0.0 <= float(self.weight_floor) <= 1.0:
            raise ConfigError(f"gate weight_floor must be in [0, 1], got {self.weight_floor}")

    def _ok(self, u_p, u_q) -> bool:
        return bool(u_p <= self.u_p_max and u_q <= self.u_q_max)

    def accept(self, pred) -> bool:
        """True when any mode of ``pred`` (a Prediction) is accepted; for a one-mode prediction, when both of
        its uncertainties are within the thresholds."""
        modes = getattr(pred, "modes", ())
        if len(modes) <= 1:
            return self._ok(pred.u_p, pred.u_q)
        return bool(self.accepted_modes(pred))

    def accepted_modes(self, pred) -> tuple[int, ...]:
        """Indices into ``pred.modes`` of the accepted modes, highest weight first (ties: lower index first).
        A one-mode prediction gives (0,) or () by the top fields, as :meth:`accept`."""
        modes = getattr(pred, "modes", ())
        if len(modes) <= 1:
            return (0,) if self._ok(pred.u_p, pred.u_q) else ()
        ok = [k for k, m in enumerate(modes) if self._ok(m.u_p, m.u_q) and m.weight >= self.weight_floor]
        return tuple(sorted(ok, key=lambda k: (-modes[k].weight, k)))

    def accept_arrays(self, u_p, u_q) -> np.ndarray:
        """(N,) bool for arrays of uncertainties."""
        return (np.asarray(u_p) <= self.u_p_max) & (np.asarray(u_q) <= self.u_q_max)

    def accept_mode_arrays(self, u_p, u_q, weight) -> np.ndarray:
        """(N, K) bool: mode k of frame i accepted. u_p, u_q, weight (N, K) (a K = 1 network: weight 1)."""
        u_p, u_q, w = np.asarray(u_p), np.asarray(u_q), np.asarray(weight)
        if u_p.ndim != 2 or u_q.shape != u_p.shape or w.shape != u_p.shape:
            raise InputError(f"accept_mode_arrays: expected three (N, K) arrays, got {u_p.shape}, {u_q.shape}, "
                             f"{w.shape}")
        return self.accept_arrays(u_p, u_q) & (w >= self.weight_floor)

    @classmethod
    def fit(cls, u_p, u_q, percentile: int = 70, weight_floor: float = DEFAULT_WEIGHT_FLOOR) -> Gate:
        """Thresholds at ``percentile`` of u_p, u_q (N,) (the top mode's, validation split)."""
        tp = percentile_thresholds(u_p, (percentile,))[percentile]
        tq = percentile_thresholds(u_q, (percentile,))[percentile]
        return cls(tp, tq, int(percentile), float(weight_floor))

    @classmethod
    def load(cls, run_dir, percentile: int = 70) -> Gate:
        """Gate from RUN/gate.json (CheckpointError if missing/corrupt, ConfigError for an unknown percentile)."""
        path = Path(run_dir) / "gate.json"
        if not path.is_file():
            raise CheckpointError(f"{path}: no gate file (train the run to the end or run `hybridloc train` again)")
        try:
            d = json.loads(path.read_text())
            th = d["thresholds"]
        except (ValueError, KeyError, TypeError) as e:
            raise CheckpointError(f"{path}: corrupt gate file ({e})") from None
        if not isinstance(th, dict):
            raise CheckpointError(f"{path}: corrupt gate file ('thresholds' is not a mapping)")
        key = str(int(percentile))
        if key not in th:
            raise ConfigError(f"{path}: no thresholds for percentile {percentile}; available {sorted(th)}")
        t = th[key]
        inf = float("inf")
        try:
            tp = inf if t["u_p"] is None else float(t["u_p"])
            tq = inf if t["u_q"] is None else float(t["u_q"])
        except (KeyError, TypeError, ValueError) as e:
            raise CheckpointError(f"{path}: corrupt thresholds for percentile {key} ({type(e).__name__}: {e})"
                                  ) from None
        floor = d.get("weight_floor", 0.0)
        if isinstance(floor, bool) or not isinstance(floor, (int, float)) or not 0.0 <= floor <= 1.0:
            raise CheckpointError(f"{path}: corrupt gate file (weight_floor {floor!r} is not a number in [0, 1])")
        return cls(tp, tq, int(percentile), float(floor))


def fit_gate_file(run_dir, u_p, u_q, percentiles=PERCENTILES, fitted_on: str = "val",
                  weight_floor: float = DEFAULT_WEIGHT_FLOOR) -> Path:
    """Fit the thresholds on validation uncertainties u_p, u_q (N,) of the top mode and write RUN/gate.json
    atomically, with the mixture-weight floor."""
    if not 0.0 <= weight_floor <= 1.0:
        raise ConfigError(f"weight_floor must be in [0, 1], got {weight_floor}")
    tp = percentile_thresholds(u_p, percentiles)
    tq = percentile_thresholds(u_q, percentiles)

    def enc(v):
        return None if not np.isfinite(v) else float(v)

    d = {"fitted_on": fitted_on, "fitted_on_mode": "top", "n_frames": int(np.asarray(u_p).size), "u_p_unit": "m^2",
         "u_q_unit": "1 (approx. rad^2 of heading)", "weight_floor": float(weight_floor),
         "thresholds": {str(p): {"u_p": enc(tp[p]), "u_q": enc(tq[p])} for p in percentiles}}
    return atomic_write_text(Path(run_dir) / "gate.json", json.dumps(d, indent=2) + "\n")
