"""The reliability room (hybridloc.bench.room, shared with ``hybridloc bench soak``) and the per-test example budget."""

from __future__ import annotations

import os

from hybridloc.bench.room import (  # noqa: F401  (the tests import the room from here)
    BEAMS,
    CAMERA,
    LIDAR,
    RES_M,
    SIZE_M,
    frame_arrays,
    free_poses,
    images_at,
    loop_trajectory,
    make_grid,
    ranges_at,
    tiny_net_params,
    train_tiny,
)


def examples(n_ci: int) -> int:
    """Per-test example budget: ``n_ci`` under the ci profile, 10x under slow."""
    return n_ci * (10 if os.environ.get("HYPOTHESIS_PROFILE") == "slow" else 1)
