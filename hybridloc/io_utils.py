"""Durable file writing: every writer goes through a temporary file and an atomic rename.

A process killed mid-write leaves either the old complete file or nothing at the final path,
never a truncated one (POSIX ``rename`` is atomic within a file system).
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from pathlib import Path

__all__ = ["atomic_write_bytes", "atomic_write_text", "atomic_path", "atomic_dir"]


def _umask() -> int:
    um = os.umask(0)
    os.umask(um)
    return um


# mkstemp / mkdtemp create private (0600 / 0700) entries; the final files get the usual permissions
_FILE_MODE = 0o666 & ~_umask()
_DIR_MODE = 0o777 & ~_umask()


def _fsync_dir(path: Path) -> None:
    with contextlib.suppress(OSError):
        fd = os.open(path, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


@contextlib.contextmanager
def atomic_path(final_path, suffix: str = ""):
    """Yield a temporary path beside ``final_path``; on success rename it into place.

    Use for writers that want a file name (``np.save``, ``torch.save``, ``cv2.imwrite``): write to
    the yielded path and leave the block. On an exception the temporary file is removed.
    """
    final_path = Path(final_path)
    final_path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{final_path.name}.", suffix=".tmp" + suffix, dir=final_path.parent)
    os.close(fd)
    tmp = Path(tmp)
    os.chmod(tmp, _FILE_MODE)
    try:
        yield tmp
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        os.replace(tmp, final_path)
        _fsync_dir(final_path.parent)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise


def atomic_write_bytes(final_path, data: bytes) -> Path:
    """Write ``data`` to ``final_path`` atomically."""
    with atomic_path(final_path) as tmp:
        tmp.write_bytes(data)
    return Path(final_path)


def atomic_write_text(final_path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``final_path`` atomically."""
    return atomic_write_bytes(final_path, text.encode("utf-8"))


@contextlib.contextmanager
def atomic_dir(final_dir):
    """Yield a temporary directory beside ``final_dir``; on success rename it to ``final_dir``.

    An existing ``final_dir`` is replaced only after the new one is complete. A killed writer
    leaves a hidden ``.<name>.*.partial`` directory that readers never mistake for data.
    """
    final_dir = Path(final_dir)
    final_dir.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{final_dir.name}.", suffix=".partial", dir=final_dir.parent))
    os.chmod(tmp, _DIR_MODE)
    try:
        yield tmp
        if final_dir.exists():
            old = final_dir.with_name(f".{final_dir.name}.old-{os.getpid()}")
            os.replace(final_dir, old)
            os.replace(tmp, final_dir)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, final_dir)
        _fsync_dir(final_dir.parent)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
