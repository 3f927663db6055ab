"""hybridloc: Monte Carlo localization joined with an uncertainty-aware pose network.

Import the parts you need: ``hybridloc.mcl`` works without torch; only ``hybridloc.net`` (and
what builds on it) imports torch.
"""

from hybridloc import kernelcache
from hybridloc.errors import HybridlocError

kernelcache.refresh()  # numba's cache misses edits to inlined helpers of other files: clear it when a source changed

__all__ = ["HybridlocError", "__version__"]
__version__ = "0.1.0"
