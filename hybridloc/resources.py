"""Where the shipped resources live: the ``maps/``, ``configs/`` and ``models/`` folders.

They sit in the root of the hybridloc source tree, beside the ``hybridloc`` package (an editable
install, ``pip install -e .``, as the README sets up). ``HYBRIDLOC_HOME`` names another root (a copy
of the repository's resource folders for a non-editable install or a deployment).

The public real logs the benchmarks and slow tests read (Intel, ACES, FR079, the Freiburg clinic) are
not shipped: :func:`real_data_path` finds them in ``$HYBRIDLOC_DATA`` or ``../shared/data`` beside the
source tree.
"""

from __future__ import annotations

import os
from pathlib import Path

from hybridloc.errors import ConfigError

__all__ = ["KINDS", "resource_root", "resource_path", "real_data_path"]

KINDS = ("maps", "configs", "models")


def resource_root() -> Path:
    """The folder that holds maps/, configs/ and models/: $HYBRIDLOC_HOME, else the source tree's root."""
    env = os.environ.get("HYBRIDLOC_HOME")
    return Path(env).expanduser() if env else Path(__file__).resolve().parent.parent


def resource_path(kind: str, name: str | None = None, must_exist: bool = True) -> Path:
    """The path of a shipped resource, e.g. ``resource_path("configs", "hybrid/default.yaml")``.

    Args:
        kind: one of :data:`KINDS`.
        name: a path inside that folder (None: the folder itself).
        must_exist: raise ConfigError naming the searched path when it does not exist.
    """
    if kind not in KINDS:
        raise ConfigError(f"resource kind {kind!r}: expected one of {KINDS}")
    p = resource_root() / kind if name is None else resource_root() / kind / name
    if must_exist and not p.exists():
        hint = "" if os.environ.get("HYBRIDLOC_HOME") else " (set HYBRIDLOC_HOME to a hybridloc checkout)"
        raise ConfigError(f"{p}: shipped resource not found{hint}")
    return p


def real_data_path(name: str | None = None, must_exist: bool = True) -> Path:
    """A public real log folder or file, e.g. ``real_data_path("intel/intel.sort.bag")``: under
    $HYBRIDLOC_DATA, else ``../shared/data`` beside the source tree."""
    env = os.environ.get("HYBRIDLOC_DATA")
    root = Path(env).expanduser() if env else Path(__file__).resolve().parent.parent.parent / "shared" / "data"
    p = root if name is None else root / name
    if must_exist and not p.exists():
        raise ConfigError(f"{p}: real log not found (set HYBRIDLOC_DATA to the folder that holds intel/, aces/, ...)")
    return p
