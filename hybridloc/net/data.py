"""Data pipeline of the network: sequences on disk → in-memory arrays → normalized tensors.

- Images are resized once to the configuration's (image_height_px, image_width_px) with
  ``cv2.INTER_AREA`` and kept as uint8; :func:`image_tensor` makes (N, 3, h, w) float
  ((x/255 − 0.5) / 0.25).
- Scans: :func:`scan_tensor` makes (N, 2, B): channel 0 = range / range_max with every no-return beam
  (NaN, ±inf, <= range_min, >= range_max) set to 0, channel 1 = the validity mask.
- Poses: :class:`PoseNormalizer` maps (x, y) to ((x, y) − mean) / scale with a single scalar scale
  (the RMS distance of the training positions from their mean), so a variance in normalized units
  times scale² is a variance in m². Orientation targets are q = [cos θ, sin θ] (not normalized).
- Augmentation (training only, from a torch.Generator): colour jitter (brightness, contrast,
  saturation), Gaussian range noise on valid beams, and a random share of dropped beams (set to NaN).
- Rotation augmentation (:func:`rotate_batch`): a share of the training scans is shifted circularly by
  k beams, which is exactly the scan of the robot turned by k·Δ on the spot (360° LiDAR at the robot
  centre), and the orientation target turns with it; in fusion mode the image of such a sample is
  blanked (it shows the old heading), so the network also learns to localize when the image carries
  no information (modality dropout). Without it the network must see every position at every
  heading and it memorizes the training trajectories.
- Map-rendered samples (:func:`map_scan_batch`): scans ray-cast on the dataset's occupancy grid at
  poses drawn uniformly over its free space, with a few person-sized occluders, and a blank image.
  A pose regressor only interpolates between the poses it was trained on; the recorded trajectories
  cover a small part of a building, so test frames a few metres off them are guessed. The map covers
  all of it. Everything a robot owner needs is the map MCL uses anyway. The image of such a sample
  is blank (mean grey), as for rotated samples. In the simulator the map is the world the LiDAR is
  simulated in, so these scans are close to real ones; on a real SLAM map they are approximate (the
  beam noise and dropped beams of :func:`augment_batch` are applied to them as to recorded scans).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from hybridloc.errors import InputError, SequenceError
from hybridloc.net.inputs import IMG_MEAN, IMG_STD, resize_images  # noqa: F401  (resize_images: torch-free, re-exported)
from hybridloc.net.mapscans import map_scan_batch  # noqa: F401  (torch-free; re-exported here)
from hybridloc.sensors import CameraSpec, LidarSpec

__all__ = ["PoseNormalizer", "FrameArrays", "resize_images", "image_tensor", "scan_tensor", "pose_targets",
           "augment_batch", "rotate_batch", "covers_360", "rotation_ok", "map_scan_batch", "load_split"]



@dataclass
class PoseNormalizer:
    """p_norm = (p − mean) / scale.  mean (2,) in m, scale in m (scalar)."""

    mean: np.ndarray
    scale: float

    @classmethod
    def fit(cls, poses: np.ndarray) -> PoseNormalizer:
        """Fit on training poses (N, 3) (or (N, 2))."""
        xy = np.asarray(poses, dtype=np.float64)[:, :2]
        if xy.shape[0] == 0 or not np.all(np.isfinite(xy)):
            raise InputError("PoseNormalizer.fit: need at least one finite training pose")
        mean = xy.mean(0)
        scale = float(np.sqrt(((xy - mean) ** 2).sum(1).mean()))
        return cls(mean, max(scale, 1e-3))

    def to_dict(self) -> dict:
        return {"mean": [float(v) for v in self.mean], "scale": float(self.scale)}

    @classmethod
    def from_dict(cls, d: dict) -> PoseNormalizer:
        return cls(np.asarray(d["mean"], dtype=np.float64), float(d["scale"]))

    def normalize(self, xy: np.ndarray) -> np.ndarray:
        return (np.asarray(xy, dtype=np.float64) - self.mean) / self.scale

    def denormalize(self, xy_n: np.ndarray) -> np.ndarray:
        return np.asarray(xy_n, dtype=np.float64) * self.scale + self.mean


def image_tensor(images_u8: torch.Tensor) -> torch.Tensor:
    """(N, h, w, 3) uint8 → (N, 3, h, w) float32 normalized."""
    return (images_u8.permute(0, 3, 1, 2).float() / 255.0 - IMG_MEAN) / IMG_STD


def scan_tensor(ranges: torch.Tensor, range_min_m: float, range_max_m: float) -> torch.Tensor:
    """(N, B) ranges (m, NaN/inf allowed) → (N, 2, B) float32 [range/range_max (0 if no return), valid]."""
    r = ranges.float()
    valid = torch.isfinite(r) & (r > range_min_m) & (r < range_max_m)
    rn = torch.where(valid, r / range_max_m, torch.zeros_like(r))
    return torch.stack([rn, valid.float()], dim=1)


def pose_targets(poses: np.ndarray, norm: PoseNormalizer) -> tuple[torch.Tensor, torch.Tensor]:
    """Poses (N, 3) → p (N, 2) normalized, q (N, 2) = [cos θ, sin θ] (float32 tensors)."""
    poses = np.asarray(poses, dtype=np.float64)
    p = torch.from_numpy(norm.normalize(poses[:, :2]).astype(np.float32))
    q = torch.from_numpy(np.stack([np.cos(poses[:, 2]), np.sin(poses[:, 2])], 1).astype(np.float32))
    return p, q


def augment_batch(images_f: torch.Tensor | None, ranges: torch.Tensor, tp, g: torch.Generator):
    """Training augmentation. images_f (N, 3, h, w) normalized float, ranges (N, B) raw metres.

    Returns (images_f, ranges) new tensors. ``tp`` is a TrainParams.
    """
    n = ranges.shape[0]
    if images_f is not None:
        x = images_f * IMG_STD + IMG_MEAN  # back to [0, 1]
        if tp.jitter_brightness > 0:
            b = 1 + (torch.rand(n, 1, 1, 1, generator=g) * 2 - 1) * tp.jitter_brightness
            x = x * b
        if tp.jitter_contrast > 0:
            c = 1 + (torch.rand(n, 1, 1, 1, generator=g) * 2 - 1) * tp.jitter_contrast
            m = x.mean(dim=(1, 2, 3), keepdim=True)
            x = (x - m) * c + m
        if tp.jitter_saturation > 0:
            s = 1 + (torch.rand(n, 1, 1, 1, generator=g) * 2 - 1) * tp.jitter_saturation
            gray = x.mean(dim=1, keepdim=True)
            x = (x - gray) * s + gray
        images_f = (x.clamp(0, 1) - IMG_MEAN) / IMG_STD
    r = ranges.clone()
    if tp.scan_noise_m > 0:
        r = r + torch.randn(r.shape, generator=g) * tp.scan_noise_m
    if tp.beam_drop_max > 0:
        share = torch.rand(n, 1, generator=g) * tp.beam_drop_max
        r = torch.where(torch.rand(r.shape, generator=g) < share, torch.full_like(r, float("nan")), r)
    return images_f, r


def covers_360(lidar: LidarSpec) -> bool:
    """True when the beams cover 360° within half a beam: the first and the last beam are neighbours."""
    return bool(abs(abs(lidar.num_beams * lidar.angle_increment_rad) - 2 * np.pi)
                <= 0.5 * abs(lidar.angle_increment_rad))


def rotation_ok(lidar: LidarSpec) -> bool:
    """True when a circular shift of the scan is an exact rotation of the robot: the beams cover 360°
    (:func:`covers_360`) and the sensor sits on the robot's rotation axis (within 1 mm)."""
    return bool(covers_360(lidar) and np.hypot(*lidar.mount_pose[:2]) < 1e-3)


def rotate_batch(images_f: torch.Tensor | None, ranges: torch.Tensor, q: torch.Tensor, share: float,
                 angle_increment_rad: float, g: torch.Generator):
    """Rotate a random ``share`` of the samples on the spot by k·Δ, k uniform in [0, B).

    ranges (N, B) → r'_i = r_(i+k) mod B; q (N, 2) = [cos θ, sin θ] → [cos(θ + kΔ), sin(θ + kΔ)];
    images_f (N, 3, h, w) of rotated samples → 0 (mean grey). Returns new (images_f, ranges, q).
    """
    n, b = ranges.shape
    sel = torch.rand(n, generator=g) < share
    if not bool(sel.any()):
        return images_f, ranges, q
    k = torch.randint(0, b, (n,), generator=g) * sel
    idx = (torch.arange(b)[None, :] + k[:, None]) % b
    ranges = torch.gather(ranges, 1, idx)
    d = k.double() * angle_increment_rad
    c, s = torch.cos(d), torch.sin(d)
    qd = q.double()
    q = torch.stack([c * qd[:, 0] - s * qd[:, 1], s * qd[:, 0] + c * qd[:, 1]], 1).to(q.dtype)
    if images_f is not None:
        images_f = torch.where(sel[:, None, None, None], torch.zeros_like(images_f), images_f)
    return images_f, ranges, q


@dataclass
class FrameArrays:
    """All frames of a split in memory.

    images: (N, h, w, 3) uint8 resized, or None; ranges: (N, B) float32 (m); poses: (N, 3) ground truth;
    seq: (N,) int index into ``names``; names: sequence names; lidar / camera: the sensors;
    map_path: the map YAML of the first sequence (None when the sequences name none).
    """

    images: np.ndarray | None
    ranges: np.ndarray
    poses: np.ndarray
    seq: np.ndarray
    names: list
    lidar: LidarSpec
    camera: CameraSpec | None
    map_path: object = None

    def __len__(self):
        return int(self.ranges.shape[0])


def load_split(dataset_path, split: str, mp, stride: int = 1, progress: bool = True) -> FrameArrays:
    """Load every sequence of ``split`` of the dataset folder (formats.sequence.Dataset).

    ``mp`` is a ModelParams (mode and image size). Raises SequenceError when the split is empty,
    frames have no ground truth, sensors differ between sequences or images are missing for a
    mode that needs them.
    """
    from hybridloc.formats.sequence import Dataset

    ds = Dataset(dataset_path)
    seqs = ds.sequences(split)
    if not seqs:
        raise SequenceError(f"{dataset_path}: split '{split}' has no sequences")
    need_img = mp.mode in ("fusion", "image")
    imgs, rngs, poses, seq_idx, names = [], [], [], [], []
    lidar = camera = map_path = None
    for k, s in enumerate(seqs):
        if s.gt is None:
            raise SequenceError(f"{dataset_path}/{s.name}: no ground-truth poses; cannot train or evaluate")
        if lidar is None:
            lidar, camera, map_path = s.lidar, s.camera, s.map_path
        elif s.lidar.num_beams != lidar.num_beams:
            raise SequenceError(f"{dataset_path}/{s.name}: {s.lidar.num_beams} beams, other sequences have "
                                f"{lidar.num_beams}")
        sel = np.arange(0, len(s), stride)
        if need_img:
            if s.images is None:
                raise SequenceError(f"{dataset_path}/{s.name}: no images, but model mode '{mp.mode}' needs them")
            imgs.append(resize_images(s.images, mp.image_width_px, mp.image_height_px, sel, progress=progress))
        rngs.append(np.asarray(s.ranges[sel], dtype=np.float32))
        poses.append(np.asarray(s.gt[sel], dtype=np.float64))
        seq_idx.append(np.full(len(sel), k, dtype=np.int64))
        names.append(s.name)
    return FrameArrays(np.concatenate(imgs) if need_img else None, np.concatenate(rngs), np.concatenate(poses),
                       np.concatenate(seq_idx), names, lidar, camera, map_path)
