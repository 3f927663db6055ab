"""Run a list of tasks through a worker, serially, on a spawn process pool or on Ray.

The caller gives a *worker factory*: ``make_worker(*worker_args)`` builds, once per process (the
pool's initializer; once per task on Ray), whatever the tasks share (a map, sequences, cached
network outputs) and returns the function ``task -> result``. This module knows nothing of what the
tasks are; :mod:`hybridloc.eval.kidnap` passes its trial runner. ``make_worker`` must be importable
by name (a module-level function or class) so that spawned processes and Ray workers can load it;
every result comes back in the order of ``tasks`` whatever the backend.

Ray (``backend='ray'``, optional extra ``hybridloc[ray]``) connects to a running cluster when
``RAY_ADDRESS`` is set, else starts a local instance with as many CPUs as this machine has; the
worker arguments are put in its object store once.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence

from hybridloc.errors import ConfigError

__all__ = ["BACKENDS", "run_tasks"]

BACKENDS = ("process", "ray")

_STATE: dict = {}  # the worker of this process (set by the pool initializer)


def _init(make_worker: Callable, worker_args: tuple) -> None:
    _STATE["worker"] = make_worker(*worker_args)


def _call(task):
    return _STATE["worker"](task)


def _progress(total: int, desc: str, enabled: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, disable=not enabled)


def run_serial(tasks: Sequence, make_worker: Callable, worker_args: tuple = (), progress: bool = True,
               desc: str = "tasks") -> list:
    """All tasks in this process, one worker built first."""
    worker = make_worker(*worker_args)
    out = []
    with _progress(len(tasks), desc, progress) as bar:
        for t in tasks:
            out.append(worker(t))
            bar.update(1)
    return out


def run_pool(tasks: Sequence, make_worker: Callable, worker_args: tuple = (), workers: int = 2,
             progress: bool = True, desc: str = "tasks") -> list:
    """A spawn process pool of ``workers`` processes; each builds its worker once (the initializer)."""
    import multiprocessing as mp

    ctx = mp.get_context("spawn")
    out = []
    with ctx.Pool(workers, initializer=_init, initargs=(make_worker, tuple(worker_args))) as pool, \
            _progress(len(tasks), desc, progress) as bar:
        for r in pool.imap(_call, tasks):
            out.append(r)
            bar.update(1)
    return out


def _ray():
    try:
        import ray
    except ImportError:
        raise ConfigError("--backend ray needs Ray: pip install 'hybridloc[ray]'") from None
    return ray


def run_ray(tasks: Sequence, make_worker: Callable, worker_args: tuple = (), progress: bool = True,
            desc: str = "tasks (ray)") -> list:
    """One Ray task per task; each builds its worker from the shared arguments, then runs the task."""
    ray = _ray()
    started = False
    if not ray.is_initialized():
        kw = {"address": os.environ["RAY_ADDRESS"]} if os.environ.get("RAY_ADDRESS") else {
            "num_cpus": os.cpu_count() or 1, "include_dashboard": False}
        ray.init(ignore_reinit_error=True, log_to_driver=False, logging_level="ERROR", **kw)
        started = True
    try:
        @ray.remote
        def remote_task(index, task, make, args):
            return index, make(*args)(task)

        args_ref = ray.put(tuple(worker_args))
        pending = [remote_task.remote(i, t, make_worker, args_ref) for i, t in enumerate(tasks)]
        out = [None] * len(pending)
        with _progress(len(pending), desc, progress) as bar:
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                for i, r in ray.get(done):
                    out[i] = r
                bar.update(len(done))
        return out
    finally:
        if started:
            ray.shutdown()


def run_tasks(tasks: Sequence, make_worker: Callable, worker_args: tuple = (), *, backend: str = "process",
              workers: int = 2, progress: bool = True, desc: str = "tasks") -> list:
    """Results of ``make_worker(*worker_args)(task)`` for every task, in task order.

    ``backend='process'`` runs serially in this process when ``workers <= 1``, else on a spawn pool of
    ``workers`` processes; ``backend='ray'`` runs one Ray task per task (``workers`` is Ray's business).
    """
    tasks = list(tasks)
    if backend == "ray":
        return run_ray(tasks, make_worker, worker_args, progress, f"{desc} (ray)")
    if backend != "process":
        raise ConfigError(f"unknown backend {backend!r}: use 'process' or 'ray'")
    if workers <= 1:
        return run_serial(tasks, make_worker, worker_args, progress, desc)
    return run_pool(tasks, make_worker, worker_args, workers, progress, desc)
