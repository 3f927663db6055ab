"""Simulated RGB camera: column ray casting into the textured world (:func:`hybridloc.sim.render.render`).

Per sequence a :class:`Lighting` (colour gain, ambient level, light direction, haze) is drawn
from the sequence's generator; per frame pixel noise is added (near-Gaussian: a sum of four uniforms
from a counter-based generator whose seed is drawn from the caller's ``numpy.random.Generator``).
The same pose, people and lighting with ``rng=None`` (no noise) give bit-identical images.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

from hybridloc.errors import ConfigError
from hybridloc.geometry import compose
from hybridloc.sensors import CameraSpec

__all__ = ["Lighting", "CameraNoiseParams", "Renderer", "random_lighting", "finish_image", "finish_image_reference"]


@dataclass(frozen=True)
class Lighting:
    """Scene lighting of one sequence.

    Attributes:
        gain: (r, g, b) multiplicative colour gain (exposure and white balance).
        ambient: share of light that does not depend on the surface orientation, in [0, 1].
        light_dir_rad: direction of the directional light in the map frame (rad).
        fog_m: haze distance (m): a surface at distance t is mixed with the fog colour by 1 - exp(-t / fog_m).
        fog_color: (r, g, b) of the haze.
    """

    gain: tuple[float, float, float] = (1.0, 1.0, 1.0)
    ambient: float = 0.65
    light_dir_rad: float = 0.7
    fog_m: float = 30.0
    fog_color: tuple[float, float, float] = (0.6, 0.6, 0.6)


def random_lighting(rng: np.random.Generator) -> Lighting:
    """A plausible indoor lighting: exposure 0.7-1.25, warm or cool white balance, varying ambient."""
    exposure = rng.uniform(0.7, 1.25)
    warmth = rng.uniform(-0.12, 0.12)
    gain = (exposure * (1 + warmth), exposure, exposure * (1 - warmth))
    fog = rng.uniform(0.45, 0.75)
    return Lighting(tuple(float(g) for g in gain), float(rng.uniform(0.45, 0.85)), float(rng.uniform(-np.pi, np.pi)),
                    float(rng.uniform(15.0, 45.0)), (float(fog), float(fog), float(fog * 1.02)))


@dataclass(frozen=True)
class CameraNoiseParams:
    """Image noise.

    Attributes:
        sigma_px: std of the Gaussian pixel noise in 8-bit levels.
    """

    sigma_px: float = 3.0

    def __post_init__(self):
        if not (np.isfinite(self.sigma_px) and self.sigma_px >= 0):
            raise ConfigError(f"camera_noise.sigma_px must be >= 0, got {self.sigma_px}")


class Renderer:
    """Renders images of one world for one camera.

    Args:
        world: :class:`hybridloc.sim.worlds.World` (grid, element-id raster, appearance).
        spec: the camera (size, HFOV, height above the floor, mounting pose on the robot).
        max_dist_m: rays stop after this distance (m).
    """

    def __init__(self, world, spec: CameraSpec, max_dist_m: float = 40.0):
        self.world = world
        self.spec = spec
        self.max_dist_m = float(max_dist_m)
        t = world.tables()
        self._tab = (t["height"], t["tex"], t["ca"], t["cb"], t["top"], t["scale"], t["x0"], t["y0"])
        app = world.appearance
        self._floor = (np.asarray(app.floor["color_a"], float), np.asarray(app.floor["color_b"], float),
                       float(app.floor["tile_m"]))
        c = app.ceiling
        self._ceil = (np.asarray(c["color"], float), np.asarray(c["light_color"], float),
                      float(c["light_period_m"]))
        self.ceil_z = float(c["height_m"])
        self.f_px = 0.5 * spec.width_px / np.tan(0.5 * spec.hfov_rad)
        if spec.height_m >= self.ceil_z or spec.height_m <= 0:
            raise ConfigError(f"camera.height_m must be in (0, {self.ceil_z}) (ceiling), got {spec.height_m}")
        self._ids = np.ascontiguousarray(world.ids, dtype=np.int32)
        self._img = np.empty(spec.shape, np.float32)

    def render(self, pose, lighting: Lighting, people=None, noise: CameraNoiseParams | None = None,
               rng: np.random.Generator | None = None) -> np.ndarray:
        """Image (H, W, 3) uint8 RGB seen from robot pose (3,).

        Args:
            people: None or (xy (P, 2), r (P,), height (P,), top (P, 3), bottom (P, 3)) as from
                :meth:`hybridloc.sim.people.Crowd.at`.
            noise, rng: pixel noise; none without an rng.
        """
        from hybridloc.sim.render import render

        g = self.world.grid
        cam = compose(np.asarray(pose, dtype=np.float64), np.asarray(self.spec.mount_pose))
        if people is None:
            pxy, pr, ph, ptop, pbot = (np.zeros((0, 2)), np.zeros(0), np.zeros(0), np.zeros((0, 3)),
                                       np.zeros((0, 3)))
        else:
            pxy, pr, ph, ptop, pbot = (np.ascontiguousarray(a, dtype=np.float64) for a in people)
        img = self._img
        render(self._ids, g.origin[0], g.origin[1], g.resolution, float(cam[0]), float(cam[1]), float(cam[2]),
               self.f_px, float(self.spec.height_m), self.ceil_z, self.max_dist_m, *self._tab,
               pxy, pr, ph, ptop, pbot, self._floor[0], self._floor[1], self._floor[2],
               self._ceil[0], self._ceil[1], self._ceil[2],
               np.array([np.cos(lighting.light_dir_rad), np.sin(lighting.light_dir_rad)]), float(lighting.ambient),
               np.asarray(lighting.gain, float), float(lighting.fog_m), np.asarray(lighting.fog_color, float), img)
        sigma = 0.0
        seed = 0
        if rng is not None and noise is not None and noise.sigma_px > 0:
            sigma = float(noise.sigma_px)
            seed = int(rng.integers(0, 2**63 - 1))
        out = np.empty(self.spec.shape, np.uint8)
        finish_image(img, np.uint64(seed), sigma, out)
        return out


@nb.njit(cache=True, inline="always")
def _splitmix64(x):
    x = (x + np.uint64(0x9E3779B97F4A7C15)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    z = x
    z = ((z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    z = ((z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    return z ^ (z >> np.uint64(31))


@nb.njit(cache=True)
def finish_image(img, seed, sigma, out):
    """out (H, W, 3) uint8 = clip(255 img + noise + 0.5) with zero-mean pixel noise of std ``sigma``.

    The noise is the sum of four 16-bit uniforms per value (Irwin-Hall, close to Gaussian, bounded at
    ±3.46 sigma) from a counter-based generator (splitmix64 of seed and value index): no global random
    state, the same seed gives the same image.
    """
    H, W, C = img.shape
    n = H * W * C
    flat = img.reshape(n)
    o = out.reshape(n)
    s = np.uint64(seed)
    m16 = np.uint64(0xFFFF)
    scale = sigma * math.sqrt(3.0) / 65536.0  # sum of 4 U(0, 65536): mean 131072, var 4 * 65536² / 12
    for i in range(n):
        z = 0.0
        if sigma > 0:
            r = _splitmix64(s ^ np.uint64(i))
            t = float(r & m16) + float((r >> np.uint64(16)) & m16) + float((r >> np.uint64(32)) & m16) \
                + float(r >> np.uint64(48))
            z = (t - 131070.0) * scale
        v = flat[i] * 255.0 + z + 0.5
        o[i] = 0 if v < 0 else (255 if v >= 255 else np.uint8(v))


def finish_image_reference(img, seed, sigma) -> np.ndarray:
    """NumPy reference of :func:`finish_image`: the uint8 image (H, W, 3)."""
    m16 = np.uint64(0xFFFF)
    x = np.uint64(seed) ^ np.arange(img.size, dtype=np.uint64)
    x = x + np.uint64(0x9E3779B97F4A7C15)  # uint64 arithmetic wraps like the kernel's masked sums
    z = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    r = z ^ (z >> np.uint64(31))
    t = ((r & m16).astype(np.float64) + ((r >> np.uint64(16)) & m16).astype(np.float64)
         + ((r >> np.uint64(32)) & m16).astype(np.float64) + (r >> np.uint64(48)).astype(np.float64))
    noise = (t - 131070.0) * (sigma * math.sqrt(3.0) / 65536.0) if sigma > 0 else np.zeros(img.size)
    v = img.reshape(-1).astype(np.float64) * 255.0 + noise + 0.5
    out = np.where(v < 0, 0, np.where(v >= 255, 255, np.clip(v, 0, 255).astype(np.uint8)))
    return out.astype(np.uint8).reshape(img.shape)
