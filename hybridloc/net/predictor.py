"""Loading a trained run and predicting pose + uncertainty with cached-encoder MC dropout.

Units of a :class:`Prediction`:

- ``pose`` (3,): x, y (m), θ = atan2 of q* (rad, wrapped to (−π, π]).
- ``u_p`` (m²): the paper's position uncertainty, de-normalized (× position scale²). It is the total
  variance of both coordinates (trace of the 2×2 covariance); an isotropic Gaussian reading gives
  σ_x² = σ_y² = u_p / 2.
- ``u_q`` (dimensionless): the same for q = (cos θ, sin θ).
- ``heading_var_rad2`` = u_q. For a unit vector q, a small heading perturbation δθ moves q by
  |δθ| (‖q(θ+δθ) − q(θ)‖ = 2|sin(δθ/2)| ≈ |δθ|), so var(θ) ≈ E‖δq‖² = u_q, the sum of the two
  component variances. The first-order approximation holds while u_q ≪ 1 (σ_θ below ~30°); beyond
  that the heading is barely known and u_q underestimates var(θ) (a uniform heading has
  var(θ) = π²/3 ≈ 3.29 but E‖δq‖² = 2).

A mixture network (``model.modes`` K > 1, docs/network_modes.md) gives these per mode
(:class:`~hybridloc.net.prediction.ModePrediction` in ``Prediction.modes``, each mode's moments over the
T samples of its own output slot, weight = mean of its softmax weight over the T samples); the
top-level fields of a :class:`Prediction` are those of the top-weight mode.

The gate (:class:`hybridloc.net.gate.Gate`, RUN/gate.json) is separate: the predictor only predicts.

Bad input raises InputError: an image that is not (H, W, 3) uint8 with the camera's H × W, a missing
image for a fusion/image model, a scan with the wrong beam count or a non-numeric dtype, a scan with no
valid beam for a scan-only model. NaN / ±inf / out-of-interval ranges are "no return" (documented
conversion, they feed the validity channel). An image given to a scan-only model is ignored.
Weights that give a non-finite pose raise InputError (K = 1; for K > 1 when no mode of a frame has a
finite pose). A K > 1 frame with some non-finite modes or NaN weights is passed through as it is (the
top mode is chosen among the finite ones, :func:`~hybridloc.net.prediction.select_top`): the hybrid
flags it.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import torch

from hybridloc.errors import CheckpointError, HybridlocError, InputError
from hybridloc.net.checkpoint import checkpoint_modes, load_checkpoint, read_run_config
from hybridloc.net.data import PoseNormalizer, image_tensor, scan_tensor
from hybridloc.net.inputs import check_ranges, model_images
from hybridloc.net.mc_dropout import draw_masks, sample_cached
from hybridloc.net.model import FusionLocNet
from hybridloc.net.moments import finish_arrays, new_arrays, predictions, store_moments
from hybridloc.net.params import NetParams
from hybridloc.net.prediction import ModePrediction, Prediction
from hybridloc.sensors import CameraSpec, LidarSpec

__all__ = ["Prediction", "ModePrediction", "Predictor"]

class Predictor:
    """A trained network with its normalization and sensors.

    Args:
        model: FusionLocNet (put in eval mode here).
        params: its NetParams.
        normalizer: PoseNormalizer from the training split.
        lidar, camera: sensors the network was trained on (camera None for scan-only data).
        mc_samples: T, MC-dropout samples per frame.
        seed: seeds the torch.Generator that draws the dropout masks.
    """

    def __init__(self, model: FusionLocNet, params: NetParams, normalizer: PoseNormalizer, lidar: LidarSpec,
                 camera: CameraSpec | None, mc_samples: int = 32, seed: int = 0):
        if mc_samples < 1:
            raise InputError(f"mc_samples must be >= 1, got {mc_samples}")
        self.model = model.eval()
        self.params = params
        self.normalizer = normalizer
        self.lidar = lidar
        self.camera = camera
        self.mc_samples = int(mc_samples)
        self.generator = torch.Generator().manual_seed(int(seed))

    @property
    def mode(self) -> str:
        return self.params.model.mode

    @property
    def modes(self) -> int:
        """K, the number of mixture modes of the network."""
        return int(self.params.model.modes)

    @classmethod
    def load(cls, run_dir, mc_samples: int = 32, seed: int = 0, checkpoint: str = "best") -> Predictor:
        """Load RUN/config.yaml + RUN/<checkpoint>.pt (falls back to last.pt when best.pt is missing).

        CheckpointError when the run is incomplete or the checkpoint belongs to another configuration.
        The gate is loaded apart: :meth:`hybridloc.net.gate.Gate.load`.
        """
        run_dir = Path(run_dir)
        params = read_run_config(run_dir)
        path = run_dir / f"{checkpoint}.pt"
        if not path.is_file() and checkpoint == "best":
            path = run_dir / "last.pt"
        ckpt = load_checkpoint(path, expect=params)
        return cls.from_checkpoint(ckpt, mc_samples=mc_samples, seed=seed, where=str(path), params=params)

    @classmethod
    def from_checkpoint(cls, ckpt: dict, mc_samples: int = 32, seed: int = 0, where: str = "checkpoint",
                        params: NetParams | None = None) -> Predictor:
        from hybridloc.config import load_params

        if params is None:
            params = load_params(NetParams, ckpt["net_params"], where)
        if checkpoint_modes(ckpt) != params.model.modes:
            raise CheckpointError(f"{where}: checkpoint has K = {checkpoint_modes(ckpt)} mixture modes (model.modes), "
                                  f"the configuration asks for K = {params.model.modes}")
        model = FusionLocNet(params.model)
        try:
            model.load_state_dict(ckpt["state_dict"], strict=True)
        except (RuntimeError, KeyError) as e:
            raise CheckpointError(f"{where}: weights do not fit the configuration ({str(e).splitlines()[0]})"
                                  ) from None
        try:
            lidar = LidarSpec.from_dict(ckpt["lidar"])
            camera = CameraSpec.from_dict(ckpt["camera"]) if ckpt.get("camera") else None
            norm = PoseNormalizer.from_dict(ckpt["normalizer"])
        except (HybridlocError, KeyError, TypeError, ValueError) as e:
            raise CheckpointError(f"{where}: malformed sensor or normalizer entry ({type(e).__name__}: {e})"
                                  ) from None
        if norm.mean.shape != (2,) or not np.all(np.isfinite(norm.mean)) or not (
                math.isfinite(norm.scale) and norm.scale > 0):
            raise CheckpointError(f"{where}: normalizer must have a finite mean (2,) and scale > 0, got "
                                  f"{ckpt['normalizer']}")
        return cls(model, params, norm, lidar, camera, mc_samples, seed)

    # ------------------------------------------------------------------ prediction
    def predict(self, image, ranges) -> Prediction:
        """One frame: image (H, W, 3) uint8 or None, ranges (B,) → Prediction."""
        imgs = None if image is None else np.asarray(image)[None]
        return self.predict_batch(imgs, np.asarray(ranges)[None])[0]

    def predict_batch(self, images, ranges, batch_size: int = 64, progress: bool = False) -> list[Prediction]:
        """N frames: images (N, H, W, 3) uint8 or None, ranges (N, B) → list of N Predictions."""
        return predictions(self.predict_arrays(images, ranges, batch_size, progress), self.modes)

    def predict_arrays(self, images, ranges, batch_size: int = 64, progress: bool = False,
                       resized: bool = False) -> dict:
        """Like predict_batch but returns arrays: pose (N, 3), u_p … heading_var_rad2 (N,) of the top mode, and
        every mode: mode_pose (N, K, 3), mode_u_p … mode_heading_var_rad2 (N, K), mode_weight (N, K),
        top_mode (N,) int (the slot the top fields copy).

        ``resized=True`` accepts images already resized to the model input (as data.load_split gives).
        """
        r = check_ranges(ranges, self.lidar, self.mode)
        n = r.shape[0]
        mp = self.params.model
        imgs = model_images(images, n, self.mode, self.camera, mp.image_width_px, mp.image_height_px, resized)
        res = new_arrays(n, self.modes)
        it = range(0, n, batch_size)
        if progress:
            from tqdm import tqdm

            it = tqdm(it, desc=f"predict (T={self.mc_samples})", unit="batch", leave=False)
        for i0 in it:
            i1 = min(n, i0 + batch_size)
            img_t = None if imgs is None else image_tensor(torch.from_numpy(np.ascontiguousarray(imgs[i0:i1])))
            scan_t = scan_tensor(torch.from_numpy(r[i0:i1]), self.lidar.range_min_m, self.lidar.range_max_m)
            masks = draw_masks(self.model, self.mc_samples, i1 - i0, self.generator)
            o = sample_cached(self.model, img_t, scan_t, masks)
            store_moments([x.numpy() for x in o], res, slice(i0, i1), self.normalizer.scale, self.normalizer.mean)
        return finish_arrays(res, self.modes)

    def __repr__(self):
        k = f", K={self.modes}" if self.modes > 1 else ""
        return (f"Predictor(mode={self.mode!r}{k}, T={self.mc_samples}, beams={self.lidar.num_beams}, "
                f"scale={self.normalizer.scale:.3f} m)")


def heading_std_deg(u_q: float) -> float:
    """σ_θ in degrees from u_q (first-order, see module docstring)."""
    return math.degrees(math.sqrt(max(u_q, 0.0)))
