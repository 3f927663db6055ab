"""Simulator benchmark: frames per second at 320 × 240 + 1150 beams, per stage and end to end, and the
hotel / restaurant / office scan-ambiguity figures.

Run: ``hybridloc bench sim``; ``--quick`` for a short run.

Goal (issue 3): the ``paper`` preset of one world (13k-19k frames) in under 15 minutes on the
2-core machine, i.e. at least ~22 frames/s end to end including writing.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np

HELP = "simulator: LiDAR / camera / full-frame rates, sequence writing, scan ambiguity"


def add_arguments(p) -> None:
    p.add_argument("--world", default="restaurant", help="world for the rate figures")
    p.add_argument("--frames", type=int, default=200, help="frames per timed stage")
    p.add_argument("--image-size", default="320x240")
    p.add_argument("--probes", type=int, default=100, help="probe poses of the ambiguity measurement (0: skip)")
    p.add_argument("--quick", action="store_true", help="fewer frames and probes")
    p.add_argument("--seed", type=int, default=0)


def _rate(fn, n: int) -> float:
    fn(0)  # warm-up (numba compile / cache load)
    t0 = time.perf_counter()
    for k in range(n):
        fn(k)
    return n / (time.perf_counter() - t0)


def run(args) -> int:
    from hybridloc.sensors import CameraSpec, LidarSpec
    from hybridloc.sim.analysis import scan_ambiguity
    from hybridloc.sim.camera import CameraNoiseParams, Renderer, random_lighting
    from hybridloc.sim.lidar import LidarNoiseParams, simulate_scan
    from hybridloc.sim.recorder import SequencePlan, SimParams, simulate_sequence
    from hybridloc.sim.worlds import load_world

    n = 40 if args.quick else args.frames
    probes = min(args.probes, 20) if args.quick else args.probes
    w, h = (int(v) for v in args.image_size.lower().split("x"))
    world = load_world(args.world, args.seed)
    rng = np.random.default_rng(args.seed)
    lidar, cam = LidarSpec(), CameraSpec(width_px=w, height_px=h)
    poses = world.grid.sample_free_poses(max(n, 1), rng, clearance_m=0.4)
    noise = LidarNoiseParams()
    people = (np.array([[poses[0, 0] + 2.0, poses[0, 1]]]), np.array([0.22]), np.array([1.7]),
              np.array([[0.8, 0.2, 0.2]]), np.array([[0.2, 0.2, 0.5]]))
    ren = Renderer(world, cam)
    light = random_lighting(rng)
    print(f"world {world.name}: {world.grid.width} x {world.grid.height} cells, {len(world.appearance.elements)} "
          f"elements; lidar {lidar.num_beams} beams, camera {w} x {h}")
    r_lidar = _rate(lambda k: simulate_scan(world.grid, poses[k % n], lidar, noise, rng, people[0], people[1]), n)
    print(f"  lidar scan (ray casting + people + noise):   {r_lidar:8.1f} scans/s  ({1e3 / r_lidar:.2f} ms)")
    r_cam = _rate(lambda k: ren.render(poses[k % n], light, people, None, None), n)
    print(f"  camera image, no noise:                       {r_cam:8.1f} images/s ({1e3 / r_cam:.2f} ms)")
    r_camn = _rate(lambda k: ren.render(poses[k % n], light, people, CameraNoiseParams(), rng), n)
    print(f"  camera image + pixel noise:                   {r_camn:8.1f} images/s ({1e3 / r_camn:.2f} ms)")
    params = SimParams(camera=cam)
    with tempfile.TemporaryDirectory() as tmp:
        plan = SequencePlan("bench", "train", 0, n, "loop")
        simulate_sequence(world, Path(tmp) / "warm", SequencePlan("warm", "train", 0, 2, "loop"), params, args.seed,
                          renderer=ren)
        t0 = time.perf_counter()
        simulate_sequence(world, Path(tmp) / "bench", plan, params, args.seed, renderer=ren)
        dt = time.perf_counter() - t0
    fps = n / dt
    print(f"  full sequence (trajectory, people, odometry, scan, image, write): {fps:8.1f} frames/s")
    for name, frames in (("restaurant", 13326), ("office", 18446), ("hotel", 10159)):
        print(f"    -> paper preset {name:10s} {frames:6d} frames: ~{frames / fps / 60:5.1f} min at this rate")
    if probes > 0:
        print(f"scan ambiguity ({probes} probes, 1/4 of the beams, noise: range noise only):")
        for name in ("hotel", "restaurant", "office"):
            t0 = time.perf_counter()
            a = scan_ambiguity(load_world(name, args.seed), probes, np.random.default_rng(args.seed))
            print(f"  {name:10s} noise level {a['noise_level_m'] * 100:5.2f} cm | look-alike >5 m away: "
                  f"{a['lookalike_share'] * 100:5.1f} % of poses | random pairs >5 m closer than noise: "
                  f"{a['pair_share'] * 100:5.2f} % of {a['pairs_compared']} | median best other "
                  f"{a['median_best_other_m'] * 100:6.2f} cm  ({time.perf_counter() - t0:.0f} s)")
    return 0
