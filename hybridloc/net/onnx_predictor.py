"""The network without torch: an exported model (``hybridloc export``) run by onnxruntime and NumPy.

:class:`OnnxPredictor` is a drop-in for :class:`hybridloc.net.Predictor` wherever a predictor is used
(:class:`hybridloc.hybrid.HybridLocalizer`, ``HybridLocalizer.from_config(..., runtime="onnx")``,
``hybridloc replay --runtime onnx``): the same ``predict`` / ``predict_batch`` / ``predict_arrays``, the same
input checks and errors (:mod:`hybridloc.net.inputs`), the same moments and top-mode choice
(:mod:`hybridloc.net.moments`), and it keeps every mode of a mixture network. It imports neither torch nor
the training code, so a robot needs only ``pip install onnxruntime`` beside hybridloc's numeric stack.

What differs from the torch predictor: the dropout keep-masks (T, N, Z) are Bernoulli(1 − p) draws of a
NumPy generator seeded by ``seed`` (the torch predictor draws them from a torch.Generator), so the two give
the same distribution of samples but not the same samples; for the same masks they agree to float32
round-off (tests/net/test_onnx_predictor.py: rtol 1e-4 on the samples). The graph takes one frame per call
(N = 1; T is dynamic), so a batch is run frame by frame.

Units are those of :class:`~hybridloc.net.prediction.Prediction`: pose (m, m, rad), u_p (m²), u_q
(dimensionless, ≈ heading variance in rad²).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from hybridloc.errors import CheckpointError, ConfigError, HybridlocError, InputError
from hybridloc.net.inputs import check_ranges, image_array, model_images, scan_array
from hybridloc.net.moments import finish_arrays, new_arrays, predictions, store_moments
from hybridloc.net.prediction import Prediction
from hybridloc.sensors import CameraSpec, LidarSpec

__all__ = ["OnnxPredictor", "ONNX_FILE"]

#: the file name ``HybridLocalizer.from_config(run_dir, runtime="onnx")`` looks for in a run folder
ONNX_FILE = "model.onnx"

_REQUIRED = ("hybridloc_mode", "position_scale", "position_center_x", "position_center_y", "dropout_p", "z_dim",
             "lidar", "image_width_px", "image_height_px")


def _session(path: Path, threads: int | None):
    try:
        import onnxruntime as ort
    except ImportError:
        raise ConfigError("the ONNX backend needs onnxruntime: pip install onnxruntime (or 'hybridloc[onnx]')"
                          ) from None
    so = ort.SessionOptions()
    if threads is not None:
        so.intra_op_num_threads = int(threads)
    so.log_severity_level = 3  # warnings of the runtime's graph optimizer are not the user's business
    # onnxruntime's pool threads spin-wait after each run by default, taking the cores from the particle
    # filter's numba kernels that run next (measured: the scan update 3.8x slower at 2k particles)
    so.add_session_config_entry("session.intra_op.allow_spinning", "0")
    so.add_session_config_entry("session.inter_op.allow_spinning", "0")
    try:
        return ort.InferenceSession(str(path), so, providers=["CPUExecutionProvider"])
    except Exception as e:  # onnxruntime raises its own exception types for unreadable or invalid files
        raise CheckpointError(f"{path}: not a readable ONNX model ({type(e).__name__}: {str(e).splitlines()[0]})"
                              ) from None


class OnnxPredictor:
    """An exported network (``hybridloc export --run RUN --out FILE.onnx``) with its normalization and sensors.

    Args:
        path: the .onnx file.
        mc_samples: T, MC-dropout samples per frame (>= 1).
        seed: seeds the NumPy generator of the dropout masks (same seed, same predictions).
        threads: onnxruntime's intra-op threads (None: its default, one per core). One frame a call is
            fastest on one (measured on 2 cores: 1.05 ms a frame at T = 32 against 1.16 on two and 1.33
            with the default), and leaves the other core to the particle filter.

    CheckpointError when the file is missing, unreadable, or was exported before the sensors were written
    into it (re-export it with ``hybridloc export``).
    """

    def __init__(self, path, mc_samples: int = 32, seed: int = 0, threads: int | None = 1):
        if mc_samples < 1:
            raise InputError(f"mc_samples must be >= 1, got {mc_samples}")
        self.path = Path(path)
        if not self.path.is_file():
            raise CheckpointError(f"{self.path}: no such ONNX model (write one with: hybridloc export --run RUN "
                                  f"--out {self.path})")
        self.session = _session(self.path, threads)
        meta = self.session.get_modelmeta().custom_metadata_map
        missing = [k for k in _REQUIRED if k not in meta]
        if missing:
            raise CheckpointError(f"{self.path}: exported without {', '.join(missing)}; re-export it with this "
                                  "version: hybridloc export --run RUN --out FILE.onnx")
        try:
            self.mode = meta["hybridloc_mode"]
            self.modes = int(meta.get("modes", "1"))
            self.scale = float(meta["position_scale"])
            self.center = np.array([float(meta["position_center_x"]), float(meta["position_center_y"])])
            self.dropout_p = float(meta["dropout_p"])
            self.z_dim = int(meta["z_dim"])
            self.lidar = LidarSpec.from_dict(json.loads(meta["lidar"]))
            cam = json.loads(meta.get("camera", "null"))
            self.camera = CameraSpec.from_dict(cam) if cam else None
            self.input_hw = (int(meta["image_height_px"]), int(meta["image_width_px"]))
        except (HybridlocError, KeyError, TypeError, ValueError) as e:
            raise CheckpointError(f"{self.path}: malformed metadata ({type(e).__name__}: {e})") from None
        if not (math.isfinite(self.scale) and self.scale > 0 and np.all(np.isfinite(self.center))
                and 0.0 <= self.dropout_p < 1.0 and self.mode in ("fusion", "scan", "image")):
            raise CheckpointError(f"{self.path}: metadata out of range (mode {self.mode!r}, scale {self.scale}, "
                                  f"centre {self.center.tolist()}, dropout p {self.dropout_p})")
        self.inputs = [i.name for i in self.session.get_inputs()]
        self.outputs = [o.name for o in self.session.get_outputs()]
        self.mc_samples = int(mc_samples)
        self.rng = np.random.default_rng(int(seed))

    def draw_masks(self, t: int) -> np.ndarray:
        """Keep-masks (T, 1, Z) float32 (1 = keep, probability 1 − p) from this predictor's generator."""
        return (self.rng.random((t, 1, self.z_dim)) >= self.dropout_p).astype(np.float32)

    def samples(self, image_f: np.ndarray | None, scan_f: np.ndarray | None, masks: np.ndarray) -> list:
        """The graph's outputs [p, s_p, q, s_q(, logits)] with leading dims (T, 1) for one frame: image_f
        (1, 3, h, w) and scan_f (1, 2, B) as :mod:`hybridloc.net.inputs` makes them, masks (T, 1, Z)."""
        feed = {"masks": np.ascontiguousarray(masks, dtype=np.float32)}
        if "image" in self.inputs:
            feed["image"] = image_f
        if "scan" in self.inputs:
            feed["scan"] = scan_f
        return self.session.run(self.outputs, feed)

    def predict(self, image, ranges) -> Prediction:
        """One frame: image (H, W, 3) uint8 or None, ranges (B,) → Prediction."""
        imgs = None if image is None else np.asarray(image)[None]
        return self.predict_batch(imgs, np.asarray(ranges)[None])[0]

    def predict_batch(self, images, ranges, batch_size: int = 64, progress: bool = False) -> list[Prediction]:
        """N frames: images (N, H, W, 3) uint8 or None, ranges (N, B) → list of N Predictions."""
        return predictions(self.predict_arrays(images, ranges, progress=progress), self.modes)

    def predict_arrays(self, images, ranges, batch_size: int = 64, progress: bool = False,
                       resized: bool = False) -> dict:
        """The arrays of :meth:`hybridloc.net.Predictor.predict_arrays` (``batch_size`` is accepted for the same
        signature; frames run one at a time)."""
        r = check_ranges(ranges, self.lidar, self.mode)
        n = r.shape[0]
        imgs = model_images(images, n, self.mode, self.camera, self.input_hw[1], self.input_hw[0], resized)
        res = new_arrays(n, self.modes)
        it = range(n)
        if progress:
            from tqdm import tqdm

            it = tqdm(it, desc=f"predict onnx (T={self.mc_samples})", unit="frame", leave=False)
        for i in it:
            img_f = None if imgs is None else image_array(imgs[i:i + 1])
            scan_f = scan_array(r[i:i + 1], self.lidar.range_min_m, self.lidar.range_max_m)
            out = self.samples(img_f, scan_f, self.draw_masks(self.mc_samples))
            store_moments(out, res, slice(i, i + 1), self.scale, self.center)
        return finish_arrays(res, self.modes)

    def __repr__(self):
        k = f", K={self.modes}" if self.modes > 1 else ""
        return (f"OnnxPredictor({str(self.path)!r}, mode={self.mode!r}{k}, T={self.mc_samples}, "
                f"beams={self.lidar.num_beams}, scale={self.scale:.3f} m)")
