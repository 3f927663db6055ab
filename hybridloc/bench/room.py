"""The reliability room: a small simulated world for ``hybridloc bench soak`` and the reliability tests.

An 8 m x 6 m room at 0.1 m with an asymmetric set of boxes (so the scan has no 180° ambiguity), a
64-beam 360° LiDAR (ranges ray-cast in the grid), and a 32 x 24 camera whose colours are a smooth
function of the pose (so a tiny network can learn it in seconds). Everything is seeded.
"""

from __future__ import annotations

import numpy as np

from hybridloc.grid import OccupancyGrid
from hybridloc.sensors import CameraSpec, LidarSpec

RES_M = 0.1
SIZE_M = (8.0, 6.0)
BEAMS = 64
LIDAR = LidarSpec(num_beams=BEAMS, angle_min_rad=-np.pi, angle_increment_rad=2 * np.pi / BEAMS,
                  range_min_m=0.05, range_max_m=8.0)
CAMERA = CameraSpec(width_px=32, height_px=24)

__all__ = ["RES_M", "SIZE_M", "BEAMS", "LIDAR", "CAMERA", "pose_coded_images", "make_grid", "ranges_at", "images_at",
           "free_poses", "tiny_net_params", "frame_arrays", "train_tiny", "loop_trajectory"]


def pose_coded_images(poses, width_px: int, height_px: int, size_m) -> np.ndarray:
    """(N, height_px, width_px, 3) uint8 images, a smooth function of (x, y, θ) of poses (N, 3) in a
    room of size_m = (width, height) metres: red from θ, green from x, blue from y."""
    poses = np.asarray(poses, dtype=np.float64)
    n = poses.shape[0]
    u = np.linspace(0, 1, width_px)[None, None, :]
    v = np.linspace(0, 1, height_px)[None, :, None]
    x, y, t = (poses[:, i][:, None, None] for i in range(3))
    shape = (n, height_px, width_px)
    r = np.broadcast_to(0.5 + 0.5 * np.sin(t + 3 * u) * (0.6 + 0.4 * v), shape)
    g = np.broadcast_to(x / size_m[0] * (0.5 + 0.5 * v), shape)
    b = np.broadcast_to(y / size_m[1] * (1 - 0.5 * u), shape)
    return (np.stack([r, g, b], -1) * 255).clip(0, 255).astype(np.uint8)


def make_grid() -> OccupancyGrid:
    """The room: walls on the border, three boxes of different sizes (data[iy, ix], row 0 = y 0)."""
    w, h = int(SIZE_M[0] / RES_M), int(SIZE_M[1] / RES_M)
    d = np.zeros((h, w), dtype=np.int16)
    d[0, :] = d[-1, :] = d[:, 0] = d[:, -1] = 100
    d[10:18, 15:20] = 100   # box x 1.5-2.0, y 1.0-1.8
    d[38:44, 50:62] = 100   # box x 5.0-6.2, y 3.8-4.4
    d[25:27, 30:45] = 100   # thin wall x 3.0-4.5, y 2.5-2.7
    d[50:59, 5:7] = -1      # an unknown patch
    return OccupancyGrid(d, RES_M, (0.0, 0.0, 0.0))


def ranges_at(grid: OccupancyGrid, poses: np.ndarray, rng: np.random.Generator | None = None,
              noise_m: float = 0.01) -> np.ndarray:
    """(N, B) float32 ranges at poses (N, 3) (ray cast; max range = no return, as the sensor says)."""
    r = grid.raycast_poses(np.asarray(poses, dtype=np.float64), LIDAR.angles, LIDAR.range_max_m)
    r = np.asarray(r, dtype=np.float64)
    if rng is not None and noise_m > 0:
        r = r + rng.normal(0.0, noise_m, r.shape)
    r = np.where(r >= LIDAR.range_max_m - 1e-6, np.inf, r)
    return r.astype(np.float32)


def images_at(poses: np.ndarray) -> np.ndarray:
    """(N, 24, 32, 3) uint8 images whose colours encode the pose."""
    return pose_coded_images(poses, CAMERA.width_px, CAMERA.height_px, SIZE_M)


def free_poses(grid: OccupancyGrid, n: int, seed: int, clearance_m: float = 0.3) -> np.ndarray:
    return grid.sample_free_poses(n, np.random.default_rng(seed), clearance_m)


def tiny_net_params(mode: str = "fusion", epochs: int = 2):
    from hybridloc.net.params import ModelParams, NetParams, TrainParams

    return NetParams(
        model=ModelParams(mode=mode, image_width_px=16, image_height_px=16, image_channels=(4, 8),
                          scan_channels=(4, 8), scan_kernel=3, token_dim=16, attention_heads=2,
                          dropout_p=0.25, head_hidden=(16,)),
        train=TrainParams(epochs=epochs, batch_size=16, lr=3e-3, warmup_epochs=1, num_threads=1),
        name=f"tiny-{mode}")


def frame_arrays(grid: OccupancyGrid, n: int, seed: int, images: bool = True):
    """FrameArrays of n random free poses (images resized to the tiny model's 16 x 16)."""
    from hybridloc.net.data import FrameArrays, resize_images

    poses = free_poses(grid, n, seed)
    rng = np.random.default_rng(seed + 1)
    imgs = resize_images(images_at(poses), 16, 16) if images else None
    return FrameArrays(imgs, ranges_at(grid, poses, rng), poses, np.zeros(n, dtype=np.int64), ["room"], LIDAR,
                       CAMERA if images else None)


def train_tiny(out, mode: str = "fusion", epochs: int = 2, n: int = 128, seed: int = 0):
    """Train the tiny network on n frames of the room into run folder ``out``; returns the summary."""
    from hybridloc.net.train import train_arrays

    grid = make_grid()
    tr = frame_arrays(grid, n, seed, images=mode != "scan")
    va = frame_arrays(grid, max(16, n // 4), seed + 100, images=mode != "scan")
    return train_arrays(tr, va, tiny_net_params(mode, epochs), out, seed=seed, progress=False,
                        gate_mc_samples=8)


def loop_trajectory(n: int, dt: float = 0.125) -> np.ndarray:
    """(n, 3) ground-truth poses driving a closed loop around the room's free space (0.4 m/s)."""
    # waypoints of a loop that stays 0.5 m from every obstacle
    wp = np.array([[1.0, 0.6], [7.0, 0.6], [7.2, 3.2], [4.6, 3.3], [4.6, 5.3], [1.0, 5.3], [0.9, 2.2]])
    seg = np.diff(np.vstack([wp, wp[:1]]), axis=0)
    lens = np.hypot(seg[:, 0], seg[:, 1])
    cum = np.concatenate([[0.0], np.cumsum(lens)])
    s = (np.arange(n) * 0.4 * dt) % cum[-1]
    k = np.searchsorted(cum, s, side="right") - 1
    f = (s - cum[k]) / lens[k]
    xy = wp[k] + f[:, None] * seg[k]
    th = np.arctan2(seg[k, 1], seg[k, 0])
    return np.column_stack([xy, th])
