"""Global localization at building scale (issue 18): ``hybridloc bench globalloc``.

Builds a building-sized map by tiling a shipped map (default ``intel``, cropped to its 774 x 721 known
cells: 8 x 7 tiles, 310 x 252 m at 0.05 m, 31.3 M cells), each tile mirrored at random and given its own
clutter (small boxes) so that no two tiles are the same place, and a simulated run in it (a random walk
through free space, a 360-beam 12 m scan ray-cast from the map with 2 cm noise, odometry with 2 % /
0.01 rad noise per step). It prints

* the field: distance-field and likelihood-field build times, their memory, exact (float32) and compact
  (uint16, uint8: ``LikelihoodFieldParams.storage``);
* one full update (motion + scan + resample, resampling forced every step) at 1M, 100k and 10k particles
  x 60 beams, tracking, with each stage's median, for the float32 and the uint16 field;
* the memory of the filter state at the largest count;
* the ``amcl`` method (the shipped config's KLD bounds and augmented injection) replayed from a known start
  over ``--amcl-steps`` scans: step median / p95 / max;
* global localization from ``init_uniform`` with KLD sampling (1M particles at most): the steps and the
  filter time until converged (estimate within 0.5 m and 0.2 rad of the truth, heaviest cluster >= 90 %
  of the weight, three steps in a row), or that it did not converge within ``--global-steps`` steps.

Run: ``hybridloc bench globalloc`` (a few minutes on the 2-core machine); ``--quick`` for a smoke run on
3 x 3 tiles with 100k / 10k particles.

Global localization on this map is hard by construction: four mirror images of one building repeat about 14
times each, told apart only by the boxes, and 1M particles put about 11 within 1 m and 0.3 rad of the truth
(1M · π m² · 0.6 / 2π over 27,765 m² of free space). Measured
(2026-12-22, ``--global-trials 4``): 1 of 4 trials converged (step 40, 5.1 s of filter time); two settled on a
look-alike tile 144 and 196 m off, one stayed split (70 % on a wrong tile). The tempering's end once KLD has shrunk
the set to its minimum (:meth:`hybridloc.mcl.anneal.GlobalAnneal.observe_count`) took the converging trial from
step 77 to 40; it cannot bring back a true place lost in the first steps. That is the network's job in the hybrid.
"""

from __future__ import annotations

import math
import resource
import time
from dataclasses import replace

import numpy as np

HELP = "global localization on a tiled building map: field memory, updates at 1M/100k/10k, time to converge"

RANGE_MAX_M = 12.0
STEP_M = 0.25  # forward step of the simulated robot between scans


def add_arguments(p) -> None:
    p.add_argument("--map", default="intel", help="shipped map to tile (maps/<name>.yaml)")
    p.add_argument("--size-m", type=float, nargs=2, default=[300.0, 250.0], metavar=("W", "H"),
                   help="at least this big (m): tiles are added until the map covers it")
    p.add_argument("--particles", type=int, nargs="+", default=[1_000_000, 100_000, 10_000])
    p.add_argument("--beams", type=int, default=60, help="beams used per scan (of 360)")
    p.add_argument("--global-particles", type=int, default=1_000_000, help="init_uniform count = KLD maximum")
    p.add_argument("--global-steps", type=int, default=80, help="give up global localization after this many")
    p.add_argument("--global-trials", type=int, default=1,
                   help="global localization trials, each with a fresh localizer (the first on the rest of the run "
                        "above, the others on fresh walks)")
    p.add_argument("--amcl-steps", type=int, default=300, help="scans of the amcl method's replay")
    p.add_argument("--anneal", type=float, default=None,
                   help="anneal_ess_fraction of the global start (default: MCLParams'; 0 = off)")
    p.add_argument("--quick", action="store_true", help="3 x 3 tiles, 100k / 10k particles, 30 global steps")
    p.add_argument("--seed", type=int, default=0)


def peak_rss_mb() -> float:
    """Peak resident memory of this process so far (MB; Linux reports kB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def tiled_map(name: str, size_m, seed: int = 0, boxes_per_100m2: float = 4.0):
    """An OccupancyGrid of copies of ``maps/<name>.yaml`` (cropped to its known cells) covering ``size_m``
    (W, H metres): each copy mirrored at random (left-right, up-down) and cluttered with its own boxes of
    0.1-0.4 m (``boxes_per_100m2`` per 100 m² of tile), so that tiles differ. Origin (0, 0)."""
    from hybridloc.grid import OccupancyGrid, load_map
    from hybridloc.resources import resource_path

    base = load_map(resource_path("maps", f"{name}.yaml"))
    known = base.data != -1
    rows, cols = np.flatnonzero(known.any(axis=1)), np.flatnonzero(known.any(axis=0))
    tile = base.data[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1]
    th, tw = tile.shape
    res = base.resolution
    nx, ny = math.ceil(size_m[0] / (tw * res)), math.ceil(size_m[1] / (th * res))
    rng = np.random.default_rng(seed)
    data = np.empty((ny * th, nx * tw), dtype=np.int16)
    free_tile = (tile >= 0) & (tile <= 100 * base.free_thresh)
    n_boxes = int(boxes_per_100m2 * free_tile.sum() * res * res / 100.0)
    for j in range(ny):
        for i in range(nx):
            t = tile[:, ::-1] if rng.integers(2) else tile
            t = t[::-1].copy() if rng.integers(2) else t.copy()
            free = np.flatnonzero((t >= 0) & (t <= 100 * base.free_thresh))
            for c in rng.choice(free, size=min(n_boxes, free.size), replace=False):
                y, x = divmod(int(c), tw)
                h, w = rng.integers(2, 9, size=2)
                t[y:y + h, x:x + w] = 100
            data[j * th:(j + 1) * th, i * tw:(i + 1) * tw] = t
    return OccupancyGrid(data, res, (0.0, 0.0, 0.0), source=f"{name} x {nx}x{ny} tiles"), (nx, ny)


def simulate_run(grid, lidar, steps: int, rng: np.random.Generator):
    """A random walk through free space: ground truth (F, 3), odometry (F, 3), ranges (F, B) float32.

    The robot drives ``STEP_M`` forward (heading noise 0.1 rad) while the way ahead is clear for 1 m and
    its clearance stays >= 0.3 m, otherwise turns in place by 0.5-1.5 rad; scans are ray-cast with 2 cm
    noise (no-returns at range_max); odometry adds 2 % to each step's length and 0.01 rad to its turn.
    """
    from hybridloc.geometry import compose, relative

    pose = grid.sample_free_poses(1, rng, clearance_m=0.8)[0]
    gt = [pose]
    for _ in range(steps - 1):
        ahead = grid.raycast_poses(pose, np.zeros(1), 2.0)[0, 0]
        nxt = compose(pose, [STEP_M, 0.0, rng.normal(0.0, 0.1)])
        if ahead < 1.0 or grid.distance_at(nxt[:2]) < 0.3:
            nxt = compose(pose, [0.0, 0.0, rng.choice([-1.0, 1.0]) * rng.uniform(0.5, 1.5)])
        pose = nxt
        gt.append(pose)
    gt = np.array(gt)
    odom = [np.zeros(3)]
    for a, b in zip(gt[:-1], gt[1:]):
        d = relative(a, b)
        odom.append(compose(odom[-1], [d[0] * (1 + rng.normal(0, 0.02)), d[1], d[2] + rng.normal(0, 0.01)]))
    ranges = grid.raycast_poses(gt, lidar.angles, RANGE_MAX_M)
    hit = ranges < RANGE_MAX_M
    ranges[hit] += rng.normal(0.0, 0.02, hit.sum())
    return gt, np.array(odom), np.clip(ranges, 0.0, RANGE_MAX_M).astype(np.float32)


def amcl_replay(grid, lidar, gt, odom, ranges, seed: int) -> dict:
    """The ``amcl`` method as ``replay`` and ``kidnap`` build it (the shipped config's ``amcl`` parameters: KLD
    sampling within its bounds, augmented injection) from the first true pose along a run on ``grid``; prints
    and returns the step times (median, p95, max ms), particle counts, injections and the position error."""
    from hybridloc.eval.methods import make_method
    from hybridloc.schema import load_config
    from hybridloc.sensors import Scan

    cfg = load_config(None)
    ap = cfg.amcl_params()
    t_build = time.perf_counter()
    m = make_method("amcl", grid, lidar, np.random.default_rng(seed), mcl_params=cfg.mcl, amcl_params=ap,
                    start_pose=gt[0])
    build_s = time.perf_counter() - t_build
    ms, counts, errs, injected = [], [], [], 0
    for k in range(gt.shape[0]):
        t = time.perf_counter()
        out = m.step(gt[k], None, Scan.from_spec(ranges[k], lidar, stamp=0.5 * k), odom[k], 0.5 * k)
        ms.append((time.perf_counter() - t) * 1e3)
        counts.append(m.mcl.n)
        injected += "injected" in m.mcl.estimate().flags
        errs.append(math.hypot(*(out.pose[:2] - gt[k, :2])))
    ms_a = np.array(ms[1:])  # the first step initializes
    res = {"median_ms": float(np.median(ms_a)), "p95_ms": float(np.percentile(ms_a, 95)), "max_ms": float(ms_a.max()),
           "first_ms": ms[0], "particles": (min(counts), max(counts)), "injected_steps": injected,
           "error_median_m": float(np.median(errs)), "error_max_m": float(np.max(errs))}
    print(f"\namcl method (shipped config: KLD {ap.kld.min_particles}..{ap.kld.max_particles}, augmented "
          f"{'on' if ap.augmented.enabled else 'off'}, {ap.likelihood.max_beams} beams), known start, {gt.shape[0]} "
          f"scans on this map: step median {res['median_ms']:.1f} ms, p95 {res['p95_ms']:.1f} ms, max "
          f"{res['max_ms']:.1f} ms [goal p95 <= 20 ms: {'met' if res['p95_ms'] <= 20 else 'NOT met'}]; localizer "
          f"(its likelihood field) built in {build_s:.1f} s, first step (init) {ms[0]:.0f} ms; particles "
          f"{res['particles'][0]:,}..{res['particles'][1]:,}; steps with injection {injected}; position error "
          f"median {res['error_median_m']:.2f} m, max "
          f"{res['error_max_m']:.2f} m")
    return res


def global_trial(loc, lidar, gt, odom, ranges, steps: int, trial: int):
    """Global localization from ``init_uniform`` along one run: prints the trial's line; (step, filter ms) of
    convergence, or None."""
    from hybridloc.geometry import angle_diff
    from hybridloc.sensors import Scan

    t0 = time.perf_counter()
    loc.init_uniform()
    init_ms = (time.perf_counter() - t0) * 1e3
    total_ms, run_of, done, counts, times = 0.0, 0, None, [], []
    for j in range(min(steps, gt.shape[0])):
        t = time.perf_counter()
        e = loc.update(odom[j], Scan.from_spec(ranges[j], lidar, stamp=0.5 * j))
        ms = (time.perf_counter() - t) * 1e3
        total_ms += ms
        counts.append(e.n_particles)
        times.append(ms)
        err = math.hypot(*(e.pose[:2] - gt[j, :2]))
        ok = err < 0.5 and abs(float(angle_diff(e.pose[2], gt[j, 2]))) < 0.2 and e.cluster_weight >= 0.9
        run_of = run_of + 1 if ok else 0
        if run_of == 3:
            done = (j - 2, total_ms - sum(times[-2:]))
            break
    shown = ", ".join(f"{c:,}" for c in counts[:: max(1, len(counts) // 8)])
    head = (f"  trial {trial}: init {init_ms:.0f} ms; particles {shown}, ... {counts[-1]:,}; step time first "
            f"{times[0]:.0f} ms, median {np.median(times):.0f} ms, last {times[-1]:.0f} ms; ")
    if done is None:
        wrong = " (settled on a look-alike place)" if e.cluster_weight >= 0.9 else ""
        print(head + f"did NOT converge within {len(times)} steps ({total_ms / 1e3:.1f} s of filter time; last "
              f"error {err:.2f} m, heaviest cluster {e.cluster_weight:.2f}{wrong})")
    else:
        print(head + f"converged at step {done[0] + 1} after {done[1] / 1e3:.1f} s of filter time "
              f"({STEP_M * (done[0] + 1):.1f} m of travel at most), {counts[done[0]]:,} particles then")
    return done


def run(args) -> int:
    import os

    from hybridloc.mcl import (
        KLDParams,
        LikelihoodField,
        LikelihoodFieldParams,
        MCLParams,
        MonteCarloLocalizer,
        ResamplingParams,
    )
    from hybridloc.sensors import LidarSpec, Scan

    size = (100.0, 100.0) if args.quick else tuple(args.size_m)
    particles = [100_000, 10_000] if args.quick else args.particles
    n_global = 200_000 if args.quick else args.global_particles
    g_steps = 30 if args.quick else args.global_steps
    print(f"load average before the run: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    t0 = time.perf_counter()
    grid, (nx, ny) = tiled_map(args.map, size, args.seed)
    info = grid.info()
    print(f"map: {args.map} tiled {nx} x {ny}: {grid.width} x {grid.height} cells = {grid.data.size / 1e6:.1f} M "
          f"({info['width_m']:.0f} x {info['height_m']:.0f} m at {grid.resolution} m), free "
          f"{info['free_area_m2']:.0f} m²; built in {time.perf_counter() - t0:.1f} s")

    # ---------------------------------------------------------------- field build and memory
    t0 = time.perf_counter()
    dist = grid.distance_field()
    print(f"\ndistance field (exact EDT, cached by the grid): {time.perf_counter() - t0:.1f} s, "
          f"{dist.nbytes / 1e6:.0f} MB float64; free-cell index: ", end="")
    t0 = time.perf_counter()
    idx = grid.free_cell_index(MCLParams().init_clearance_m)
    print(f"{time.perf_counter() - t0:.2f} s, {idx.nbytes / 1e6:.0f} MB ({idx.size / 1e6:.1f} M cells)")
    lidar = LidarSpec(num_beams=360, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 360,
                      range_min_m=0.1, range_max_m=RANGE_MAX_M)
    rng = np.random.default_rng(args.seed)
    base = MCLParams(likelihood=LikelihoodFieldParams(max_beams=args.beams),
                     resampling=ResamplingParams(ess_fraction=1.0))  # resample every step (the worst case)
    locs = {}
    for storage in ("float32", "uint16", "uint8"):
        p = replace(base, likelihood=replace(base.likelihood, storage=storage))
        t0 = time.perf_counter()
        if storage == "uint8":  # memory and build time only
            lf = LikelihoodField(grid, p.likelihood, RANGE_MAX_M)
        else:
            locs[storage] = MonteCarloLocalizer(grid, p, np.random.default_rng(args.seed), lidar)
            lf = locs[storage].field_for(RANGE_MAX_M)
        print(f"likelihood field {storage:>7}: built in {time.perf_counter() - t0:5.1f} s, {lf.nbytes / 1e6:6.1f} MB"
              f"  (max error per beam {lf.max_error_per_beam:.1e} nats)")
        del lf
    per_cell = {"float32": 4, "uint16": 2, "uint8": 1}
    print("  scaled to a 34 M-cell map (6400 x 5300, the issue's 320 x 270 m): distance field "
          f"{34e6 * 8 / 1e6:.0f} MB, likelihood field " + ", ".join(f"{k} {34e6 * v / 1e6:.0f} MB" for k, v in
                                                                   per_cell.items()))
    print(f"peak RSS so far: {peak_rss_mb():.0f} MB (the exact EDT's temporaries included)")

    # ---------------------------------------------------------------- the simulated run
    chunks = [(n, 2 + (4 if n >= 500_000 else 10)) for n in particles]
    amcl_steps = 60 if args.quick else args.amcl_steps
    n_steps = sum(c for _, c in chunks) + amcl_steps + g_steps
    t0 = time.perf_counter()
    gt, odom, ranges = simulate_run(grid, lidar, n_steps, rng)
    print(f"simulated run: {n_steps} scans of 360 beams ({time.perf_counter() - t0:.1f} s to ray-cast)")

    def step(loc, k):
        t = time.perf_counter()
        e = loc.update(odom[k], Scan.from_spec(ranges[k], lidar, stamp=0.5 * k))
        return e, (time.perf_counter() - t) * 1e3

    # ---------------------------------------------------------------- full updates
    print(f"\nfull update (motion + scan + resample every step, then the estimate), {args.beams} beams, tracking; "
          "median ms")
    state_mb = {}
    for storage, loc in locs.items():
        k = 0
        for n, steps in chunks:
            loc.params = replace(loc.params, n_particles=n)  # the same localizer (and field) at every count
            loc.init_gaussian(gt[k], np.diag([0.1**2, 0.1**2, 0.05**2]))
            tot, stages = [], {}
            for j in range(steps):
                e, ms = step(loc, k)
                k += 1
                if j >= 2:
                    tot.append(ms)
                    for key, v in e.timings_ms.items():
                        stages.setdefault(key, []).append(v)
            med = {key: float(np.median(v)) for key, v in stages.items()}
            core = sum(med.get(s, 0.0) for s in ("motion", "scan", "resample"))
            print(f"  {storage:>7} N = {n:>9,}: update {np.median(tot):7.1f}   motion {med.get('motion', 0):6.1f}  "
                  f"scan {med.get('scan', 0):6.1f}  resample {med.get('resample', 0):6.1f}  estimate "
                  f"{med.get('estimate', 0):6.1f};  motion+scan+resample {core:7.1f}")
            state_mb.setdefault(n, 2 * (loc.poses.nbytes + loc.log_weights.nbytes) / 1e6)
    n_max = max(state_mb)
    print(f"filter state at N = {n_max:,}: {state_mb[n_max]:.1f} MB (poses (N, 3) and the resampler's second set, "
          f"log-weights (N,) and their cached weights, float64; the motion model draws in its kernel); peak RSS so "
          f"far {peak_rss_mb():.0f} MB")

    # ---------------------------------------------------------------- the amcl method, replayed
    k0 = sum(c for _, c in chunks)
    amcl_replay(grid, lidar, gt[k0:k0 + amcl_steps], odom[k0:k0 + amcl_steps], ranges[k0:k0 + amcl_steps], args.seed)

    # ---------------------------------------------------------------- global localization
    kld = KLDParams(enabled=True, min_particles=min(2000, n_global), max_particles=n_global)
    anneal = MCLParams().anneal_ess_fraction if args.anneal is None else args.anneal
    gp = replace(locs["uint16"].params, n_particles=n_global, kld=kld, anneal_ess_fraction=anneal,
                 resampling=ResamplingParams())  # the default ESS rule
    k0 = sum(c for _, c in chunks) + amcl_steps
    print(f"\nglobal localization: init_uniform of {n_global:,} particles, KLD {kld.min_particles:,}.."
          f"{kld.max_particles:,}, uint16 field, {args.beams} beams, anneal_ess_fraction {anneal}; converged = "
          "within 0.5 m and 0.2 rad, heaviest cluster >= 90 %, three steps in a row")
    found = []
    for trial in range(max(1, args.global_trials)):
        # the first trial on the rest of the run above, the others on fresh walks from other random starts
        run = ((gt[k0:], odom[k0:], ranges[k0:]) if trial == 0
               else simulate_run(grid, lidar, g_steps, np.random.default_rng(args.seed + 1000 + trial)))
        loc = MonteCarloLocalizer(grid, gp, np.random.default_rng(args.seed + trial), lidar)
        found.append(global_trial(loc, lidar, *run, g_steps, trial))
    hits = [f for f in found if f is not None]
    summary = (f"median step {np.median([f[0] for f in hits]) + 1:.0f}, median filter time "
               f"{np.median([f[1] for f in hits]) / 1e3:.1f} s" if hits else "none")
    print(f"  converged in {len(hits)} of {len(found)} trial(s) within {g_steps} steps; {summary}")
    print(f"peak RSS of the run: {peak_rss_mb():.0f} MB")
    return 0
