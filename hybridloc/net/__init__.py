"""The uncertainty-aware FusionLoc network (the only package that imports torch).

``from hybridloc.net import Predictor, Prediction, ModePrediction, Gate``; training in :mod:`hybridloc.net.train`;
the mixture of K poses (``model.modes``) in docs/network_modes.md.
The torch-free parts (:mod:`~hybridloc.net.params`, :mod:`~hybridloc.net.gate`, :mod:`~hybridloc.net.prediction`,
:mod:`~hybridloc.net.mixture`, and the ONNX runtime path: :mod:`~hybridloc.net.onnx_predictor`,
:mod:`~hybridloc.net.runtime`, :mod:`~hybridloc.net.inputs`, :mod:`~hybridloc.net.moments`) import without torch:
the names below are loaded on first use.
"""

from __future__ import annotations

import importlib

__all__ = ["Predictor", "OnnxPredictor", "Prediction", "ModePrediction", "Gate", "load_predictor"]

_WHERE = {"Predictor": "hybridloc.net.predictor", "Prediction": "hybridloc.net.prediction",
          "OnnxPredictor": "hybridloc.net.onnx_predictor", "load_predictor": "hybridloc.net.runtime",
          "ModePrediction": "hybridloc.net.prediction",
          "Gate": "hybridloc.net.gate"}


def __getattr__(name: str):
    if name in _WHERE:
        return getattr(importlib.import_module(_WHERE[name]), name)
    raise AttributeError(f"module 'hybridloc.net' has no attribute {name!r}")
