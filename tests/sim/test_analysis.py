"""Perceptual aliasing: the hotel's scans have look-alikes more than 5 m away; the restaurant's do not."""

from __future__ import annotations

import numpy as np
import pytest

from hybridloc.sim.analysis import scan_ambiguity, scan_distance
from hybridloc.sim.worlds import load_world


def test_scan_distance_hand_computed():
    a = np.array([1.0, 2.0, np.inf, 3.0, np.nan])
    b = np.array([1.5, 2.0, 4.0, np.inf, np.nan])
    # beams 0, 1 in both (0.5, 0), beams 2, 3 in one only (1.0 each), beam 4 in neither: (0.5 + 2) / 4
    assert scan_distance(a, b, 12.0) == pytest.approx(0.625)
    assert scan_distance(a, a, 12.0) == 0.0


def test_hotel_is_ambiguous_restaurant_is_not():
    hotel = scan_ambiguity(load_world("hotel"), 16, np.random.default_rng(0), beam_step=8)
    rest = scan_ambiguity(load_world("restaurant"), 16, np.random.default_rng(0), beam_step=8)
    assert 0.005 < hotel["noise_level_m"] < 0.1
    assert hotel["lookalike_share"] >= 0.5
    assert rest["lookalike_share"] == 0.0
    assert rest["median_best_other_m"] > 10 * rest["noise_level_m"]


def test_hotel_camera_tells_aliased_places_apart():
    """Two corridor poses 24 m apart (rooms k and k + 6, the period of open
    doors and fixtures): the LiDAR sees the same scan,
    the camera sees another wing colour and picture (the corridor decor)."""
    from hybridloc.sensors import CameraSpec, LidarSpec
    from hybridloc.sim.camera import Lighting, Renderer
    from hybridloc.sim.lidar import true_ranges

    w = load_world("hotel")
    spec = LidarSpec()
    y_mid = 0.5 + 5.0 + 1.2  # corridor centre line
    a, b = np.array([20.0, y_mid, np.pi / 2]), np.array([44.0, y_mid, np.pi / 2])
    ra, rb = true_ranges(w.grid, a, spec), true_ranges(w.grid, b, spec)
    assert scan_distance(ra, rb, spec.range_max_m) < 0.02  # aliased: within the 3 cm noise level
    cam = Renderer(w, CameraSpec())
    ia = cam.render(a, Lighting()).astype(float)
    ib = cam.render(b, Lighting()).astype(float)
    same = cam.render(a, Lighting()).astype(float)
    assert np.abs(ia - same).max() == 0.0
    assert np.abs(ia - ib).mean() > 15.0  # grey levels, 0-255: 38.9 measured, 6.4 with the plain corridor
