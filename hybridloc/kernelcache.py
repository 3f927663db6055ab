"""Keep numba's on-disk kernel cache in step with the sources it was compiled from.

numba's ``cache=True`` keys each cached function on its own source file only (numba documents this: a change
in a function it calls from another file is not seen). hybridloc's kernels inline helpers from other modules
(:func:`hybridloc.mcl.streams.next_normal` into the motion kernel, :mod:`hybridloc.vecmath` into half a dozen),
so after an edit or a ``git pull`` that touches only a helper, the kernels that inline it would keep running
their old machine code: seen here, where the motion kernel kept the old ziggurat after ``streams.py`` changed,
until its cache files were deleted. On import (``hybridloc/__init__.py``) :func:`refresh` compares a stamp of
every module (path, size, modification time) with the one written beside the caches and, when they differ,
deletes the package's cache files, so every kernel compiles afresh once. A read-only install is left alone
(there numba caches elsewhere and a reinstall rewrites every file anyway), and so is a cache that
``NUMBA_CACHE_DIR`` moves out of the package. ``HYBRIDLOC_NUMBA_CACHE=keep`` turns the check off.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

__all__ = ["sources_stamp", "refresh"]

_ROOT = Path(__file__).resolve().parent
_STAMP_NAME = "numba_sources.stamp"


def sources_stamp(root: Path = _ROOT) -> str:
    """A hash of (relative path, size, modification time) of every ``*.py`` below ``root``."""
    h = hashlib.sha1()
    for p in sorted(root.rglob("*.py")):
        st = p.stat()
        h.update(f"{p.relative_to(root)}\0{st.st_size}\0{st.st_mtime_ns}\n".encode())
    return h.hexdigest()


def refresh(root: Path = _ROOT) -> int:
    """Delete the numba cache files (``*.nbi``, ``*.nbc``) below ``root`` if any source changed since the stamp
    was written, then write the new stamp. Returns how many files were deleted (0 when nothing changed, when
    ``HYBRIDLOC_NUMBA_CACHE=keep``, or when the folder cannot be written)."""
    if os.environ.get("HYBRIDLOC_NUMBA_CACHE", "").strip().lower() == "keep":
        return 0
    stamp_file = root / "__pycache__" / _STAMP_NAME
    try:
        stamp = sources_stamp(root)
        if stamp_file.is_file() and stamp_file.read_text() == stamp:
            return 0
        removed = 0
        for pattern in ("*.nbi", "*.nbc"):
            for f in root.rglob(pattern):
                try:
                    f.unlink()
                    removed += 1
                except FileNotFoundError:  # another process got there first
                    pass
        stamp_file.parent.mkdir(exist_ok=True)
        tmp = stamp_file.with_name(f"{_STAMP_NAME}.{os.getpid()}.tmp")
        tmp.write_text(stamp)
        os.replace(tmp, stamp_file)  # atomic: a concurrent reader sees the old stamp or the new one
        return removed
    except OSError:  # a read-only install: numba caches elsewhere, nothing to do here
        return 0
