"""hybridloc: Monte Carlo localization joined with an uncertainty-aware pose network.

Import the parts you need: ``hybridloc.mcl`` works without torch; only ``hybridloc.net`` (and
what builds on it) imports torch.
"""

from hybridloc.errors import HybridlocError

__all__ = ["HybridlocError", "__version__"]
__version__ = "0.1.0"
