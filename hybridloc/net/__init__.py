"""The uncertainty-aware FusionLoc network (the only package that imports torch).

``from hybridloc.net import Predictor, Prediction, ModePrediction, Gate``; training in :mod:`hybridloc.net.train`;
the mixture of K poses (``model.modes``) in docs/network_modes.md.
The torch-free parts (:mod:`~hybridloc.net.params`, :mod:`~hybridloc.net.gate`, :mod:`~hybridloc.net.prediction`,
:mod:`~hybridloc.net.mixture`) import without torch:
the names below are loaded on first use.
"""

from __future__ import annotations

import importlib

__all__ = ["Predictor", "Prediction", "ModePrediction", "Gate"]

_WHERE = {"Predictor": "hybridloc.net.predictor", "Prediction": "hybridloc.net.prediction",
          "ModePrediction": "hybridloc.net.prediction",
          "Gate": "hybridloc.net.gate"}


def __getattr__(name: str):
    if name in _WHERE:
        return getattr(importlib.import_module(_WHERE[name]), name)
    raise AttributeError(f"module 'hybridloc.net' has no attribute {name!r}")
