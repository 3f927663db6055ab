"""File fuzzing: truncated, bit-flipped, zeroed and padded maps (PGM / PNG / YAML), sequences, checkpoints,
gate files, CARMEN logs, ROS bags, TUM trajectories and relations files.

Outcome rule: the reader returns data that passes its own checks, or raises the HybridlocError subclass of
its format with a message that names the file. Never another exception.
"""

import shutil
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from relworld import CAMERA, LIDAR, examples, free_poses, images_at, make_grid, ranges_at

from hybridloc.errors import CheckpointError, ConfigError, HybridlocError, LogFormatError, MapError, SequenceError
from hybridloc.formats.carmen import read_carmen
from hybridloc.formats.relations import read_relations
from hybridloc.formats.rosbag import read_bag
from hybridloc.formats.sequence import SequenceReader, write_sequence
from hybridloc.formats.tum import read_tum, write_tum
from hybridloc.grid import load_map

INTEL = Path(__file__).resolve().parents[1] / "data" / "intel"

# a mutation: (kind, position in [0, 1), length / byte value)
MUTATION = st.tuples(st.sampled_from(["truncate", "flip", "flip", "zero", "garbage", "empty"]),
                     st.floats(0, 1, exclude_max=True), st.integers(1, 64))


def mutate(path: Path, m, rng_seed: int = 0) -> None:
    """Apply one mutation in place."""
    kind, pos, k = m
    b = bytearray(path.read_bytes())
    n = len(b)
    i = int(pos * n) if n else 0
    if kind == "truncate":
        b = b[:i]
    elif kind == "flip" and n:
        g = np.random.default_rng(rng_seed + i)
        for j in g.integers(0, n, size=min(k, 8)):
            b[j] ^= 1 << int(g.integers(0, 8))
    elif kind == "zero":
        b[i:i + k] = bytes(len(b[i:i + k]))
    elif kind == "garbage":
        b[i:i] = bytes(np.random.default_rng(rng_seed + k).integers(0, 256, k, dtype=np.uint8))
    elif kind == "empty":
        b = bytearray()
    path.write_bytes(bytes(b))


def expect(fn, err_cls, name: str):
    """Call fn; accept a result or err_cls whose message names the file ``name``."""
    try:
        return fn()
    except err_cls as e:
        assert name in str(e), f"message does not name {name}: {e}"
        return None


# ------------------------------------------------------------------ maps
@pytest.fixture(scope="module")
def map_files(tmp_path_factory):
    root = tmp_path_factory.mktemp("maps")
    g = make_grid()
    g.save(root / "room.yaml")
    g.save(root / "roompng.yaml", image_name="roompng.png")
    return root


@settings(max_examples=examples(60))
@given(which=st.sampled_from(["room.pgm", "room.yaml", "roompng.png", "roompng.yaml"]), m=MUTATION)
def test_fuzzed_map(map_files, tmp_path_factory, which, m):
    d = tmp_path_factory.mktemp("m")
    for f in map_files.iterdir():
        shutil.copy(f, d / f.name)
    mutate(d / which, m)
    yaml_name = "room.yaml" if which.startswith("room.") else "roompng.yaml"
    g = expect(lambda: load_map(d / yaml_name), MapError, str(d))
    if g is not None:
        assert g.data.ndim == 2 and g.data.size > 0 and g.resolution > 0
        assert np.isin(g.data, [-1, 0, 100]).all() or g.mode != "trinary"


# ------------------------------------------------------------------ sequences
@pytest.fixture(scope="module")
def seq_dir(tmp_path_factory):
    root = tmp_path_factory.mktemp("seq")
    grid = make_grid()
    poses = free_poses(grid, 6, 0)
    write_sequence(root / "s", LIDAR, CAMERA, None, np.arange(6) * 0.1, ranges_at(grid, poses), poses, gt=poses,
                   images=images_at(poses))
    return root / "s"


@settings(max_examples=examples(60))
@given(which=st.sampled_from(["sequence.yaml", "times.npy", "ranges.npy", "odom.npy", "gt.npy", "images.npy"]),
       m=MUTATION)
def test_fuzzed_sequence(seq_dir, tmp_path_factory, which, m):
    d = tmp_path_factory.mktemp("q") / "s"
    shutil.copytree(seq_dir, d)
    mutate(d / which, m)

    def read_all():
        r = SequenceReader(d)
        r.verify()
        for f in r:
            assert f.scan.num_beams == LIDAR.num_beams
        return r

    expect(read_all, SequenceError, str(d))


def test_sequence_with_a_file_removed(seq_dir, tmp_path):
    for name in ("sequence.yaml", "ranges.npy", "images.npy"):
        d = tmp_path / name / "s"
        shutil.copytree(seq_dir, d)
        (d / name).unlink()
        with pytest.raises(SequenceError, match=str(d)):
            SequenceReader(d)


# ------------------------------------------------------------------ checkpoints and run folders
@settings(max_examples=examples(30))
@given(which=st.sampled_from(["best.pt", "last.pt", "config.yaml", "gate.json"]), m=MUTATION)
def test_fuzzed_run_folder(tiny_runs, tmp_path_factory, which, m):
    """Predictor.load + Gate.load on a damaged run: CheckpointError / ConfigError naming the file, or a
    predictor whose outputs are finite (or an InputError saying the weights give a non-finite pose)."""
    from hybridloc.net import Gate, Predictor

    d = tmp_path_factory.mktemp("r") / "run"
    shutil.copytree(tiny_runs["fusion"], d)
    if which == "best.pt":
        (d / "last.pt").unlink()  # else the loader could not be fooled into last.pt
    mutate(d / which, m)

    def load():
        p = Predictor.load(d, mc_samples=2)
        Gate.load(d, 70)
        pose = free_poses(make_grid(), 1, 0)[0]
        try:
            pr = p.predict(images_at(pose[None])[0], ranges_at(make_grid(), pose[None])[0])
        except HybridlocError as e:
            assert "non-finite" in str(e)
            return None
        assert np.all(np.isfinite(pr.pose)) and np.isfinite(pr.u_p) and np.isfinite(pr.u_q)
        return p

    expect(load, (CheckpointError, ConfigError), str(d))


def test_checkpoint_of_another_config(tiny_runs, tmp_path):
    """A scan-only checkpoint under the fusion run's config (and the other way round) is a CheckpointError."""
    from hybridloc.net import Predictor

    for a, b in (("fusion", "scan"), ("scan", "fusion")):
        d = tmp_path / f"{a}-with-{b}"
        shutil.copytree(tiny_runs[a], d)
        shutil.copy(tiny_runs[b] / "best.pt", d / "best.pt")
        with pytest.raises(CheckpointError, match="another model configuration") as e:
            Predictor.load(d)
        assert str(d / "best.pt") in str(e.value)


def test_resume_with_another_config_is_refused(tiny_runs, tmp_path):
    import relworld

    from hybridloc.net.train import train_arrays

    d = tmp_path / "run"
    shutil.copytree(tiny_runs["scan"], d)
    grid = make_grid()
    arr = relworld.frame_arrays(grid, 16, 0, images=True)
    with pytest.raises(CheckpointError, match=str(d)):
        train_arrays(arr, arr, relworld.tiny_net_params("fusion", 3), d, resume=True, progress=False)


# ------------------------------------------------------------------ robot logs
@settings(max_examples=examples(40))
@given(m=MUTATION, strict=st.booleans())
def test_fuzzed_carmen_log(tmp_path_factory, m, strict):
    p = tmp_path_factory.mktemp("c") / "intel.gfs.log"
    shutil.copy(INTEL / "intel_sample.gfs.log", p)
    mutate(p, m)
    log = expect(lambda: read_carmen(p, strict=strict), LogFormatError, str(p))
    if log is not None:
        lasers = log.laser()
        if lasers:
            a = log.laser_arrays()
            assert a["ranges"].ndim == 2
        t, o = log.odom_arrays()
        assert o.shape[1:] == (3,) and len(t) == len(o)


@settings(max_examples=examples(30))
@given(m=MUTATION)
def test_fuzzed_bag(tmp_path_factory, m):
    p = tmp_path_factory.mktemp("b") / "intel.bag"
    shutil.copy(INTEL / "intel_sample.bag", p)
    mutate(p, m)
    data = expect(lambda: read_bag(p), LogFormatError, str(p))
    if data is not None and data.ranges is not None:
        assert data.ranges.ndim == 2 and len(data.scan_stamps) == data.ranges.shape[0]


@settings(max_examples=examples(40))
@given(m=MUTATION)
def test_fuzzed_relations(tmp_path_factory, m):
    p = tmp_path_factory.mktemp("rel") / "intel.relations"
    shutil.copy(INTEL / "intel_sample.relations", p)
    mutate(p, m)
    rel = expect(lambda: read_relations(p), LogFormatError, str(p))
    if rel is not None:
        assert np.all(np.isfinite(rel.delta))


@settings(max_examples=examples(40))
@given(m=MUTATION)
def test_fuzzed_tum(tmp_path_factory, m):
    p = tmp_path_factory.mktemp("tum") / "traj.tum"
    poses = free_poses(make_grid(), 20, 0)
    write_tum(p, np.arange(20) * 0.1, poses)
    mutate(p, m)
    res = expect(lambda: read_tum(p), LogFormatError, str(p))
    if res is not None:
        t, q = res
        assert q.shape == (len(t), 3) and np.all(np.isfinite(q)) and np.all(np.abs(q[:, 2]) <= np.pi + 1e-12)


GATE_DOCS = ['[]', '"x"', '{"thresholds": 5}', '{"thresholds": {"70": 5}}',
             '{"thresholds": {"70": {"u_p": "a", "u_q": 1}}}', '{"thresholds": {"70": {"u_q": 1}}}',
             '{"thresholds": {"70": {"u_p": null, "u_q": [1]}}}', '{"thresholds": {}}']


@pytest.mark.parametrize("doc", GATE_DOCS)
def test_gate_file_with_wrong_structure(tiny_runs, tmp_path, doc):
    from hybridloc.net import Gate

    d = tmp_path / "run"
    shutil.copytree(tiny_runs["fusion"], d)
    (d / "gate.json").write_text(doc)
    with pytest.raises((CheckpointError, ConfigError), match=str(d / "gate.json")):
        Gate.load(d, 70)


def _ck_variants():
    return {
        "not_a_dict": lambda ck: [1, 2, 3],
        "no_state_dict": lambda ck: {k: v for k, v in ck.items() if k != "state_dict"},
        "normalizer_empty": lambda ck: {**ck, "normalizer": {}},
        "normalizer_str": lambda ck: {**ck, "normalizer": "x"},
        "scale_nan": lambda ck: {**ck, "normalizer": {"mean": [0.0, 0.0], "scale": float("nan")}},
        "scale_zero": lambda ck: {**ck, "normalizer": {"mean": [0.0, 0.0], "scale": 0.0}},
        "mean_short": lambda ck: {**ck, "normalizer": {"mean": [0.0], "scale": 1.0}},
        "lidar_str": lambda ck: {**ck, "lidar": "x"},
        "lidar_bad_beams": lambda ck: {**ck, "lidar": {**ck["lidar"], "num_beams": -3}},
        "lidar_unknown_field": lambda ck: {**ck, "lidar": {**ck["lidar"], "colour": 1}},
        "camera_str": lambda ck: {**ck, "camera": "x"},
        "weights_nan": lambda ck: {**ck, "state_dict": {k: v * float("nan") if v.is_floating_point() else v
                                                        for k, v in ck["state_dict"].items()}},
        "weights_missing": lambda ck: {**ck, "state_dict": dict(list(ck["state_dict"].items())[1:])},
        "weights_shape": lambda ck: {**ck, "state_dict": {k: (v[:1] if v.ndim else v)
                                                          for k, v in ck["state_dict"].items()}},
        "format_other": lambda ck: {**ck, "format": "something-else"},
    }


@pytest.mark.parametrize("variant", sorted(_ck_variants()))
def test_checkpoint_with_wrong_structure(tiny_runs, tmp_path, variant):
    """A loadable torch file whose content is wrong: CheckpointError/ConfigError naming the file, or (NaN weights)
    an InputError at prediction time - never a KeyError / RuntimeError."""
    import torch

    from hybridloc.net import Predictor

    d = tmp_path / "run"
    shutil.copytree(tiny_runs["fusion"], d)
    (d / "last.pt").unlink()
    ck = torch.load(d / "best.pt", weights_only=True)
    torch.save(_ck_variants()[variant](ck), d / "best.pt")
    try:
        p = Predictor.load(d, mc_samples=2)
    except (CheckpointError, ConfigError) as e:
        assert str(d) in str(e), e
        return
    pose = free_poses(make_grid(), 1, 0)[0]
    with pytest.raises(HybridlocError):
        p.predict(images_at(pose[None])[0], ranges_at(make_grid(), pose[None])[0])
