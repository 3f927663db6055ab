"""run_tasks: the same results, in task order, serially and on a spawn pool; the worker is built once per
process. The Ray backend runs in tests/eval/test_kidnap.py (one Ray start for the suite)."""

import functools
import operator
import os

import pytest

from hybridloc.errors import ConfigError
from hybridloc.eval.backends import run_tasks


class Scaled:
    """A worker factory: remembers the process that built it."""

    def __init__(self, factor: int):
        self.factor, self.pid = factor, os.getpid()

    def __call__(self, task: int):
        return task * self.factor, self.pid


def test_serial_runs_in_this_process_in_task_order():
    out = run_tasks([3, 1, 2], Scaled, (10,), workers=1, progress=False)
    assert [v for v, _ in out] == [30, 10, 20] and {p for _, p in out} == {os.getpid()}


def test_spawn_pool_builds_one_worker_per_process():
    out = run_tasks(range(6), Scaled, (2,), workers=2, progress=False)
    assert [v for v, _ in out] == [0, 2, 4, 6, 8, 10]
    pids = {p for _, p in out}
    assert os.getpid() not in pids and 1 <= len(pids) <= 2


def test_a_factory_from_the_standard_library_works_too():
    # what a Ray worker needs: a factory importable by name (Ray itself: tests/eval/test_kidnap.py, one start)
    assert run_tasks([5, 4, 3], functools.partial, (operator.mul, 3), workers=1, progress=False) == [15, 12, 9]


def test_unknown_backend_is_a_config_error():
    with pytest.raises(ConfigError, match="unknown backend"):
        run_tasks([1], Scaled, (1,), backend="threads")
