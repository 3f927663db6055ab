"""Ray backend for sweeps (``--backend ray``, optional extra ``hybridloc[ray]``).

Each trial is one Ray task that runs exactly the function the local process pool runs
(:func:`hybridloc.eval.kidnap.run_trial` with seed ``cfg.seed + trial``), so both backends give the
same results. Connects to a running cluster when ``RAY_ADDRESS`` is set, else starts a local
instance with as many CPUs as this machine has.
"""

from __future__ import annotations

import os

from hybridloc.errors import ConfigError

__all__ = ["run_trials_ray"]


def _ray():
    try:
        import ray
    except ImportError:
        raise ConfigError("--backend ray needs Ray: pip install 'hybridloc[ray]'") from None
    return ray


def run_trials_ray(cfg, map_path: str, seq_paths: list[str], cache, lidar, trials, progress: bool = True):
    """Run the trials as Ray tasks; returns the per-trial dicts ordered by trial index."""
    ray = _ray()
    started = False
    if not ray.is_initialized():
        kw = {"address": os.environ["RAY_ADDRESS"]} if os.environ.get("RAY_ADDRESS") else {
            "num_cpus": os.cpu_count() or 1, "include_dashboard": False}
        ray.init(ignore_reinit_error=True, log_to_driver=False, logging_level="ERROR", **kw)
        started = True
    try:
        @ray.remote
        def trial_task(trial, cfg, map_path, seq_paths, cache_ref, lidar):
            from hybridloc.eval import kidnap

            kidnap._init_worker(cfg, map_path, seq_paths, cache_ref, lidar)
            return kidnap._worker_trial(trial)

        cache_ref = ray.put(cache)
        futures = [trial_task.remote(t, cfg, map_path, seq_paths, cache_ref, lidar) for t in trials]
        from tqdm import tqdm

        results = []
        pending = list(futures)
        with tqdm(total=len(futures), desc="trials (ray)", disable=not progress) as bar:
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                results.extend(ray.get(done))
                bar.update(len(done))
        return sorted(results, key=lambda r: r["trial"])
    finally:
        if started:
            ray.shutdown()
