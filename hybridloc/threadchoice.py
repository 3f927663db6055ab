"""Serial or multi-threaded kernel, chosen by timing both on the machine that runs them (issue 18).

Several hot kernels come in two builds that compute the same thing: a serial loop and a numba
``prange`` loop over independent items (particles, rays, poses). Which is faster depends on the machine
and on its load, not only on the size: on a quiet 2-core machine two threads win from about a million
particle-beam evaluations, while on a shared one an OpenMP region can cost milliseconds more than the
work it splits. A fixed cross-over count is right on one machine at best.

:class:`ThreadChoice` measures instead. Work sizes are grouped in classes of a factor of 2 (the bit
length of the size); the first ``trials`` calls of a class alternate between the builds, each timed,
and from then on the class runs the build with the smaller best time. Every ``recheck``-th call after that
runs the other build, timed, and the choice follows the best times: on a shared machine the other core can
be busy for all of the first trials (then two threads measure as slow as one, and a fixed first choice would
keep the serial build for good: seen in ``hybridloc bench mcl``, 13 against a true 7 ms at 100k x 60), and
noise only ever adds time, so the best of many spread-out calls is the build's cost. A recheck costs at most
one slower call in ``recheck``. Sizes below ``floor`` always run serially (an OpenMP region cannot pay for a
few microseconds of work), and so does everything when numba has a single thread.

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
        trials: timed calls of each build per size class before the first choice.
        recheck: after the first choice, every ``recheck``-th call of a size class runs the build not chosen
            (timed; the choice is then made again from the best times). 0: never.

    The record is per instance; the library keeps one module-level instance per kernel, so a process
    measures each size class of each kernel once.
    """

    def __init__(self, name: str, floor: int, trials: int = 3, recheck: int = 32):
        if floor < 0 or trials < 1 or recheck < 0:
            raise ValueError("ThreadChoice: need floor >= 0, trials >= 1 and recheck >= 0")
        self.name = name
        self.floor = int(floor)
        self.trials = int(trials)
        self.recheck = int(recheck)
        self._times: dict[int, tuple[list[float], list[float]]] = {}
        self._choice: dict[int, bool] = {}  # size class -> parallel?
        self._calls: dict[int, int] = {}  # size class -> calls since the first choice

    def reset(self) -> None:
        """Forget every measurement (the next calls measure again)."""
        self._times.clear()
        self._choice.clear()
        self._calls.clear()

    def run(self, size: int, serial: Callable, parallel: Callable, *args):
        """The result of one of the two builds on ``args``; ``size`` is the work (items x inner loop)."""
        force = forced_build()
        if force != "auto":
            return (parallel if force == "parallel" else serial)(*args)
        if size < self.floor or _threads() < 2:
            return serial(*args)
        cls = int(size).bit_length()
        chosen = self._choice.get(cls)
        ts, tp = self._times.setdefault(cls, ([], []))
        if chosen is None:
            use_parallel = len(tp) < len(ts)  # serial first, then alternate
        else:
            calls = self._calls[cls] = self._calls.get(cls, 0) + 1
            if not self.recheck or calls % self.recheck:
                return (parallel if chosen else serial)(*args)
            use_parallel = not chosen  # a recheck: the other build, timed
        t0 = time.perf_counter()
        out = (parallel if use_parallel else serial)(*args)
        dt = time.perf_counter() - t0
        times = tp if use_parallel else ts
        if len(times) < self.trials:
            times.append(dt)
        elif dt < max(times):  # keep the `trials` best times
            times[times.index(max(times))] = dt
        if len(ts) >= self.trials and len(tp) >= self.trials:
            self._choice[cls] = min(tp) < min(ts)
        return out

    def report(self) -> list[dict]:
        """One dict per measured size class: ``sizes`` (lo, hi), best ``serial_ms`` / ``parallel_ms`` so far,
        ``choice`` ('serial', 'parallel' or 'measuring') and ``rechecks`` (calls of the build not chosen since)."""
        rows = []
        for cls in sorted(self._times):
            ts, tp = self._times[cls]
            c = self._choice.get(cls)
            rows.append({"kernel": self.name, "sizes": (1 << (cls - 1), (1 << cls) - 1),
                         "serial_ms": 1e3 * min(ts) if ts else float("nan"),
                         "parallel_ms": 1e3 * min(tp) if tp else float("nan"),
                         "choice": "measuring" if c is None else ("parallel" if c else "serial"),
                         "rechecks": self._calls.get(cls, 0) // self.recheck if self.recheck else 0})
        return rows


def _threads() -> int:
    import numba

    return int(numba.get_num_threads())
