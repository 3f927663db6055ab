"""The network's inputs without torch: checks of images and scans, and the arrays the network reads.

Shared by the torch :class:`~hybridloc.net.predictor.Predictor` and the torch-free
:class:`~hybridloc.net.onnx_predictor.OnnxPredictor`, so both refuse the same bad input with the same words
and feed the network the same numbers:

- images: (N, H, W, 3) uint8 RGB of the camera's size, resized to the model input (h, w) with
  ``cv2.INTER_AREA`` (:func:`resize_images`), then (N, 3, h, w) float32 ``(x / 255 - 0.5) / 0.25``
  (:func:`image_array`; :func:`hybridloc.net.data.image_tensor` is its torch twin);
- scans: (N, B) ranges in metres → (N, 2, B) float32 [range / range_max (0 if no return), valid], a return
  being finite and strictly between range_min and range_max (:func:`scan_array`; torch twin
  :func:`hybridloc.net.data.scan_tensor`).
"""

from __future__ import annotations

import numpy as np

from hybridloc.errors import InputError
from hybridloc.sensors import CameraSpec, LidarSpec, valid_returns

__all__ = ["IMG_MEAN", "IMG_STD", "resize_images", "check_images", "check_ranges", "model_images", "image_array",
           "scan_array"]

IMG_MEAN, IMG_STD = 0.5, 0.25


def resize_images(images, width_px: int, height_px: int, index=None, progress: bool = False) -> np.ndarray:
    """Resize (N, H, W, 3) uint8 RGB images (array or memmap; rows ``index`` only, read one at a time)
    to (len, height_px, width_px, 3) uint8 (INTER_AREA)."""
    import cv2

    index = np.arange(len(images)) if index is None else np.asarray(index)
    n = len(index)
    out = np.empty((n, height_px, width_px, 3), dtype=np.uint8)
    it = range(n)
    if progress:
        from tqdm import tqdm

        it = tqdm(it, desc="resize images", unit="img", leave=False)
    for i in it:
        im = np.asarray(images[index[i]])
        if im.ndim != 3 or im.shape[2] != 3 or im.dtype != np.uint8:
            raise InputError(f"images[{int(index[i])}]: expected (H, W, 3) uint8, got {im.shape} {im.dtype}")
        out[i] = im if im.shape[:2] == (height_px, width_px) else cv2.resize(
            im, (width_px, height_px), interpolation=cv2.INTER_AREA)
    return out


def check_images(images, n: int, mode: str, camera: CameraSpec | None) -> np.ndarray | None:
    """N camera images (N, H, W, 3) uint8 of the camera's size as an array; None for a scan-only network
    (an image given to it is ignored). InputError for a missing image, another dtype or size."""
    if mode == "scan":
        return None
    if images is None:
        raise InputError(f"this network (mode '{mode}') needs an image; got None "
                         "(use a scan-only run for robots without a camera)")
    a = np.asarray(images) if not isinstance(images, np.ndarray) else images
    if a.dtype != np.uint8:
        raise InputError(f"image: expected uint8 RGB, got dtype {a.dtype} (convert with "
                         "np.clip(x * 255, 0, 255).astype(np.uint8) for float images in [0, 1])")
    want = (n, camera.height_px, camera.width_px, 3) if camera is not None else None
    if a.ndim != 4 or a.shape[0] != n or a.shape[3] != 3 or (want is not None and a.shape != want):
        raise InputError(f"image: expected shape {want[1:] if want else '(H, W, 3)'} per frame "
                         f"for this camera, got {a.shape[1:] if a.ndim == 4 else a.shape}")
    return a


def check_ranges(ranges, lidar: LidarSpec, mode: str) -> np.ndarray:
    """Scans (B,) or (N, B) of the lidar's beam count as float32 (N, B). NaN / inf / out-of-interval ranges
    are no-returns; a scan-only network refuses a scan with no valid return (InputError)."""
    r = np.asarray(ranges)
    if r.ndim == 1:
        r = r[None]
    if r.ndim != 2 or r.shape[1] != lidar.num_beams:
        raise InputError(f"ranges: expected {lidar.num_beams} beams per scan for this network, "
                         f"got shape {np.asarray(ranges).shape}")
    if not (np.issubdtype(r.dtype, np.floating) or np.issubdtype(r.dtype, np.integer)):
        raise InputError(f"ranges: expected numbers, got dtype {r.dtype}")
    r = r.astype(np.float32)
    if mode == "scan":
        nvalid = valid_returns(r, lidar.range_min_m, lidar.range_max_m).sum(1)
        if np.any(nvalid == 0):
            raise InputError(f"ranges: scan {int(np.argmax(nvalid == 0))} has no valid return; a scan-only "
                             "network cannot localize from it")
    return r


def model_images(images, n: int, mode: str, camera: CameraSpec | None, width_px: int, height_px: int,
                 resized: bool = False) -> np.ndarray | None:
    """The N images at the model's input size (N, height_px, width_px, 3) uint8 (None for a scan-only
    network): checked against the camera and resized, or, with ``resized=True``, checked to be that size
    already (as :func:`hybridloc.net.data.load_split` gives them)."""
    if not resized or mode == "scan":
        a = check_images(images, n, mode, camera)
        return None if a is None else resize_images(a, width_px, height_px)
    a = np.asarray(images)
    if a.shape != (n, height_px, width_px, 3) or a.dtype != np.uint8:
        raise InputError(f"resized images: expected ({n}, {height_px}, {width_px}, 3) uint8, got {a.shape} {a.dtype}")
    return a


def image_array(images_u8: np.ndarray) -> np.ndarray:
    """(N, h, w, 3) uint8 → (N, 3, h, w) float32 normalized, C-contiguous."""
    x = np.asarray(images_u8).transpose(0, 3, 1, 2).astype(np.float32)
    return np.ascontiguousarray((x / np.float32(255.0) - np.float32(IMG_MEAN)) / np.float32(IMG_STD))


def scan_array(ranges: np.ndarray, range_min_m: float, range_max_m: float) -> np.ndarray:
    """(N, B) ranges (m, NaN/inf allowed) → (N, 2, B) float32 [range/range_max (0 if no return), valid]."""
    r = np.asarray(ranges, dtype=np.float32)
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(r) & (r > range_min_m) & (r < range_max_m)
    rn = np.where(valid, r / np.float32(range_max_m), np.float32(0.0)).astype(np.float32)
    return np.ascontiguousarray(np.stack([rn, valid.astype(np.float32)], axis=1))
