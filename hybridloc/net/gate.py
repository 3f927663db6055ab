"""Percentile gate on the network's uncertainties (seed paper section 3.4, DESIGN.md 4.1).

A gate at percentile P keeps a prediction when u_p <= t_p(P) and u_q <= t_q(P), where t(P) is the
P-th percentile (``numpy.percentile``, linear interpolation) of u_p / u_q over the validation split.
P = 100 keeps everything (no threshold), as the paper's "100 % th." column. Each threshold alone
keeps about P % of validation frames; both together keep between 2P − 100 % and P %.
The seed paper instead takes the percentiles over the test set itself (:func:`percentile_thresholds`
on the test uncertainties); the evaluation reports both protocols.

``RUN/gate.json``::

    {"fitted_on": "val", "n_frames": N, "u_p_unit": "m^2", "u_q_unit": "1 (≈ rad^2)",
     "thresholds": {"100": {"u_p": null, "u_q": null}, "90": {"u_p": .., "u_q": ..}, "80": .., "70": ..}}
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.errors import CheckpointError, ConfigError, InputError
from hybridloc.io_utils import atomic_write_text

__all__ = ["Gate", "percentile_thresholds", "fit_gate_file", "PERCENTILES"]

PERCENTILES = (100, 90, 80, 70)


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
    """Thresholds u_p_max (m²) and u_q_max at one percentile. accept(pred) -> bool."""

    u_p_max: float
    u_q_max: float
    percentile: int = 70

    def accept(self, pred) -> bool:
        """True when both of ``pred``'s uncertainties (a Prediction) are within the thresholds."""
        return bool(pred.u_p <= self.u_p_max and pred.u_q <= self.u_q_max)

    def accept_arrays(self, u_p, u_q) -> np.ndarray:
        """(N,) bool for arrays of uncertainties."""
        return (np.asarray(u_p) <= self.u_p_max) & (np.asarray(u_q) <= self.u_q_max)

    @classmethod
    def fit(cls, u_p, u_q, percentile: int = 70) -> Gate:
        tp = percentile_thresholds(u_p, (percentile,))[percentile]
        tq = percentile_thresholds(u_q, (percentile,))[percentile]
        return cls(tp, tq, int(percentile))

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
            return cls(inf if t["u_p"] is None else float(t["u_p"]), inf if t["u_q"] is None else float(t["u_q"]),
                       int(percentile))
        except (KeyError, TypeError, ValueError) as e:
            raise CheckpointError(f"{path}: corrupt thresholds for percentile {key} ({type(e).__name__}: {e})"
                                  ) from None


def fit_gate_file(run_dir, u_p, u_q, percentiles=PERCENTILES, fitted_on: str = "val") -> Path:
    """Fit the thresholds on validation uncertainties and write RUN/gate.json atomically."""
    tp = percentile_thresholds(u_p, percentiles)
    tq = percentile_thresholds(u_q, percentiles)

    def enc(v):
        return None if not np.isfinite(v) else float(v)

    d = {"fitted_on": fitted_on, "n_frames": int(np.asarray(u_p).size), "u_p_unit": "m^2",
         "u_q_unit": "1 (approx. rad^2 of heading)",
         "thresholds": {str(p): {"u_p": enc(tp[p]), "u_q": enc(tq[p])} for p in percentiles}}
    return atomic_write_text(Path(run_dir) / "gate.json", json.dumps(d, indent=2) + "\n")
