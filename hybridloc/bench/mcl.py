"""MCL benchmark: scan-update throughput, NumPy reference vs numba, resamplers vs filterpy, the C++
reference kernel (``lf_ref.cpp`` beside this module, built with g++ in a temporary folder) in the same
run, and full filter updates.

Run: ``hybridloc bench mcl``; ``--quick`` for a short run. Accuracy on simulated data: ``hybridloc bench
mcl_accuracy`` (:mod:`hybridloc.bench.mcl_accuracy`).

Goals (issue 5, 2-core machine): the scan update at 5k particles × 180 beams at least half as fast
as the C++ reference measured in the same run; a full update (motion, scan, resampling) with 100k
particles × 60 beams under 50 ms. Issue 18 raises them: the scan kernel, run as ``LikelihoodField``
chooses (1 or 2 threads, by timing both: :mod:`hybridloc.threadchoice`), at least as fast as C++ at
5k × 180 and 100k × 60; the full update at 100k × 60 within 10 ms. The choices measured in the run are
printed at the end.
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

HELP = "Monte Carlo localization: scan update, resampling, C++ reference, full update"

CPP_REF = Path(__file__).resolve().with_name("lf_ref.cpp")  # vendored from ../shared/bench/lf_ref.cpp


def add_arguments(p) -> None:
    p.add_argument("--particles", type=int, nargs="+", default=[1000, 5000, 20000, 100000])
    p.add_argument("--beams", type=int, nargs="+", default=[60, 180, 360])
    p.add_argument("--repeat", type=int, default=30, help="timed repetitions per configuration (median)")
    p.add_argument("--cpp", default=str(CPP_REF), help="path of lf_ref.cpp ('' to skip)")
    p.add_argument("--quick", action="store_true", help="fewer repetitions and configurations")
    p.add_argument("--seed", type=int, default=0)


def _median_ms(fn, repeat: int, warmup: int = 2) -> float:
    for _ in range(warmup):
        fn()
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts) * 1e3)


def building_grid(n: int = 1000, res: float = 0.05, seed: int = 0):
    """An n × n cell map (50 × 50 m at 0.05 m) of 5 m rooms with doors and random clutter."""
    from hybridloc.grid import OccupancyGrid

    rng = np.random.default_rng(seed)
    d = np.zeros((n, n), dtype=np.int16)
    step = int(5.0 / res)
    for k in range(0, n, step):
        d[k:k + 2, :] = 100
        d[:, k:k + 2] = 100
    for k in range(step // 2, n, step):
        for j in range(step // 2, n, step):
            d[k - 15:k + 15, j - step // 2:j - step // 2 + 2] = 0
            d[j - step // 2:j - step // 2 + 2, k - 15:k + 15] = 0
    for _ in range(400):
        x, y = rng.integers(0, n - 10, 2)
        d[y:y + rng.integers(2, 10), x:x + rng.integers(2, 10)] = 100
    return OccupancyGrid(d, res)


def cpp_reference(src: str, n: int, b: int) -> dict | None:
    """Build lf_ref.cpp in a temporary folder and run it: {'ms', 'mevals'} or None if unavailable."""
    if not src or not Path(src).is_file() or shutil.which("g++") is None:
        return None
    with tempfile.TemporaryDirectory(prefix="lf_ref.") as tmp:
        exe = Path(tmp) / "lf_ref"
        cmd = ["g++", "-O3", "-march=native", "-fopenmp", str(src), "-o", str(exe)]
        if subprocess.run(cmd, capture_output=True).returncode != 0:
            return None
        out = subprocess.run([str(exe), str(n), str(b)], capture_output=True, text=True).stdout
    m = re.search(r"([\d.]+) ms\s+([\d.]+) M beam-evals/s", out)
    return {"ms": float(m.group(1)), "mevals": float(m.group(2)), "line": out.strip()} if m else None


def _cpp_like_input(n: int, b: int, seed: int = 0):
    """The same kind of input as lf_ref.cpp: 1000² random grid (padded for the kernels), particles in [5, 45]² m,
    beams 0.5-10 m."""
    from hybridloc.mcl.kernels import pad_field

    rng = np.random.default_rng(seed)
    llf = np.log(0.05 / 12 + 0.95 * rng.random((1000, 1000))).astype(np.float32)
    poses = np.column_stack([5 + 40 * rng.random(n), 5 + 40 * rng.random(n), 6.28 * rng.random(n)])
    a = 2 * math.pi * np.arange(b) / b
    r = 0.5 + 9.5 * rng.random(b)
    off = np.float32(math.log(0.05 / 12))
    return (poses, r * np.cos(a) / 0.05, r * np.sin(a) / 0.05, pad_field(llf, off), 0.0, 0.0, 20.0, off)


def _bench_torch(args, repeat: int) -> None:
    """The torch scan update (``likelihood.backend: torch``) on the lf_ref.cpp-like input, beside numba: on the
    CPU, and on CUDA when torch sees a GPU (then also 1M particles x 180 beams)."""
    try:
        import torch
    except ImportError:
        print("\ntorch scan update: torch not installed, skipped")
        return
    from hybridloc.mcl.kernels import likelihood_field_numba
    from hybridloc.mcl.torch_field import TorchScanKernel

    devices = ["cpu"] + (["cuda"] if torch.cuda.is_available() else [])
    print(f"\ntorch scan update (hybridloc.mcl.torch_field, likelihood.backend: torch; torch {torch.__version__}, "
          f"{torch.get_num_threads()} CPU threads) against numba, same input; devices: {', '.join(devices)}")
    for dev in devices:
        sizes = [(5000, 180), (100000, 60)] + ([(1_000_000, 180)] if dev == "cuda" else [])
        for n, b in sizes:
            a = _cpp_like_input(n, b, args.seed)
            kern = TorchScanKernel(a[3], coded=False, device=dev)
            sync = torch.cuda.synchronize if dev == "cuda" else (lambda: None)
            ms_t = _median_ms(lambda k=kern, a=a, s=sync: (k(*a), s()), max(3, repeat // 3))
            ms_n = _median_ms(lambda a=a: likelihood_field_numba(*a), max(3, repeat // 3))
            diff = np.abs(kern(*a) - likelihood_field_numba(*a))
            print(f"  {dev:5s} {n:>8} x {b:>3}: torch {ms_t:9.3f} ms ({n * b / ms_t / 1e3:7.1f} M/s)   numba "
                  f"{ms_n:8.3f} ms   |torch - numba| median {np.median(diff):.1e}, {np.mean(diff > 1e-3) * 100:.2f} % "
                  "of the particles over 1e-3 (an endpoint on a cell edge, rounded to the other side)")


def run(args) -> int:
    from tqdm import tqdm

    from hybridloc.geometry import compose
    from hybridloc.mcl import LikelihoodField, LikelihoodFieldParams, MCLParams, MonteCarloLocalizer
    from hybridloc.mcl.kernels import likelihood_field_numba, likelihood_field_numba_serial, likelihood_field_numpy
    from hybridloc.mcl.resampling import systematic_from_uniforms
    from hybridloc.sensors import LidarSpec, Scan

    repeat = 5 if args.quick else args.repeat
    particles = [1000, 100000] if args.quick else args.particles
    beams = [60, 180] if args.quick else args.beams
    import os

    rng = np.random.default_rng(args.seed)
    import numba

    print(f"load average before the run: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores "
          "(timings on a shared machine vary with it); numba threads "
          f"{numba.get_num_threads()}, NUMBA_THREADING_LAYER={os.environ.get('NUMBA_THREADING_LAYER', 'default')}, "
          f"OMP_WAIT_POLICY={os.environ.get('OMP_WAIT_POLICY', 'default')}")
    grid = building_grid(seed=args.seed)
    t0 = time.perf_counter()
    lf_all = LikelihoodField(grid, LikelihoodFieldParams(max_beams=0), range_max_m=12.0)
    print(f"map: {grid.width} x {grid.height} cells at {grid.resolution} m; likelihood field built in "
          f"{(time.perf_counter() - t0) * 1e3:.0f} ms (distance field included)")

    # ---------------------------------------------------------------- scan update on the map
    true_pose = np.array([12.3, 17.1, 0.4])
    print("\nscan update (LikelihoodField.log_likelihood_endpoints; 1 or 2 threads chosen per size by timing "
          "both, hybridloc.threadchoice) on the building map")
    print(f"{'N':>8} {'beams':>6} {'ms':>9} {'M beam-evals/s':>15}")
    rows = []
    for b in tqdm(beams, desc="beams", leave=False, disable=None):
        lidar = LidarSpec(num_beams=b, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / b,
                          range_min_m=0.1, range_max_m=12.0)
        r = grid.raycast_poses(true_pose, lidar.angles, 11.9)[0].astype(np.float32)
        e = lf_all.endpoints(Scan.from_spec(r, lidar))
        for n in particles:
            poses = true_pose + rng.normal(0, [0.5, 0.5, 0.2], (n, 3))
            ms = _median_ms(lambda p=poses, e=e: lf_all.log_likelihood_endpoints(p, e), repeat)
            rows.append((n, e.shape[0], ms))
            tqdm.write(f"{n:>8} {e.shape[0]:>6} {ms:>9.3f} {n * e.shape[0] / ms / 1e3:>15.1f}")

    # ---------------------------------------------------------------- NumPy reference vs numba
    print("\nNumPy reference vs numba kernel (same input, lf_ref.cpp-like)")
    for n, b in [(5000, 180), (20000, 60)]:
        args_k = _cpp_like_input(n, b, args.seed)
        ms_np = _median_ms(lambda a=args_k: likelihood_field_numpy(*a), max(3, repeat // 5), warmup=1)
        ms_nb = _median_ms(lambda a=args_k: likelihood_field_numba(*a), repeat)
        print(f"  {n} x {b}: numpy {ms_np:8.2f} ms ({n * b / ms_np / 1e3:6.1f} M/s)   numba {ms_nb:7.3f} ms "
              f"({n * b / ms_nb / 1e3:6.1f} M/s)   speed-up {ms_np / ms_nb:5.1f}x")

    # ---------------------------------------------------------------- C++ reference, same run
    print("\nC++ reference kernel (hybridloc/bench/lf_ref.cpp, g++ -O3 -march=native -fopenmp), same input kind;")
    print("  numba 2 threads (prange) and 1 thread, each timed right after the C++ run")
    from hybridloc.mcl.likelihood import THREADS

    choice = THREADS[False]
    for n, b in [(5000, 180), (100000, 60)]:
        ref = cpp_reference(args.cpp, n, b)
        args_k = _cpp_like_input(n, b, args.seed)
        ms_par = _median_ms(lambda a=args_k: likelihood_field_numba(*a), max(repeat, 20))
        ms_ser = _median_ms(lambda a=args_k: likelihood_field_numba_serial(*a), max(repeat, 20))
        # what LikelihoodField runs at this size: the measured choice (its trials are the warm-up)
        ms_pol = _median_ms(lambda a=args_k, size=n * b: choice.run(size, likelihood_field_numba_serial,
                                                                    likelihood_field_numba, *a),
                            max(repeat, 20), warmup=2 * choice.trials)
        chosen = next((r["choice"] for r in choice.report() if r["sizes"][0] <= n * b <= r["sizes"][1]), "serial")
        if ref is None:
            print(f"  {n} x {b}: C++ reference unavailable (no g++ or no {args.cpp}); numba {ms_par:.3f} ms "
                  f"(2 threads), {ms_ser:.3f} ms (1 thread), {ms_pol:.3f} ms as chosen ({chosen})")
            continue
        ratio = ref["ms"] / ms_pol
        print(f"  {n} x {b}: C++ {ref['ms']:.3f} ms ({ref['mevals']:.1f} M/s)   numba {ms_par:.3f} ms "
              f"({n * b / ms_par / 1e3:.1f} M/s) 2 threads, {ms_ser:.3f} ms ({n * b / ms_ser / 1e3:.1f} M/s) 1 thread;"
              f"  hybridloc as chosen ({chosen}) {ms_pol:.3f} ms / C++ speed = {ratio:.2f}"
              + f"   [goal >= 1.0: {'met' if ratio >= 1.0 else 'NOT met'}]")

    # ---------------------------------------------------------------- torch backend
    _bench_torch(args, repeat)

    # ---------------------------------------------------------------- resamplers
    print("\nsystematic resampling: hybridloc (numba merge) vs filterpy (Python loop), same uniform")
    import filterpy.monte_carlo.resampling as fp

    for n in [1000, 100000]:
        w = rng.random(n) ** 4
        w /= w.sum()
        u0 = float(rng.random())
        ms_ours = _median_ms(lambda w=w, u=u0: systematic_from_uniforms(w, u), repeat)
        ms_fp = _median_ms(lambda w=w: fp.systematic_resample(w), max(3, repeat // 10), warmup=1)
        print(f"  N = {n:>6}: hybridloc {ms_ours:8.3f} ms   filterpy {ms_fp:8.2f} ms   ({ms_fp / ms_ours:.0f}x)")

    # ---------------------------------------------------------------- full update
    print("\nfull MonteCarloLocalizer.update (motion + scan + resample [+ estimate]) at 60 beams")
    lidar = LidarSpec(num_beams=360, angle_min_rad=-math.pi, angle_increment_rad=2 * math.pi / 360,
                      range_min_m=0.1, range_max_m=12.0)
    from hybridloc.mcl import ResamplingParams

    for n, start in [(100000, "tracking"), (100000, "global"), (20000, "tracking")]:
        params = MCLParams(n_particles=n, likelihood=LikelihoodFieldParams(max_beams=60),
                           resampling=ResamplingParams(ess_fraction=1.0))  # resample every step (worst case)
        loc = MonteCarloLocalizer(grid, params, np.random.default_rng(args.seed), lidar)
        if start == "tracking":
            loc.init_gaussian(true_pose, np.diag([0.1**2, 0.1**2, 0.05**2]))
        else:
            loc.init_uniform()
        pose, odom = true_pose.copy(), np.zeros(3)
        stages, totals = {}, []
        steps = 6 if args.quick else 25
        for k in range(steps + 2):
            step = np.array([0.1, 0.0, 0.02])
            pose, odom = compose(pose, step), compose(odom, step)
            r = grid.raycast_poses(pose, lidar.angles, 11.9)[0].astype(np.float32)
            t0 = time.perf_counter()
            e = loc.update(odom, Scan.from_spec(r, lidar, stamp=0.1 * k))
            dt = (time.perf_counter() - t0) * 1e3
            if k >= 2:
                totals.append(dt)
                for key, v in e.timings_ms.items():
                    stages.setdefault(key, []).append(v)
        med = {k: float(np.median(v)) for k, v in stages.items()}
        core = med.get("motion", 0) + med.get("scan", 0) + med.get("resample", 0)
        print(f"  N = {n:>6} ({start:8s}): update {np.median(totals):6.1f} ms   motion {med.get('motion', 0):5.1f}  "
              f"scan {med.get('scan', 0):5.1f}  resample {med.get('resample', 0):5.1f}  estimate "
              f"{med.get('estimate', 0):5.1f} ms;  motion+scan+resample {core:5.1f} ms"
              + (f"  [goal: update <= 10 ms: {'met' if np.median(totals) <= 10 else 'NOT met'}]"
                 if n == 100000 and start == "tracking" else ""))
    print("\nthread choices measured in this run (hybridloc.threadchoice; best times of the trials):")
    from hybridloc.hybrid.proposal import KDE_THREADS
    from hybridloc.mcl.binning import INDEX_THREADS, STATS_THREADS
    from hybridloc.mcl.motion import MOTION_THREADS
    from hybridloc.mcl.resampling import GATHER_THREADS
    from hybridloc.mcl.weights import NORMALIZE_THREADS
    from hybridloc.raycast import FAN_THREADS, RAY_THREADS

    for tc in (THREADS[False], THREADS[True], MOTION_THREADS, NORMALIZE_THREADS, GATHER_THREADS, INDEX_THREADS,
               STATS_THREADS, KDE_THREADS, RAY_THREADS,
               FAN_THREADS):
        for r in tc.report():
            print(f"  {r['kernel']:34s} {r['sizes'][0]:>10,}-{r['sizes'][1]:<11,} serial {r['serial_ms']:8.3f} ms  "
                  f"parallel {r['parallel_ms']:8.3f} ms  -> {r['choice']}")
    print(f"numba threading layer used: {numba.threading_layer()}")
    return 0
