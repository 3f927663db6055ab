"""Camera renderer: hand-computed projection in a one-colour room, determinism, places look different."""

from __future__ import annotations

import numpy as np
import pytest

from hybridloc.errors import ConfigError
from hybridloc.grid import OccupancyGrid
from hybridloc.sensors import CameraSpec
from hybridloc.sim.camera import (
    CameraNoiseParams,
    Lighting,
    Renderer,
    finish_image,
    finish_image_reference,
    random_lighting,
)
from hybridloc.sim.world import Appearance, Element, World
from hybridloc.sim.worlds import load_world

FLAT = Lighting(gain=(1.0, 1.0, 1.0), ambient=1.0, light_dir_rad=0.0, fog_m=1e12, fog_color=(0.0, 0.0, 0.0))


def _room_world():
    """10 x 10 m room; one plain wall element (id 1) of colour (0.2, 0.4, 0.6) all round."""
    d = np.full((200, 200), 0, np.int16)
    d[:2, :] = d[-2:, :] = d[:, :2] = d[:, -2:] = 100
    g = OccupancyGrid(d, 0.05, (0.0, 0.0, 0.0))
    els = [Element(1, "wall", "box", (0, 0, 10, 10), 2.6, "plain", (0.2, 0.4, 0.6), (0.0, 0.0, 0.0), 0.5)]
    app = Appearance("room", 0, "components", [Element(1, "wall", "component", (1,), 2.6, "plain", (0.2, 0.4, 0.6),
                                                      (0, 0, 0), 0.5)])
    assert els  # the same look written as a box element
    app.floor = {"color_a": [0.5, 0.5, 0.5], "color_b": [0.5, 0.5, 0.5], "tile_m": 1.0}
    app.ceiling = {"color": [0.8, 0.8, 0.8], "height_m": 2.6, "light_color": [0.8, 0.8, 0.8], "light_period_m": 100.0}
    return World("room", g, app)


def test_projection_of_a_wall_hand_computed():
    w = _room_world()
    spec = CameraSpec(width_px=64, height_px=48, hfov_rad=np.pi / 2, height_m=1.0)
    r = Renderer(w, spec)
    # camera at x = 6, facing +x: the wall face is at x = 9.9, depth D = 3.9 m; f = 32 px
    img = r.render((6.0, 5.0, 0.0), FLAT)
    col = img[:, 32].astype(int)
    wall = np.array([51, 102, 153])  # 0.2, 0.4, 0.6 * 255 (+0.5 rounding)
    floor = np.array([128, 128, 128])
    # rows: top of the wall (z = 2.6) at 24 - 32 * 1.6 / 3.9 = 10.87, bottom (z = 0) at 24 + 32 / 3.9 = 32.2
    np.testing.assert_array_equal(col[12:32], np.tile(wall, (20, 1)))
    np.testing.assert_array_equal(col[33:], np.tile(floor, (48 - 33, 1)))
    assert (col[:10] == 204).all()  # ceiling 0.8
    # at the other wall (depth 5.9 m) the wall spans fewer rows
    # (rows painted: floor(top) .. ceil(bottom) - 1, i.e. every row the wall touches)
    img2 = r.render((6.0, 5.0, np.pi), FLAT)
    rows = np.nonzero(np.abs(img2[:, 32].astype(int) - wall).sum(axis=1) == 0)[0]
    top, bottom = 24 - 32 * 1.6 / 5.9, 24 + 32 / 5.9  # 15.32, 29.42
    np.testing.assert_array_equal(rows, np.arange(int(np.floor(top)), int(np.ceil(bottom))))


def test_same_pose_same_image_and_noise_is_seeded():
    w = load_world("restaurant")
    r = Renderer(w, CameraSpec())
    L = random_lighting(np.random.default_rng(0))
    a = r.render((5.0, 5.0, 0.3), L)
    b = r.render((5.0, 5.0, 0.3), L)
    assert a.shape == (240, 320, 3) and a.dtype == np.uint8
    np.testing.assert_array_equal(a, b)
    n1 = r.render((5.0, 5.0, 0.3), L, noise=CameraNoiseParams(3.0), rng=np.random.default_rng(7))
    n2 = r.render((5.0, 5.0, 0.3), L, noise=CameraNoiseParams(3.0), rng=np.random.default_rng(7))
    np.testing.assert_array_equal(n1, n2)
    diff = n1.astype(float) - a
    assert diff.std() == pytest.approx(3.0, abs=0.3)


def test_distinct_poses_and_lightings_differ():
    w = load_world("office")
    r = Renderer(w, CameraSpec())
    rng = np.random.default_rng(1)
    poses = w.grid.sample_free_poses(12, rng, clearance_m=0.5)
    imgs = [r.render(p, FLAT).astype(float) for p in poses]
    for i in range(len(imgs)):
        for j in range(i + 1, len(imgs)):
            assert np.abs(imgs[i] - imgs[j]).mean() > 3.0, (i, j)
    # a small turn changes the image too
    turned = r.render(poses[0] + [0, 0, 0.1], FLAT).astype(float)
    assert np.abs(turned - imgs[0]).mean() > 1.0
    dark = r.render(poses[0], Lighting(gain=(0.6, 0.6, 0.6), ambient=1.0, fog_m=1e12)).astype(float)
    assert dark.mean() < 0.7 * imgs[0].mean()


def test_person_is_seen():
    w = _room_world()
    spec = CameraSpec(width_px=64, height_px=48, hfov_rad=np.pi / 2, height_m=1.0)
    r = Renderer(w, spec)
    people = (np.array([[8.0, 5.0]]), np.array([0.25]), np.array([1.8]), np.array([[1.0, 0.0, 0.0]]),
              np.array([[0.0, 1.0, 0.0]]))
    img = r.render((6.0, 5.0, 0.0), FLAT, people=people)
    # depth 1.75 m: shirt (z from 0.9 to 1.55 m) around row 24 - 32 * (1.2 - 1) / 1.75 = 20.3
    np.testing.assert_array_equal(img[20, 32], [255, 0, 0])
    np.testing.assert_array_equal(img[30, 32], [0, 255, 0])  # trousers at z = 1 - 6.5 * 1.75 / 32 = 0.64
    away = r.render((6.0, 5.0, np.pi), FLAT, people=people)
    assert not (away == [255, 0, 0]).all(axis=-1).any()


def test_camera_below_ceiling():
    with pytest.raises(ConfigError, match="height_m"):
        Renderer(_room_world(), CameraSpec(height_m=3.0))


@pytest.mark.parametrize("sigma", [0.0, 3.0, 40.0])
def test_pixel_noise_kernel_equals_reference(sigma):
    rng = np.random.default_rng(5)
    img = rng.uniform(-0.1, 1.1, (24, 32, 3)).astype(np.float32)  # includes values clipped at 0 and 255
    out = np.empty(img.shape, np.uint8)
    for seed in (0, 1, 2**63 - 2):
        finish_image(img, np.uint64(seed), sigma, out)
        np.testing.assert_array_equal(out, finish_image_reference(img, seed, sigma))
    assert (out == 0).any() and (out == 255).any()
