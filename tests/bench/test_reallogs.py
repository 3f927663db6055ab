"""The real-log benchmark: nav2 AMCL adapter (hand-made map, ray-cast scans), keyframes, metrics, missing extra.

Every call into the ``amcl`` bindings runs in a forked child with a timeout (``run_nav2(isolate=True)``):
a hung call fails the test instead of hanging the suite.
"""

import importlib.util
import json
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from hybridloc.bench import nav2_amcl, reallogs
from hybridloc.bench.nav2_amcl import Nav2Missing, Nav2Params, nav2_cov, nav2_grid, nav2_ranges, run_nav2
from hybridloc.errors import HybridlocError
from hybridloc.eval.tracking import dead_reckoning
from hybridloc.formats.relations import Relations
from hybridloc.geometry import compose, relative
from hybridloc.grid import OccupancyGrid
from hybridloc.sensors import LidarSpec

REPO = Path(__file__).resolve().parents[2]
HAVE_AMCL = importlib.util.find_spec("amcl") is not None
needs_amcl = pytest.mark.skipif(not HAVE_AMCL, reason="optional 'amcl' package (nav2 bindings) not installed")
RMAX = 8.0


def room(res: float, origin=(-2.0, -1.0)) -> OccupancyGrid:
    """An 8 m x 6 m walled room with four boxes, none mirrored (so a flipped map does not fit)."""
    d = np.zeros((int(round(6 / res)), int(round(8 / res))), dtype=np.int16)
    d[0, :] = d[-1, :] = d[:, 0] = d[:, -1] = 100
    for x0, y0, x1, y1 in ((1, 1, 2, 1.5), (5, 4, 5.5, 5.5), (6, 1, 7, 1.3), (3, 3.5, 3.3, 4)):
        d[int(y0 / res):int(y1 / res), int(x0 / res):int(x1 / res)] = 100
    return OccupancyGrid(d, res, (origin[0], origin[1], 0.0))


LIDAR = LidarSpec(num_beams=180, angle_min_rad=-np.pi, angle_increment_rad=np.deg2rad(2.0), range_min_m=0.05,
                  range_max_m=RMAX, rate_hz=10.0)


def loop_path(n: int = 120, origin=(-2.0, -1.0)) -> np.ndarray:
    """(n, 3) poses on an ellipse around the room's centre, heading along the path."""
    t = np.linspace(0, 2 * np.pi, n)
    p = np.stack([origin[0] + 4 + 2.2 * np.cos(t), origin[1] + 3 + 1.6 * np.sin(t), t + np.pi / 2], 1)
    p[:, 2] = np.arctan2(np.sin(p[:, 2]), np.cos(p[:, 2]))
    return p


def track(map_for_nav2: OccupancyGrid, truth_map: OccupancyGrid, particles: int = 500, start_off=(0.0, 0.0, 0.0)):
    """nav2 AMCL on scans ray-cast in ``truth_map`` along the loop with exact odometry: est - truth (N, 3)."""
    path = loop_path()
    odom = relative(np.repeat(path[:1], len(path), 0), path)  # odometry frame = the start pose
    ranges = truth_map.raycast_poses(path, LIDAR.angles, RMAX)
    ranges[:, ::7] = np.nan  # some no-returns
    p = Nav2Params(update_min_d=0.0, update_min_a=0.0).with_particles(particles)
    r = run_nav2(map_for_nav2, LIDAR, odom, ranges, path[0] + np.asarray(start_off), nav2_cov([0.1, 0.1, 0.05]), p,
                 seed=3, progress=False, timeout_s=60)
    assert r["steps"] == len(path) and r["max_beams"] == 60
    return r["est"] - path


@needs_amcl
def test_nav2_adapter_converges_on_a_hand_made_map():
    g = room(0.1)
    e = track(g, g, start_off=(0.15, -0.1, 0.05))
    pos = np.hypot(e[:, 0], e[:, 1])
    assert pos[0] > 0.1  # it starts off ...
    assert pos[60:].mean() < 0.05 and pos[60:].max() < 0.1  # ... and converges near the truth


@needs_amcl
def test_nav2_grid_rows_and_origin_at_a_known_pose():
    """Coarse cells (0.25 m): the bindings' origin is cell 0's centre, so the adapter passes corner + res/2;
    passing the corner (emulated by a map shifted by -res/2) biases the estimate by about -res/2 in x and y,
    and rows in the wrong order (row 0 at the top, as in the PGM) lose the robot."""
    g = room(0.25)
    data, res, ox, oy = nav2_grid(g)
    assert (res, ox, oy) == (0.25, -2.0 + 0.125, -1.0 + 0.125)
    assert np.array_equal(data[0] == 100, g.occupied_mask[0]) and data.dtype == np.int64
    good = track(g, g)[60:, :2].mean(0)
    shifted = track(room(0.25, origin=(-2.125, -1.125)), g)[60:, :2].mean(0)
    flipped = track(OccupancyGrid(np.flipud(g.data).copy(), 0.25, g.origin), g)
    assert np.all(np.abs(good) < 0.08), good  # measured (-0.03, -0.06): nav2 ranges run cell centre to centre
    assert np.all(np.abs(shifted - good + 0.125) < 0.04), shifted - good  # measured (-0.129, -0.113)
    assert np.hypot(flipped[:, 0], flipped[:, 1]).max() > 0.5


@needs_amcl
def test_nav2_caps_max_beams_and_reseeds():
    g = room(0.1)
    path = loop_path(60)  # 0.2 m and 0.1 rad per step
    odom = relative(np.repeat(path[:1], 60, 0), path)
    few = LidarSpec(num_beams=20, angle_min_rad=-np.pi, angle_increment_rad=np.deg2rad(18), range_max_m=RMAX)
    ranges = g.raycast_poses(path, few.angles, RMAX)
    runs = [run_nav2(g, few, odom, ranges, path[0], nav2_cov([0.1, 0.1, 0.05]), Nav2Params().with_particles(300),
                     seed=s, progress=False, timeout_s=30) for s in (1, 1, 2)]
    assert runs[0]["max_beams"] == 20  # 60 > 20 beams would hang the bindings
    assert np.array_equal(runs[0]["est"], runs[1]["est"]) and not np.array_equal(runs[0]["est"], runs[2]["est"])
    last, due = odom[0], 1  # nav2's gating by hand: |dx| or |dy| > 0.25 m or |dθ| > 0.2 rad since the last step
    for o in odom[1:]:
        d = o - last
        if abs(d[0]) > 0.25 or abs(d[1]) > 0.25 or abs(np.arctan2(np.sin(d[2]), np.cos(d[2]))) > 0.2:
            last, due = o, due + 1
    assert runs[0]["steps"] == due and 20 < due < 40


def test_nav2_ranges_and_gating():
    r = nav2_ranges([np.nan, np.inf, 9.0, 8.0, 0.01, 0.0, 3.5], 0.05, 8.0)
    assert r.tolist() == [8.0, 8.0, 8.0, 8.0, 8.0, 8.0, 3.5]
    assert nav2_amcl.nav2_update_due([0.0, 0.26, 0.0], 0.25, 0.2)
    assert not nav2_amcl.nav2_update_due([0.2, 0.2, 0.19], 0.25, 0.2)  # 0.28 m, but per axis (as nav2)


def test_missing_amcl_package_is_a_clear_skip(monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "amcl", None)  # import amcl -> ImportError
    with pytest.raises(Nav2Missing, match="pip install amcl==0.1.2"):
        nav2_amcl.import_amcl()
    said = []
    prep = tiny_log(tmp_path)
    cfg, mcl, amcl_p = reallogs.method_params(None, 200)
    rows = reallogs.benchmark_log(prep, mcl, amcl_p, 200, methods=("mcl", "nav2"), rates=("full",), limit=40,
                                  progress=False, say=said.append)
    assert [r["method"] for r in rows] == ["odometry", "mcl"]
    assert len(said) == 1 and "nav2: skipped" in said[0] and "not installed" in said[0]


def test_keyframes_on_a_hand_path():
    # 0.2 m steps along x (kept every 3rd: 0.6 m >= 0.5), then 0.1 rad turns on the spot at x = 1.4
    # (scan 7 is 0.2 m and 9 is 0.2 rad from 6; 10 is 0.3 rad >= 0.25, then 13)
    o = [[0.2 * i, 0.0, 0.0] for i in range(8)] + [[1.4, 0.0, 0.1 * k] for k in range(1, 7)]
    assert reallogs.keyframes(np.array(o)).tolist() == [0, 3, 6, 10, 13]
    assert reallogs.keyframes(np.zeros((0, 3))).tolist() == []
    back = np.array([[0, 0, 0], [0.3, 0, 0], [0.1, 0, 0], [-0.55, 0, 0]], float)  # distance from the last kept,
    # not the distance travelled (0.5 m at scan 2)
    assert reallogs.keyframes(back).tolist() == [0, 3]


def test_trajectory_metrics_on_a_known_error():
    gt = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.5], [3, 1, 0.5], [4, 1, 0]], float)
    t = np.arange(5.0)
    rel = Relations(t[:-1], t[1:], relative(gt[:-1], gt[1:]))
    est = gt.copy()
    est[2, :2] += (0.6, 0.8)  # one pose 1 m off: two relations 1 m off, one position 1 m off
    m = reallogs.trajectory_metrics(t, est, gt, rel, 0.001)
    assert m["rel_n"] == 4 and m["rel_total"] == 4
    assert m["rel_trans_m"] == pytest.approx(0.5) and m["rel_rot_deg"] == pytest.approx(0.0, abs=1e-9)
    assert m["pos_median_m"] == 0.0 and m["pos_max_m"] == pytest.approx(1.0) and m["share_over_0p5"] == 0.2
    # a relation stamp 3 ms off a scan is not matched at 1 ms (at 5 ms it would be)
    rel_off = Relations(t[:-1] + 0.003, t[1:], rel.delta)
    assert reallogs.trajectory_metrics(t, est, gt, rel_off, 0.001)["rel_n"] == 0
    assert reallogs.trajectory_metrics(t, est, gt, rel_off, 0.005)["rel_n"] == 4
    dr = dead_reckoning(relative(np.repeat(gt[:1], 5, 0), gt) + [5.0, 0, 0], gt[0])
    assert np.allclose(compose(gt[0], relative(dr[0], dr[4])), gt[4])


def tiny_log(tmp_path, n: int = 60):
    """A PreparedLog of a simulated walk in the hand-made room (gt, exact odometry, ray-cast scans)."""
    from hybridloc.formats.sequence import read_sequence, write_sequence

    g = room(0.1)
    path = loop_path(n)
    lidar = LidarSpec(num_beams=90, angle_min_rad=-np.pi, angle_increment_rad=np.deg2rad(4), range_max_m=RMAX)
    odom = relative(np.repeat(path[:1], n, 0), path)
    t = np.arange(n) * 0.2
    seq = read_sequence(write_sequence(tmp_path / "tiny", lidar, None, None, t,
                                       g.raycast_poses(path, lidar.angles, RMAX).astype(np.float32), odom, gt=path))
    rel = Relations(t[:-5], t[5:], relative(path[:-5], path[5:]))
    return reallogs.PreparedLog("tiny", seq, g, rel, 0.001, tmp_path / "room.yaml")


def test_the_command_runs_a_registry_log_and_skips_the_rest(tmp_path, monkeypatch, capsys):
    from hybridloc.cli.main import build_parser
    from hybridloc.datasets import build_intel, intel_frames
    from hybridloc.formats.convert import write_frames

    s = REPO / "tests" / "data" / "intel"
    (tmp_path / "data" / "intel").mkdir(parents=True)
    shutil.copy(s / "intel_sample.relations", tmp_path / "data" / "intel" / "intel.relations")
    monkeypatch.setenv("HYBRIDLOC_DATA", str(tmp_path / "data"))
    write_frames(tmp_path / "intel_seq", intel_frames(build_intel(s / "intel_sample.bag", s / "intel_sample.gfs.log")))
    args = build_parser().parse_args(["bench", "reallogs", "--logs", "intel", "aces", "--sequences",
                                      f"intel={tmp_path / 'intel_seq'}", "--limit", "400", "--particles", "200",
                                      "--methods", "mcl", "amcl", "--cache", str(tmp_path / "cache"),
                                      "--out", str(tmp_path / "out"), "--no-progress"])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert "aces: skipped: no ground-truth sequence" in out and "hybridloc groundtruth --log" in out
    assert "ground truth on the relations (in-sample)" in out
    rows = json.loads((tmp_path / "out" / "reallogs.json").read_text())["rows"]
    assert {(r["rate"], r["method"]) for r in rows} == {(a, b) for a in reallogs.RATES
                                                       for b in ("odometry", "mcl", "amcl")}
    full = [r for r in rows if r["rate"] == "full" and r["method"] == "mcl"][0]
    assert full["scans"] == 400 and full["rel_n"] == 21 and full["pos_max_m"] < 0.5
    assert (tmp_path / "out" / "reallogs.md").read_text().startswith("| log | rate | method |")
    from hybridloc.formats.relations import read_relations, relation_error
    from hybridloc.formats.tum import read_tum

    assert sorted(p.name for p in (tmp_path / "out").glob("*.tum")) == [
        f"intel_{r}_{m}.tum" for r in ("full", "keyframed") for m in ("amcl", "mcl")]
    t, est = read_tum(tmp_path / "out" / "intel_full_mcl.tum")  # the TUM file scores as the table says
    again = relation_error(t, est, read_relations(tmp_path / "data" / "intel" / "intel.relations"), 0.001)
    assert again.n == 21 and again.trans_mean_m == pytest.approx(full["rel_trans_m"], abs=1e-4)
    bad = build_parser().parse_args(["bench", "reallogs", "--logs", "mine", "--no-progress"])
    with pytest.raises(HybridlocError, match="'mine' is not in the registry"):
        bad.func(bad)


@pytest.mark.slow
@needs_amcl
def test_intel_nav2_defaults_track_the_whole_log(tmp_path):
    """The figures the benchmark reproduces on the full Intel log (nav2 defaults, KLD 500-2000)."""
    prep = reallogs.prepare_log(reallogs.LOGS["intel"], tmp_path, progress=False)
    if isinstance(prep, str):
        pytest.skip(prep)
    s = prep.seq
    r = run_nav2(prep.grid, s.lidar, s.odom, s.ranges, s.gt[0], nav2_cov(reallogs.START_STD),
                 Nav2Params(), seed=0, progress=False, timeout_s=900)
    e = np.hypot(*(r["est"] - s.gt)[:, :2].T)
    assert np.median(e) < 0.08 and e.max() < 0.5


def _turned_scans(offset_rad: float):
    """The loop's scans with every beam turned by ``offset_rad`` (a sensor whose beam 0 sits there)."""
    path = loop_path()
    g = room(0.1)
    a0 = np.full(len(path), LIDAR.angle_min_rad + offset_rad)
    ranges = g.raycast_poses(path, LIDAR.angles + offset_rad, RMAX)
    return g, path, relative(np.repeat(path[:1], len(path), 0), path), ranges, a0


def _heading_bias(est, path):
    d = est[40:, 2] - path[40:, 2]
    return float(np.mean(np.arctan2(np.sin(d), np.cos(d))))


def test_hybridloc_track_reads_each_scans_start_angle():
    from hybridloc.eval.tracking import track as hl_track
    from hybridloc.mcl import MCLParams

    g, path, odom, ranges, a0 = _turned_scans(0.1)
    t = np.arange(len(path)) * 0.1
    args = ("mcl", g, LIDAR, t, odom, ranges, path[0], MCLParams(n_particles=300))
    right = hl_track(*args, seed=1, progress=False, angle_min=a0)["est"]
    wrong = hl_track(*args, seed=1, progress=False)["est"]  # beams read 0.1 rad off: the heading follows
    assert abs(_heading_bias(right, path)) < 0.02
    assert abs(_heading_bias(wrong, path) - 0.1) < 0.03


@needs_amcl
def test_nav2_reads_each_scans_start_angle():
    g, path, odom, ranges, a0 = _turned_scans(0.1)
    p = Nav2Params(update_min_d=0.0, update_min_a=0.0).with_particles(500)
    kw = dict(seed=3, progress=False, timeout_s=60)
    right = run_nav2(g, LIDAR, odom, ranges, path[0], nav2_cov([0.1, 0.1, 0.05]), p, angle_min=a0, **kw)["est"]
    wrong = run_nav2(g, LIDAR, odom, ranges, path[0], nav2_cov([0.1, 0.1, 0.05]), p, **kw)["est"]
    assert abs(_heading_bias(right, path)) < 0.02
    assert abs(_heading_bias(wrong, path) - 0.1) < 0.03
