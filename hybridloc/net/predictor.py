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
from hybridloc.geometry import wrap_angle
from hybridloc.net.checkpoint import checkpoint_modes, load_checkpoint, read_run_config
from hybridloc.net.data import PoseNormalizer, image_tensor, resize_images, scan_tensor
from hybridloc.net.mc_dropout import draw_masks, mc_mixture_moments, mc_moments, sample_cached
from hybridloc.net.model import FusionLocNet
from hybridloc.net.params import NetParams
from hybridloc.net.prediction import UNCERTAINTY_FIELDS, ModePrediction, Prediction, select_top
from hybridloc.sensors import CameraSpec, LidarSpec, valid_returns

__all__ = ["Prediction", "ModePrediction", "Predictor"]

_U_KEYS = ("u_p", "u_q", "u_p_epistemic", "u_p_aleatoric", "u_q_epistemic", "u_q_aleatoric")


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

    # ------------------------------------------------------------------ input checks
    def _check_images(self, images, n: int) -> np.ndarray | None:
        if self.mode == "scan":
            return None
        if images is None:
            raise InputError(f"this network (mode '{self.mode}') needs an image; got None "
                             "(use a scan-only run for robots without a camera)")
        a = np.asarray(images) if not isinstance(images, np.ndarray) else images
        if a.dtype != np.uint8:
            raise InputError(f"image: expected uint8 RGB, got dtype {a.dtype} (convert with "
                             "np.clip(x * 255, 0, 255).astype(np.uint8) for float images in [0, 1])")
        cam = self.camera
        want = (n, cam.height_px, cam.width_px, 3) if cam is not None else None
        if a.ndim != 4 or a.shape[0] != n or a.shape[3] != 3 or (want is not None and a.shape != want):
            raise InputError(f"image: expected shape {want[1:] if want else '(H, W, 3)'} per frame "
                             f"for this camera, got {a.shape[1:] if a.ndim == 4 else a.shape}")
        return a

    def _check_ranges(self, ranges) -> np.ndarray:
        r = np.asarray(ranges)
        if r.ndim == 1:
            r = r[None]
        if r.ndim != 2 or r.shape[1] != self.lidar.num_beams:
            raise InputError(f"ranges: expected {self.lidar.num_beams} beams per scan for this network, "
                             f"got shape {np.asarray(ranges).shape}")
        if not (np.issubdtype(r.dtype, np.floating) or np.issubdtype(r.dtype, np.integer)):
            raise InputError(f"ranges: expected numbers, got dtype {r.dtype}")
        r = r.astype(np.float32)
        if self.mode == "scan":
            nvalid = valid_returns(r, self.lidar.range_min_m, self.lidar.range_max_m).sum(1)
            if np.any(nvalid == 0):
                raise InputError(f"ranges: scan {int(np.argmax(nvalid == 0))} has no valid return; a scan-only "
                                 "network cannot localize from it")
        return r

    # ------------------------------------------------------------------ prediction
    def predict(self, image, ranges) -> Prediction:
        """One frame: image (H, W, 3) uint8 or None, ranges (B,) → Prediction."""
        imgs = None if image is None else np.asarray(image)[None]
        return self.predict_batch(imgs, np.asarray(ranges)[None])[0]

    def predict_batch(self, images, ranges, batch_size: int = 64, progress: bool = False) -> list[Prediction]:
        """N frames: images (N, H, W, 3) uint8 or None, ranges (N, B) → list of N Predictions."""
        a = self.predict_arrays(images, ranges, batch_size, progress)
        out = []
        for i in range(a["pose"].shape[0]):
            modes = tuple(ModePrediction(a["mode_pose"][i, k].copy(), *(float(a[f"mode_{f}"][i, k])
                                                                         for f in UNCERTAINTY_FIELDS),
                                         weight=float(a["mode_weight"][i, k])) for k in range(self.modes))
            out.append(Prediction(a["pose"][i].copy(), *(float(a[k][i]) for k in UNCERTAINTY_FIELDS), modes=modes,
                                  top_mode=int(a["top_mode"][i])))
        return out

    def predict_arrays(self, images, ranges, batch_size: int = 64, progress: bool = False,
                       resized: bool = False) -> dict:
        """Like predict_batch but returns arrays: pose (N, 3), u_p … heading_var_rad2 (N,) of the top mode, and
        every mode: mode_pose (N, K, 3), mode_u_p … mode_heading_var_rad2 (N, K), mode_weight (N, K),
        top_mode (N,) int (the slot the top fields copy).

        ``resized=True`` accepts images already resized to the model input (as data.load_split gives).
        """
        r = self._check_ranges(ranges)
        n = r.shape[0]
        mp = self.params.model
        if resized and self.mode != "scan":
            imgs = np.asarray(images)
            if imgs.shape != (n, mp.image_height_px, mp.image_width_px, 3) or imgs.dtype != np.uint8:
                raise InputError(f"resized images: expected ({n}, {mp.image_height_px}, {mp.image_width_px}, 3) "
                                 f"uint8, got {imgs.shape} {imgs.dtype}")
        else:
            imgs = self._check_images(images, n)
        k = self.modes
        res = {f"mode_{f}": np.empty((n, k)) for f in _U_KEYS}
        res["mode_pose"] = np.empty((n, k, 3))
        res["mode_weight"] = np.ones((n, k))
        it = range(0, n, batch_size)
        if progress:
            from tqdm import tqdm

            it = tqdm(it, desc=f"predict (T={self.mc_samples})", unit="batch", leave=False)
        for i0 in it:
            i1 = min(n, i0 + batch_size)
            img_t = None
            if imgs is not None:
                chunk = imgs[i0:i1]
                if not resized:
                    chunk = resize_images(chunk, mp.image_width_px, mp.image_height_px)
                img_t = image_tensor(torch.from_numpy(np.ascontiguousarray(chunk)))
            scan_t = scan_tensor(torch.from_numpy(r[i0:i1]), self.lidar.range_min_m, self.lidar.range_max_m)
            masks = draw_masks(self.model, self.mc_samples, i1 - i0, self.generator)
            self._store_moments(sample_cached(self.model, img_t, scan_t, masks), res, slice(i0, i1))
        res["mode_heading_var_rad2"] = res["mode_u_q"].copy()
        finite = np.all(np.isfinite(res["mode_pose"]), axis=2)
        if not np.all(finite.any(axis=1) if k > 1 else finite):
            raise InputError("network produced a non-finite pose (corrupt weights or input)")
        top = np.zeros(n, dtype=np.int64) if k == 1 else select_top(res["mode_pose"], res["mode_weight"])
        res["top_mode"] = top
        rows = np.arange(n)
        res["pose"] = res["mode_pose"][rows, top]
        for f in UNCERTAINTY_FIELDS:
            res[f] = res[f"mode_{f}"][rows, top]
        return res

    def _store_moments(self, o, res: dict, sl: slice) -> None:
        """Moments of one batch's T samples (NetOutput or MixtureOutput) into the mode arrays of ``res``."""
        s2 = self.normalizer.scale ** 2
        if len(o) == 4:  # K = 1: the paper's moments, one mode of weight 1
            m = {key: v.unsqueeze(1) for key, v in mc_moments(*o).items()}
        else:
            m = mc_mixture_moments(*o)
            res["mode_weight"][sl] = m["weight"].numpy()
        res["mode_pose"][sl, :, :2] = self.normalizer.denormalize(m["p_star"].numpy())
        q = m["q_star"].numpy()
        res["mode_pose"][sl, :, 2] = wrap_angle(np.arctan2(q[..., 1], q[..., 0]))
        for key in _U_KEYS:
            v = m[key].numpy()
            res[f"mode_{key}"][sl] = v * s2 if key.startswith("u_p") else v

    def __repr__(self):
        k = f", K={self.modes}" if self.modes > 1 else ""
        return (f"Predictor(mode={self.mode!r}{k}, T={self.mc_samples}, beams={self.lidar.num_beams}, "
                f"scale={self.normalizer.scale:.3f} m)")


def heading_std_deg(u_q: float) -> float:
    """σ_θ in degrees from u_q (first-order, see module docstring)."""
    return math.degrees(math.sqrt(max(u_q, 0.0)))
