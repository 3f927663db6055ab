"""The hybrid localizer: the uncertainty-gated network joined with Monte Carlo localization (no torch).

    from hybridloc.hybrid import HybridLocalizer, HybridParams, NetworkOutput

Modules, one policy each (DESIGN.md 4.3): :mod:`~hybridloc.hybrid.params` (the parameter sections),
:mod:`~hybridloc.hybrid.measurement` (network covariance and heavy-tailed likelihood),
:mod:`~hybridloc.hybrid.proposal` (mixture proposal, KDE prior, injection policy),
:mod:`~hybridloc.hybrid.recovery` (the switch check), :mod:`~hybridloc.hybrid.held` (a jump of the estimate
taken back), :mod:`~hybridloc.hybrid.status`, :mod:`~hybridloc.hybrid.report` (the step's estimate), and
:mod:`~hybridloc.hybrid.localizer` (``step()``, their composition). The lost detector is the MCL's
(:mod:`hybridloc.mcl.lost`).
"""

from hybridloc.hybrid.localizer import HybridEstimate, HybridLocalizer
from hybridloc.hybrid.measurement import NetworkOutput, heavy_tailed_loglik, prediction_covariance
from hybridloc.hybrid.params import (
    GateParams,
    HybridParams,
    InitParams,
    InjectionParams,
    MoveParams,
    NetworkUpdateParams,
    StatusParams,
    SwitchParams,
)
from hybridloc.hybrid.proposal import MixtureProposal, injection_fraction, log_kde_se2
from hybridloc.hybrid.recovery import Hypothesis, Switch, SwitchCheck
from hybridloc.hybrid.status import STATUSES, StatusMachine

__all__ = [
    "HybridLocalizer", "HybridEstimate", "HybridParams", "NetworkOutput",
    "GateParams", "InitParams", "NetworkUpdateParams", "InjectionParams", "SwitchParams", "MoveParams", "StatusParams",
    "prediction_covariance", "heavy_tailed_loglik", "MixtureProposal", "injection_fraction", "log_kde_se2",
    "Hypothesis", "Switch", "SwitchCheck", "StatusMachine", "STATUSES",
]
