"""The uncertainty-aware FusionLoc network (the only package that imports torch).

``from hybridloc.net import Predictor, Prediction, Gate``; training in :mod:`hybridloc.net.train`.
"""

from hybridloc.net.gate import Gate
from hybridloc.net.predictor import Prediction, Predictor

__all__ = ["Predictor", "Prediction", "Gate"]
