"""HybridLocalizer.step(): median and p95 latency with the small network, T = 32 (``hybridloc bench hybrid``).


For each particle count it builds a localizer, initializes it at the first ground-truth pose,
steps through the sequence (the network runs every frame) and prints the total step latency and
its breakdown (network, MCL motion / injection / scan / network update / resampling, lost check).
Goal (issue 6): median <= 25 ms at 2k particles and 180 beams on the 2-core CPU.
"""

from __future__ import annotations

import numpy as np


def bench(model, sequence, particles, beams: int = 180, steps: int = 200, mc_samples: int = 32, seed: int = 0,
          runtime: str = "torch"):

    from hybridloc.formats import read_sequence
    from hybridloc.grid import load_map
    from hybridloc.hybrid import HybridLocalizer, HybridParams, InitParams
    from hybridloc.mcl import LikelihoodFieldParams, MCLParams
    from hybridloc.net import Gate
    from hybridloc.net.runtime import load_predictor

    if runtime == "torch":
        import torch

        torch.set_num_threads(2)
    seq = read_sequence(sequence)
    grid = load_map(seq.map_path)
    pred = load_predictor(_with_onnx(model) if runtime == "onnx" else model, runtime, mc_samples=mc_samples, seed=seed)
    gate = Gate.load(model, percentile=70)  # the run's gate.json, whichever runtime predicts
    rows = []
    for n in particles:
        mp = MCLParams(n_particles=n, likelihood=LikelihoodFieldParams(max_beams=beams))
        loc = HybridLocalizer(grid, pred, gate, seq.lidar, mp, HybridParams(init=InitParams(particles=n)),
                              np.random.default_rng(seed))
        loc.initialize(seq.gt[0], np.diag([0.05, 0.05, 0.01]))
        per_stage: dict[str, list] = {}
        total = []
        k_max = min(len(seq), steps + 5)
        for k in range(k_max):
            f = seq[k]
            est = loc.step(f.image, f.scan, f.odom, stamp=f.t)
            if k < 5:  # warm-up (JIT, caches)
                continue
            total.append(est.timings_ms["total_ms"])
            for key, v in est.timings_ms.items():
                per_stage.setdefault(key, []).append(v)
        tot = np.array(total)
        rows.append((n, float(np.median(tot)), float(np.percentile(tot, 95)),
                     {k: (float(np.median(v)), len(v)) for k, v in per_stage.items()}))
    return rows


def _with_onnx(model):
    """The run folder if it holds model.onnx, else a temporary folder with the run's export (printed)."""
    import shutil
    import tempfile
    from pathlib import Path

    from hybridloc.net.export import export_onnx
    from hybridloc.net.onnx_predictor import ONNX_FILE

    if (Path(model) / ONNX_FILE).is_file():
        return model
    tmp = Path(tempfile.mkdtemp(prefix="hybridloc-onnx-"))
    export_onnx(model, tmp / ONNX_FILE)
    shutil.copy(Path(model) / "gate.json", tmp / "gate.json")
    print(f"exported {model} to {tmp / ONNX_FILE} (no {ONNX_FILE} in the run folder)")
    return tmp


HELP = "HybridLocalizer.step() latency and its breakdown at 2k / 20k particles"


def add_arguments(ap) -> None:
    ap.add_argument("--model", default=None, help="run folder (default: the shipped models/restaurant_small)")
    ap.add_argument("--sequence", default=None, help="sequence (default: the demo sequence, simulated once)")
    ap.add_argument("--particles", type=int, nargs="+", default=[2000, 20000])
    ap.add_argument("--beams", type=int, default=180)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--mc-samples", type=int, default=32)
    from hybridloc.net.runtime import RUNTIMES

    ap.add_argument("--runtime", choices=list(RUNTIMES), nargs="+", default=["torch"],
                    help="network runtime(s), each timed in this run (onnx: RUN/model.onnx, from 'hybridloc export')")


def run(a) -> int:
    from pathlib import Path

    from hybridloc.apps.demo import demo_sequence, shipped_model

    model = a.model or shipped_model()
    seq = a.sequence or demo_sequence(Path("reports/demo/data"))
    for rt in a.runtime:
        for n, med, p95, stages in bench(model, seq, a.particles, a.beams, a.steps, a.mc_samples, runtime=rt):
            print(f"N={n:6d} beams={a.beams} T={a.mc_samples} {rt:5s}: step median {med:.1f} ms, p95 {p95:.1f} ms")
            steps = stages["total_ms"][1]
            print(f"   breakdown (median ms over the steps that ran the stage, of {steps}): " + ", ".join(
                f"{k}={v:.2f}" + (f" ({c})" if c != steps else "") for k, (v, c) in stages.items() if k != "total_ms"))
    return 0
