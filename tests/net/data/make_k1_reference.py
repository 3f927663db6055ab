"""Writes k1_reference.npz: the shipped run's predictions on a fixed seeded batch, made with the code
before issue 16 (mixture heads), so that tests/net/test_k1_compat.py holds K = 1 to it.

Made with the code of main at commit 55610cb (a checkout in /work/main) from this worktree:
    PYTHONPATH=/work/main python tests/net/data/make_k1_reference.py tests/net/data/k1_reference.npz
(the weights are models/restaurant_small of this checkout; the inputs come from :func:`reference_inputs`).
The pre-redesign checkout (/work/baseline) gives the same arrays, bit for bit.
"""

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
KEYS = ("pose", "u_p", "u_q", "u_p_epistemic", "u_p_aleatoric", "u_q_epistemic", "u_q_aleatoric", "heading_var_rad2")
MC_SAMPLES, SEED = 8, 3


def reference_inputs(camera, lidar, n: int = 6):
    """Seeded images (n, H, W, 3) uint8 and ranges (n, B) float32 (5 % NaN, some beyond range_max)."""
    g = np.random.default_rng(20160)
    imgs = g.integers(0, 256, (n, camera.height_px, camera.width_px, 3), dtype=np.uint8)
    ranges = g.uniform(0.0, lidar.range_max_m * 1.1, (n, lidar.num_beams)).astype(np.float32)
    ranges[g.random(ranges.shape) < 0.05] = np.nan
    return imgs, ranges


def main(out):
    from hybridloc.net.predictor import Predictor

    pred = Predictor.load(ROOT / "models" / "restaurant_small", mc_samples=MC_SAMPLES, seed=SEED)
    a = pred.predict_arrays(*reference_inputs(pred.camera, pred.lidar), batch_size=4)
    np.savez(out, **{k: a[k] for k in KEYS})


if __name__ == "__main__":
    main(sys.argv[1])
