"""Whitespace-separated numeric text files (TUM trajectories, ``.relations``): one reader of their rows, so
every such file fails the same way, naming ``path:line``."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from hybridloc.errors import LogFormatError


def read_text_file(path, what: str) -> tuple[Path, str]:
    """(path, its text); LogFormatError when the file is missing or not text. ``what`` names the file kind
    in the message (e.g. ``"TUM trajectory"``)."""
    path = Path(path)
    if not path.is_file():
        raise LogFormatError(f"{path}: {what} not found")
    try:
        return path, path.read_text()
    except UnicodeDecodeError:
        raise LogFormatError(f"{path}: not a text {what} file") from None


def numeric_rows(path, text: str, layout: str, commas: bool = False, check=None) -> np.ndarray:
    """The rows of ``text`` as a float64 array (N, F), F = the number of fields in ``layout``.

    Blank lines and ``#`` comments are skipped; ``commas`` also splits at commas. A line with another field
    count (a cut last line said so), a field that is not a number or a non-finite value raises a
    LogFormatError naming ``path:line`` and ``layout`` (e.g. ``"t x y z qx qy qz qw"``). ``check(values)``
    may return a message for a further per-line fault (raised the same way), or None. (0, F) if no rows.
    """
    n = len(layout.split())
    lines = text.splitlines()
    rows = []
    for no, line in enumerate(lines, start=1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        toks = (s.replace(",", " ") if commas else s).split()
        if len(toks) != n:
            cut = no == len(lines) and not text.endswith("\n")
            raise LogFormatError(f"{path}:{no}: expected {n} fields '{layout}', got {len(toks)}"
                                 + (" (truncated last line)" if cut else ""))
        try:
            v = [float(x) for x in toks]
        except ValueError:
            raise LogFormatError(f"{path}:{no}: a field is not a number: {s!r}") from None
        if not all(math.isfinite(x) for x in v):
            raise LogFormatError(f"{path}:{no}: non-finite value: {s!r}")
        fault = check(v) if check is not None else None
        if fault:
            raise LogFormatError(f"{path}:{no}: {fault}")
        rows.append(v)
    return np.asarray(rows, dtype=np.float64).reshape(-1, n)
