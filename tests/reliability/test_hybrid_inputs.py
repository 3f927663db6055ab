"""Property-based tests of Predictor.predict and HybridLocalizer.step under hostile input (a real tiny
network trained in the session fixture, no mocks)."""

import math

import numpy as np
import pytest
from checks import HOSTILE_ODOM_VALUE, check_cov, check_estimate, check_particles, check_pose, hostile_ranges, outcome
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from relworld import BEAMS, CAMERA, LIDAR, examples, free_poses, images_at, ranges_at

from hybridloc.errors import InputError
from hybridloc.hybrid import GateParams, HybridLocalizer, HybridParams, InitParams, SwitchParams, prediction_covariance
from hybridloc.mcl import MCLParams

H, W = CAMERA.height_px, CAMERA.width_px

# images: the right one, black, white, noise, None, and every wrong shape / dtype / channel count
IMAGE_KINDS = ["ok", "black", "white", "noise", "none", "gray2d", "rgba", "one_channel", "float01", "float255",
               "int64", "bool", "too_small", "too_big", "transposed", "empty", "batch", "object"]


def make_image(kind, pose, g):
    good = images_at(pose[None])[0]
    return {
        "ok": lambda: good, "black": lambda: np.zeros_like(good), "white": lambda: np.full_like(good, 255),
        "noise": lambda: g.integers(0, 256, good.shape, dtype=np.uint8), "none": lambda: None,
        "gray2d": lambda: good[..., 0], "rgba": lambda: np.concatenate([good, good[..., :1]], -1),
        "one_channel": lambda: good[..., :1], "float01": lambda: good / 255.0, "float255": lambda: good.astype(float),
        "int64": lambda: good.astype(np.int64), "bool": lambda: good > 127, "too_small": lambda: good[:10, :10],
        "too_big": lambda: np.zeros((H * 2, W * 2, 3), np.uint8), "transposed": lambda: good.transpose(1, 0, 2),
        "empty": lambda: np.zeros((0, 0, 3), np.uint8), "batch": lambda: good[None],
        "object": lambda: np.array([[None]] * 3, dtype=object),
    }[kind]()


IMAGE_OK = {"ok", "black", "white", "noise"}


def check_prediction(p):
    check_pose(p.pose, "network pose")
    for k in ("u_p", "u_q", "u_p_epistemic", "u_p_aleatoric", "u_q_epistemic", "u_q_aleatoric", "heading_var_rad2"):
        v = getattr(p, k)
        assert math.isfinite(v) and v >= 0, (k, v)
    check_cov(prediction_covariance(p, 2.0, 0.25, 0.15))


@settings(max_examples=examples(50))
@given(kind=st.sampled_from(IMAGE_KINDS), r=hostile_ranges(BEAMS), seed=st.integers(0, 100))
def test_fusion_predictor_any_image_any_ranges(room_grid, fusion_predictor, kind, r, seed):
    g = np.random.default_rng(seed)
    pose = free_poses(room_grid, 1, seed)[0]
    img = make_image(kind, pose, g)
    res, p = outcome(fusion_predictor.predict, img, r)
    if kind in IMAGE_OK:
        assert res == "ok", p
        check_prediction(p)
    else:
        assert res == "error" and isinstance(p, InputError), (kind, p)
        assert "image" in str(p)


@settings(max_examples=examples(40))
@given(r=hostile_ranges(BEAMS), kind=st.sampled_from(["none", "ok", "gray2d"]))
def test_scan_predictor_any_ranges(room_grid, scan_predictor, r, kind):
    """A scan-only model ignores any image; a scan without one valid return is an InputError."""
    pose = free_poses(room_grid, 1, 0)[0]
    res, p = outcome(scan_predictor.predict, make_image(kind, pose, np.random.default_rng(0)), r)
    valid = np.isfinite(r) & (r > LIDAR.range_min_m) & (r < LIDAR.range_max_m)
    if valid.any():
        assert res == "ok", p
        check_prediction(p)
    else:
        assert res == "error" and "no valid return" in str(p)


@pytest.mark.parametrize("ranges", [np.zeros(0), np.zeros(BEAMS - 1), np.zeros((2, 3, BEAMS)),
                                    np.array(["x"] * BEAMS), np.full(BEAMS, 1 + 1j), None],
                         ids=["empty", "short", "3d", "str", "complex", "none"])
def test_predictor_bad_ranges(fusion_predictor, ranges):
    img = np.zeros((H, W, 3), np.uint8)
    with pytest.raises(InputError, match="ranges"):
        fusion_predictor.predict(img, ranges)


def make_loc(grid, predictor, gate, seed, use_gate=False, network_every=1):
    mp = MCLParams(n_particles=200)
    hp = HybridParams(network_every=network_every, gate=GateParams(enabled=use_gate), init=InitParams(particles=200),
                      switch=SwitchParams(candidates=40))
    return HybridLocalizer(grid, predictor, gate, LIDAR, mp, hp, np.random.default_rng(seed))


STEP = st.fixed_dictionaries({
    "img": st.sampled_from(IMAGE_KINDS),
    "scan": st.sampled_from(["ok", "hostile", "nan", "zeros", "huge", "none", "short", "long", "stuck"]),
    "odom": st.one_of(st.just("move"), st.just("same"), st.just("none"), st.just("str"),
                      hnp.arrays(np.float64, 3, elements=HOSTILE_ODOM_VALUE)),
    "dt": st.sampled_from([0.125, 0.125, 0.0, -1.0, None]),
})


@settings(max_examples=examples(40))
@given(steps=st.lists(STEP, min_size=1, max_size=10), r_hostile=hostile_ranges(BEAMS), seed=st.integers(0, 50),
       use_gate=st.booleans())
def test_step_sequences(room_grid, fusion_predictor, tiny_runs, steps, r_hostile, seed, use_gate):
    """Every step either returns a clean estimate or raises InputError; either way the localizer keeps working."""
    from hybridloc.net import Gate

    gate = Gate.load(tiny_runs["fusion"], 90)
    loc = make_loc(room_grid, fusion_predictor, gate, seed, use_gate=use_gate)
    g = np.random.default_rng(seed)
    pose = free_poses(room_grid, 1, seed)[0]
    odom = np.zeros(3)
    t = 0.0
    last_good = ranges_at(room_grid, pose[None], g)[0]
    for s in steps:
        pose_new = pose.copy()
        pose_new[:2] += g.normal(0, 0.05, 2)
        if room_grid.is_free(pose_new[None, :2])[0]:
            pose = pose_new
        good = ranges_at(room_grid, pose[None], g)[0]
        scan = {"ok": good, "hostile": r_hostile, "nan": np.full(BEAMS, np.nan), "zeros": np.zeros(BEAMS),
                "huge": np.full(BEAMS, 1e30), "none": None, "short": good[:-1], "long": np.r_[good, 1.0],
                "stuck": last_good}[s["scan"]]
        o = s["odom"]
        if isinstance(o, str):
            o = {"move": odom + [0.05, 0.0, 0.01], "same": odom, "none": None, "str": "x"}[o]
        else:
            o = odom + o
        if o is not None and not isinstance(o, str) and np.all(np.isfinite(o)):
            odom = o
        stamp = None if s["dt"] is None else t + s["dt"]
        if stamp is not None:
            t = stamp
        res, est = outcome(loc.step, make_image(s["img"], pose, g), scan, o, stamp=stamp)
        bad_img = s["img"] not in IMAGE_OK and s["img"] != "none"
        bad_scan = s["scan"] in ("short", "long")
        if res == "error":
            assert bad_img or bad_scan or isinstance(o, str), (s, est)
            continue
        assert not bad_scan and not isinstance(o, str), s
        check_estimate(est, room_grid)
        check_particles(loc.mcl)
        assert est.status == loc.status
        if est.network_pose is not None:
            check_pose(est.network_pose, "network pose")
            assert math.isfinite(est.u_p) and math.isfinite(est.u_q)
        if s["img"] == "none" and scan is not None:
            assert "no_image" in est.flags
        if scan is None:
            assert "no_scan" in est.flags
        if o is None:
            assert "no_odom" in est.flags
        elif not np.all(np.isfinite(o)):
            assert "bad_odom" in est.flags
        last_good = good
    # after any sequence a clean frame is still processed
    est = loc.step(images_at(pose[None])[0], ranges_at(room_grid, pose[None], g)[0], odom + [0.2, 0, 0])
    check_estimate(est, room_grid)
    check_particles(loc.mcl)


@settings(max_examples=examples(20))
@given(pose=hnp.arrays(np.float64, 3, elements=st.one_of(st.floats(-1e4, 1e4), st.sampled_from([np.nan, np.inf]))),
       var=st.floats(0, 1e6))
def test_initialize_anywhere(room_grid, pose, var):
    """A pose outside the map (or inside a wall) still gives particles inside the bounds; NaN is an InputError."""
    loc = make_loc(room_grid, None, None, 0)
    res, err = outcome(loc.initialize, pose, np.eye(3) * var)
    if not np.all(np.isfinite(pose)):
        assert res == "error"
        return
    assert res == "ok", err
    check_particles(loc.mcl)
    est = loc.step(None, ranges_at(room_grid, free_poses(room_grid, 1, 1))[0], np.zeros(3))
    check_estimate(est)
    check_particles(loc.mcl)


def test_mcl_only_localizer_waits_for_initialize(room_grid):
    loc = make_loc(room_grid, None, None, 0)
    pose = free_poses(room_grid, 1, 3)[0]
    est = loc.step(None, ranges_at(room_grid, pose[None])[0], np.zeros(3))
    assert est.status == "uninitialized" and "initialize()" in est.reason
    check_estimate(est)
    loc.initialize(pose, np.diag([0.05, 0.05, 0.02]))
    for _ in range(5):
        est = loc.step(None, ranges_at(room_grid, pose[None])[0], np.zeros(3))
    check_estimate(est)
    assert np.hypot(*(est.pose[:2] - pose[:2])) < 0.3


def test_dropped_and_black_frames_do_not_stop_tracking(room_grid, fusion_predictor):
    """Fusion model: None images skip the network (flag), black images still run it; MCL keeps tracking."""
    loc = make_loc(room_grid, fusion_predictor, None, 0)
    pose = np.array([1.0, 0.6, 0.0])
    loc.initialize(pose, np.diag([0.02, 0.02, 0.01]))
    g = np.random.default_rng(0)
    for k in range(40):
        pose = pose + [0.04, 0.0, 0.0]
        img = [None, np.zeros((H, W, 3), np.uint8), images_at(pose[None])[0]][k % 3]
        est = loc.step(img, ranges_at(room_grid, pose[None], g)[0], pose - [1.0, 0.6, 0.0], stamp=k * 0.125)
        check_estimate(est, room_grid)
        if img is None:
            assert "no_image" in est.flags and est.network_pose is None
        else:
            assert est.network_pose is not None
    assert np.hypot(*(est.pose[:2] - pose[:2])) < 0.3, (est.pose, pose)


class FaultyNetwork:
    """The real tiny predictor whose outputs are overwritten with hostile values (fault injection of the
    network output: what a diverged or corrupted model could give)."""

    def __init__(self, real, faults):
        self.real, self.faults, self.k = real, faults, 0
        self.mode, self.lidar, self.camera = real.mode, real.lidar, real.camera

    def predict(self, img, ranges):
        p = self.real.predict(img, ranges)
        f = self.faults[self.k % len(self.faults)]
        self.k += 1
        for name, v in f.items():
            if name == "pose":
                p.pose = np.asarray(v, dtype=np.float64)
            else:
                setattr(p, name, v)
        return p


NET_FAULT = st.one_of(
    st.just({}),
    st.fixed_dictionaries({}, optional={
        "u_p": st.sampled_from([np.nan, np.inf, -1.0, 0.0, 1e-30, 1e30]),
        "u_q": st.sampled_from([np.nan, np.inf, -1.0, 0.0, 1e30]),
        "heading_var_rad2": st.sampled_from([np.nan, np.inf, -1.0, 0.0, 1e30]),
        "pose": st.sampled_from([[np.nan, 1.0, 0.0], [1e9, -1e9, 0.0], [4.0, 3.0, 1e6], [np.inf, 0, 0],
                                 [-50.0, 3.0, 0.0]]),
    }),
)


@settings(max_examples=examples(15))
@given(faults=st.lists(NET_FAULT, min_size=1, max_size=4), n=st.integers(1, 6), seed=st.integers(0, 20))
def test_step_with_hostile_network_outputs(room_grid, fusion_predictor, faults, n, seed):
    """NaN / inf / negative uncertainties and NaN / off-map poses from the network: never a NaN estimate,
    never an exception; a non-finite output is dropped and flagged."""
    loc = make_loc(room_grid, FaultyNetwork(fusion_predictor, faults), None, seed, use_gate=False)
    g = np.random.default_rng(seed)
    pose = np.array([1.0, 0.6, 0.0])
    for k in range(n):
        pose = pose + [0.04, 0.0, 0.0]
        f = faults[k % len(faults)]
        est = loc.step(images_at(pose[None])[0], ranges_at(room_grid, pose[None], g)[0], pose - [1.0, 0.6, 0.0])
        check_estimate(est, room_grid)
        check_particles(loc.mcl)
        finite = all(np.all(np.isfinite(v)) for k2, v in f.items() if k2 in ("pose", "u_p", "u_q", "heading_var_rad2"))
        assert ("bad_network_output" in est.flags) == (not finite), (f, est.flags)
