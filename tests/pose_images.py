"""Synthetic camera images whose colours encode the pose, shared by the network and reliability tests."""

import numpy as np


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
