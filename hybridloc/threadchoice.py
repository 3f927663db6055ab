"""Serial or multi-threaded kernel, chosen by timing both on the machine that runs them (issue 18).

Several hot kernels come in two builds that compute the same thing: a serial loop and a numba
``prange`` loop over independent items (particles, rays, poses). Which is faster depends on the machine
and on its load, not only on the size: on a quiet 2-core machine two threads win from about a million
particle-beam evaluations, while on a shared one an OpenMP region can cost milliseconds more than the
work it splits. A fixed cross-over count is right on one machine at best.

:class:`ThreadChoice` measures instead. Work sizes are grouped in classes of a factor of 2 (the bit
length of the size); the first ``trials`` calls of a class alternate between the builds, each timed,
and from then on the class runs the build with the smaller best time. Sizes below ``floor`` always run
serially (an OpenMP region cannot pay for a few microseconds of work), and so does everything when
numba has a single thread.

The choice never changes a result: every kernel given to a ThreadChoice returns the same numbers, bit
for bit, from both builds (each item is computed by the same inlined code in the same order; the tests
of each kernel hold the two builds equal with ``assert_array_equal``). Only the time depends on the
measurement, never the particles of a seeded run.

``HYBRIDLOC_THREADS=serial`` or ``=parallel`` (environment) forces one build everywhere, e.g. for a
benchmark that wants one build's figures; ``auto`` (or unset) measures.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable

__all__ = ["ThreadChoice", "forced_build"]

_FORCE_VALUES = ("auto", "serial", "parallel")


def forced_build() -> str:
    """'serial', 'parallel' or 'auto', from ``HYBRIDLOC_THREADS`` (unset: 'auto')."""
    v = os.environ.get("HYBRIDLOC_THREADS", "auto").strip().lower() or "auto"
    if v not in _FORCE_VALUES:
        from hybridloc.errors import ConfigError

        raise ConfigError(f"HYBRIDLOC_THREADS must be one of {_FORCE_VALUES}, got {v!r}")
    return v


class ThreadChoice:
    """Runs ``serial(*args)`` or ``parallel(*args)``, whichever measured faster for this size class.

    Args:
        name: what the kernel is (shown by :meth:`report`).
        floor: sizes below this always run the serial build (no measurement).
        trials: timed calls of each build per size class before the choice is fixed.

    The record is per instance; the library keeps one module-level instance per kernel, so a process
    measures each size class of each kernel once.
    """

    def __init__(self, name: str, floor: int, trials: int = 3):
        if floor < 0 or trials < 1:
            raise ValueError("ThreadChoice: need floor >= 0 and trials >= 1")
        self.name = name
        self.floor = int(floor)
        self.trials = int(trials)
        self._times: dict[int, tuple[list[float], list[float]]] = {}
        self._choice: dict[int, bool] = {}  # size class -> parallel?

    def reset(self) -> None:
        """Forget every measurement (the next calls measure again)."""
        self._times.clear()
        self._choice.clear()

    def run(self, size: int, serial: Callable, parallel: Callable, *args):
        """The result of one of the two builds on ``args``; ``size`` is the work (items x inner loop)."""
        force = forced_build()
        if force != "auto":
            return (parallel if force == "parallel" else serial)(*args)
        if size < self.floor or _threads() < 2:
            return serial(*args)
        cls = int(size).bit_length()
        chosen = self._choice.get(cls)
        if chosen is not None:
            return (parallel if chosen else serial)(*args)
        ts, tp = self._times.setdefault(cls, ([], []))
        use_parallel = len(tp) < len(ts)  # serial first, then alternate
        t0 = time.perf_counter()
        out = (parallel if use_parallel else serial)(*args)
        (tp if use_parallel else ts).append(time.perf_counter() - t0)
        if len(ts) >= self.trials and len(tp) >= self.trials:
            self._choice[cls] = min(tp) < min(ts)
        return out

    def report(self) -> list[dict]:
        """One dict per measured size class: ``sizes`` (lo, hi), best ``serial_ms`` / ``parallel_ms`` so far
        and ``choice`` ('serial', 'parallel' or 'measuring')."""
        rows = []
        for cls in sorted(self._times):
            ts, tp = self._times[cls]
            c = self._choice.get(cls)
            rows.append({"kernel": self.name, "sizes": (1 << (cls - 1), (1 << cls) - 1),
                         "serial_ms": 1e3 * min(ts) if ts else float("nan"),
                         "parallel_ms": 1e3 * min(tp) if tp else float("nan"),
                         "choice": "measuring" if c is None else ("parallel" if c else "serial")})
        return rows


def _threads() -> int:
    import numba

    return int(numba.get_num_threads())
