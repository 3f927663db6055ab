"""Map layer: ray casting throughput and distance-field build time (``hybridloc bench grid``).

Prints rays per second for 100k rays of up to 12 m on a 1000 x 1000, 0.05 m map of random
rooms, and the exact-EDT distance field build time for that map.
"""

from __future__ import annotations

import time

import numpy as np

HELP = "ray casting rays/s and distance-field build time on a 1000 x 1000 map"


def add_arguments(ap) -> None:
    ap.add_argument("--rays", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=5)


def run(a) -> int:
    from hybridloc.bench.mcl import building_grid

    g = building_grid()
    rng = np.random.default_rng(1)
    t0 = time.perf_counter()
    g.distance_field()
    t_edt = time.perf_counter() - t0
    poses = g.sample_free_poses(a.rays, rng)
    g.raycast(poses[:10, :2], poses[:10, 2], 12.0)  # JIT warm-up
    times = []
    for _ in range(a.repeat):
        t0 = time.perf_counter()
        r = g.raycast(poses[:, :2], poses[:, 2], 12.0)
        times.append(time.perf_counter() - t0)
    best, med = min(times), float(np.median(times))
    fan_poses = poses[: a.rays // 360]
    beams = np.linspace(-np.pi, np.pi, 360, endpoint=False)
    g.raycast_poses(fan_poses[:2], beams, 12.0)
    t0 = time.perf_counter()
    g.raycast_poses(fan_poses, beams, 12.0)
    t_fan = time.perf_counter() - t0
    print(f"map: {g.width} x {g.height} cells at {g.resolution} m ({g.size_m[0]:.0f} x {g.size_m[1]:.0f} m)")
    print(f"distance field (exact EDT) build: {t_edt * 1e3:.1f} ms")
    print(f"raycast {a.rays} rays (max 12 m, mean range {r.mean():.2f} m): median {med * 1e3:.1f} ms, "
          f"best {best * 1e3:.1f} ms -> {a.rays / med / 1e6:.2f} M rays/s (median)")
    print(f"raycast_poses {len(fan_poses)} poses x 360 beams: {t_fan * 1e3:.1f} ms -> "
          f"{len(fan_poses) * 360 / t_fan / 1e6:.2f} M rays/s")
    return 0
