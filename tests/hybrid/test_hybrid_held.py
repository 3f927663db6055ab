"""The held track: a jump of the estimate that the switch check did not make is taken back where the track it left
explains the scan better by the margin, and stands where it does not."""

import math

import numpy as np
from hybridhelp import LIDAR, localizer, path, scans_along

from hybridloc.grid import load_map
from hybridloc.hybrid import SwitchCheck, SwitchParams
from hybridloc.hybrid.held import HeldTrack, is_far_jump
from hybridloc.mcl import LikelihoodField
from hybridloc.mcl.globalsearch import SearchParams

TIGHT = np.diag([0.03**2, 0.03**2, 0.01**2])


def _field(grid):
    return LikelihoodField(grid, range_max_m=LIDAR.range_max_m)


def _held(grid, seed=0):
    return HeldTrack(SwitchCheck(SwitchParams(), grid.is_free, np.random.default_rng(seed)), far_m=1.0)


def test_a_jump_is_a_move_beyond_the_distance_or_a_turn_beyond_45_degrees():
    c = np.array([2.0, 1.0, 0.5])
    assert not is_far_jump(c + [0.7, 0.7, 0.0], c, 1.0)  # 0.99 m
    assert is_far_jump(c + [0.8, 0.7, 0.0], c, 1.0)  # 1.06 m
    assert not is_far_jump(c + [0.0, 0.0, 0.78], c, 1.0) and is_far_jump(c + [0.0, 0.0, 0.79], c, 1.0)  # pi/4 = 0.785
    assert is_far_jump(np.array([2.0, 1.0, -3.1]), np.array([2.0, 1.0, 3.1]), 1.0) is False  # 0.08 rad across +-pi


def test_the_held_track_is_carried_refined_and_taken_back_where_it_fits_better(lab_map_path):
    """Held at the truth 0.08 m off (odometry = truth), the estimate jumped 1.5 m away: carried three frames by
    odometry and refined on the scan, the track stays within 5 cm of the truth and wins on the first frame, the
    refined estimate's fit beaten by more than the margin; then nothing is held."""
    grid = load_map(lab_map_path)
    gt = path(4)
    scans = scans_along(grid, gt)
    lf = _field(grid)
    level = lf.fit_level(0.55)
    held = _held(grid)
    off = np.array([1.5, 0.4, 0.0])
    held.observe(gt[0] + off, gt[0] + [0.08, 0.0, 0.0], gt[0])
    assert held.pose is not None and held.steps == 0
    fits = lf.fit_function(scans[1], LIDAR.mount_pose)
    take = held.check(fits, gt[1] + off, float(fits((gt[1] + off)[None])[0]), gt[1], level)
    assert take is not None and take.steps == 1 and take.fit > take.estimate_fit + SwitchParams().margin
    assert math.dist(take.pose[:2], gt[1, :2]) < 0.08  # measured 0.03 m: one lattice step from 0.08 m off
    assert "left 1 frame ago in a jump" in take.reason() and held.pose is None


def test_a_jump_to_a_better_place_stands_and_a_held_track_below_the_lost_level_is_dropped(lab_map_path):
    """The estimate jumped from 1.1 m off to the truth: the held track (the wrong place, fitting -1.28 per beam
    against the truth's 0.64 and the lost level's -1.62 on frame 1) never beats it and is kept while it fits at
    the level. Held 1.5 m off instead (-2.77 per beam), it is dropped on the first frame."""
    grid = load_map(lab_map_path)
    gt = path(6)
    scans = scans_along(grid, gt)
    lf = _field(grid)
    level = lf.fit_level(0.55)
    for off, kept in (([0.0, 1.1, 0.0], True), ([1.5, 0.4, 0.0], False)):
        held = _held(grid)
        held.observe(gt[0], gt[0] + off, gt[0])
        for k in range(1, 6):
            fits = lf.fit_function(scans[k], LIDAR.mount_pose)
            assert held.check(fits, gt[k], float(fits(gt[k][None])[0]), gt[k], level) is None
            if not kept:
                assert held.pose is None
                break
            assert level <= float(fits(held.pose[None])[0]) < float(fits(gt[k][None])[0])
        assert held.steps == (5 if kept else 0)


def test_the_held_track_is_dropped_when_the_estimate_comes_back(lab_map_path):
    grid = load_map(lab_map_path)
    gt = path(3)
    held = _held(grid)
    held.observe(gt[0] + [0.5, 0.0, 0.0], gt[0], gt[0])
    assert held.pose is None  # 0.5 m: no jump
    held.observe(gt[0] + [0.0, 0.0, 1.2], gt[0], gt[0])
    assert held.pose is not None  # turned by 1.2 rad
    held.observe(gt[1] + [3.0, 0.0, 0.0], gt[2], gt[2])  # a second jump: the first track left is kept
    assert np.allclose(held.pose, gt[0])
    held.observe(gt[2] + [0.2, 0.1, 0.05], None, gt[2])  # back within the jump test of the held track carried
    assert held.pose is None


def _teleported(grid, hold, away, seed=0, frames=12):
    """Track the lab path from a known start for 5 frames, then move the whole cloud by ``away`` without a
    re-initialization (what a filter jump does); the errors (m) of frames 5..frames-1 and the localizer's events.
    The global scan search is off: it would find the track again by itself (tests/hybrid/test_hybrid_search.py)."""
    gt = path(frames)
    scans = scans_along(grid, gt)
    loc = localizer(grid, seed=seed, switch=SwitchParams(hold_jumps=hold), search=SearchParams(enabled=False))
    loc.initialize(gt[0], TIGHT)
    err = []
    for k in range(1, frames):
        if k == 5:
            loc.mcl.init_gaussian(gt[4] + away, TIGHT)
        e = loc.step(None, scans[k], gt[k])
        if k >= 5:
            err.append(float(np.hypot(*(e.pose[:2] - gt[k, :2]))))
    return err, loc.events


def test_the_localizer_takes_a_silent_jump_back(lab_map_path):
    """The cloud moved 3.6 m off a correct track with no re-initialization: with ``switch.hold_jumps`` the localizer
    re-initializes at the held track on the same frame (0.11-0.13 m off, the particles spread around the refined held
    pose; then within 0.02 m), in every seed, with one event naming the held track; without it the estimate is still
    3.36-3.97 m off over 7 frames. A cloud moved 0.6 m (no jump by the test) is not held."""
    grid = load_map(lab_map_path)
    away = np.array([3.0, 2.0, 0.0])
    for seed in range(3):
        err, events = _teleported(grid, True, away, seed)
        back = [ev for ev in events[1:] if "back to the track" in ev["reason"]]
        assert len(back) == 1 and back[0]["step"] == 5 and len(events) == 2, (seed, events)
        assert err[0] < 0.2 and max(err[1:]) < 0.05, (seed, err)
        err, events = _teleported(grid, False, away, seed)
        assert len(events) == 1 and min(err) > 3.0, (seed, err, events)
    err, events = _teleported(grid, True, np.array([0.6, 0.0, 0.0]))
    assert len(events) == 1 and max(err[3:]) < 0.05, (err, events)


def test_a_held_track_carried_into_a_wall_is_dropped(lab_map_path):
    """Odometry carries the held track into the lab's outer wall (every pose of its local search off free space):
    it is dropped, whatever the scan says."""
    grid = load_map(lab_map_path)
    gt = path(2)
    lf = _field(grid)
    held = _held(grid)
    held.observe(gt[0] + [3.0, 0.0, 0.0], gt[0], gt[0])
    x0, y0, _, _ = grid.bounds
    wall = np.array([x0 + 0.02, y0 + 0.02, 0.0])
    assert not grid.is_free(wall[None, :2])[0]
    fits = lf.fit_function(scans_along(grid, gt)[1], LIDAR.mount_pose)
    assert held.check(fits, gt[1], float(fits(gt[1][None])[0]), wall, -np.inf) is None  # odometry: gt[0] -> wall
    assert held.pose is None
