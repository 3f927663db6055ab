"""Network benchmark: prediction latency for one frame with T MC-dropout samples (default 32),
cached encoders (encoders once, dropout + heads T times, batched) versus the naive T full passes.

Run: ``hybridloc bench net`` [--configs small faithful] [--T 32]
[--repeat 5] [--threads 2]. A config is a name in configs/net/ or a YAML path.
Random weights (latency does not depend on training); 1150-beam scan, 320 x 240 camera image.
Prints, per configuration: parameters, median / min latency (ms) of the cached Predictor.predict
(end to end: resize, preprocessing, T samples, moments), of the cached sampler alone, of the naive
sampler, and the speed-up.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

from hybridloc.resources import resource_path

HELP = "network: one-frame latency with T MC-dropout samples, cached encoders vs naive T passes"


def _time(fn, repeat):
    fn()  # warm-up
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(1000 * (time.perf_counter() - t0))
    return statistics.median(ts), min(ts)


def bench(config: str, t: int = 32, repeat: int = 5, naive_repeat: int | None = None) -> dict:
    import torch

    from hybridloc.net.data import PoseNormalizer, image_tensor, resize_images, scan_tensor
    from hybridloc.net.mc_dropout import draw_masks, sample_cached, sample_naive
    from hybridloc.net.predictor import Predictor
    from hybridloc.net.train import build_model, fit_scan_wrap
    from hybridloc.sensors import CameraSpec, LidarSpec

    path = Path(config) if config.endswith((".yaml", ".yml")) else resource_path("configs", f"net/{config}.yaml")
    from hybridloc.schema import load_config

    lidar, cam = LidarSpec(), CameraSpec()
    params = fit_scan_wrap(load_config(path).require("net"), lidar)
    model = build_model(params, seed=0).eval()
    g = np.random.default_rng(0)
    image = g.integers(0, 256, cam.shape, dtype=np.uint8)
    ranges = g.uniform(0.5, 11.0, lidar.num_beams).astype(np.float32)
    pred = Predictor(model, params, PoseNormalizer(np.zeros(2), 1.0), lidar, cam, mc_samples=t, seed=0)
    mp = params.model
    img_t = image_tensor(torch.from_numpy(resize_images(image[None], mp.image_width_px, mp.image_height_px)))
    scan_t = scan_tensor(torch.from_numpy(ranges[None]), lidar.range_min_m, lidar.range_max_m)
    gen = torch.Generator().manual_seed(0)
    masks = draw_masks(model, t, 1, gen)
    e2e = _time(lambda: pred.predict(image, ranges), repeat)
    cached = _time(lambda: sample_cached(model, img_t, scan_t, masks), repeat)
    naive = _time(lambda: sample_naive(model, img_t, scan_t, masks), naive_repeat or repeat)
    return {"config": config, "params_M": sum(p.numel() for p in model.parameters()) / 1e6, "T": t,
            "predict_ms": e2e, "cached_ms": cached, "naive_ms": naive, "speedup": naive[0] / cached[0]}


def add_arguments(p) -> None:
    p.add_argument("--configs", nargs="+", default=["small", "faithful"], help="names in configs/net or YAML paths")
    p.add_argument("--T", type=int, default=32, help="MC-dropout samples")
    p.add_argument("--repeat", type=int, default=5, help="timed repetitions (median)")
    p.add_argument("--threads", type=int, default=2, help="torch threads")


def run(a) -> int:
    import torch

    torch.set_num_threads(a.threads)
    print(f"one frame, T = {a.T}, torch threads = {a.threads}; median (min) ms")
    for c in a.configs:
        r = bench(c, a.T, a.repeat, naive_repeat=2 if c == "faithful" else None)
        print(f"{c:9s} {r['params_M']:6.2f} M params | Predictor.predict (cached, end to end) "
              f"{r['predict_ms'][0]:8.1f} ({r['predict_ms'][1]:.1f}) | cached sampler {r['cached_ms'][0]:8.1f} "
              f"({r['cached_ms'][1]:.1f}) | naive T passes {r['naive_ms'][0]:9.1f} ({r['naive_ms'][1]:.1f}) | "
              f"speed-up x{r['speedup']:.1f}", flush=True)
    return 0
