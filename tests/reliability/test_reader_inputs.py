"""Property-based tests of the readers and writers on generated (not mutated) hostile content: map YAML
fields of every type, CARMEN / TUM / relations lines built from hostile tokens, SequenceWriter.append and
SequenceReader indexing with hostile arguments."""

import math

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from relworld import CAMERA, LIDAR, examples, make_grid

from hybridloc.errors import InputError, LogFormatError, MapError, SequenceError
from hybridloc.formats.carmen import read_carmen
from hybridloc.formats.relations import read_relations
from hybridloc.formats.sequence import SequenceReader, SequenceWriter
from hybridloc.formats.tum import read_tum
from hybridloc.grid import load_map

ANY_VALUE = st.one_of(
    st.none(), st.booleans(), st.integers(-10**6, 10**6), st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12), st.lists(st.one_of(st.floats(-1e3, 1e3), st.text(max_size=3)), max_size=4),
    st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
)
MAP_FIELDS = ["image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"]


@pytest.fixture(scope="module")
def good_map(tmp_path_factory):
    root = tmp_path_factory.mktemp("gm")
    make_grid().save(root / "room.yaml")
    return root


@settings(max_examples=examples(80))
@given(changes=st.dictionaries(st.sampled_from(MAP_FIELDS + ["extra"]), st.one_of(ANY_VALUE, st.just("__drop__")),
                               min_size=1, max_size=3),
       image=st.sampled_from(["room.pgm", "missing.pgm", "room.yaml", ".", "/dev/null", ""]))
def test_map_yaml_with_any_field_values(good_map, tmp_path_factory, changes, image):
    d = tmp_path_factory.mktemp("y")
    (d / "room.pgm").write_bytes((good_map / "room.pgm").read_bytes())
    meta = yaml.safe_load((good_map / "room.yaml").read_text())
    meta["image"] = image
    for k, v in changes.items():
        if v == "__drop__":
            meta.pop(k, None)
        else:
            meta[k] = v
    (d / "room.yaml").write_text(yaml.safe_dump(meta))
    try:
        g = load_map(d / "room.yaml")
    except MapError as e:
        assert str(d) in str(e)
        return
    assert g.resolution > 0 and math.isfinite(g.resolution) and g.data.ndim == 2
    assert all(math.isfinite(v) for v in g.origin)


TOKENS = st.one_of(st.sampled_from(["FLASER", "ODOM", "ROBOTLASER1", "RAWLASER1", "PARAM", "#", "nan", "inf", "-inf",
                                    "1e999", "0", "-1", "180", "361", "x", "", "\t", "1,5"]),
                   st.floats(-1e4, 1e4).map(lambda v: f"{v:.3f}"), st.integers(-5, 400).map(str))


@settings(max_examples=examples(80))
@given(lines=st.lists(st.lists(TOKENS, min_size=0, max_size=14), min_size=0, max_size=8), strict=st.booleans())
def test_carmen_any_lines(tmp_path_factory, lines, strict):
    p = tmp_path_factory.mktemp("cl") / "gen.log"
    p.write_text("\n".join(" ".join(t) for t in lines) + "\n")
    try:
        log = read_carmen(p, strict=strict)
    except LogFormatError as e:
        assert str(p) in str(e)
        return
    for rec in log.laser():
        assert np.asarray(rec.ranges).ndim == 1
    t, o = log.odom_arrays()
    assert o.shape == (len(t), 3)


@settings(max_examples=examples(60))
@given(lines=st.lists(st.lists(TOKENS, min_size=0, max_size=9), min_size=0, max_size=6),
       kind=st.sampled_from(["tum", "relations"]))
def test_tum_and_relations_any_lines(tmp_path_factory, lines, kind):
    p = tmp_path_factory.mktemp("tl") / f"gen.{kind}"
    p.write_text("\n".join(" ".join(t) for t in lines))
    try:
        res = read_tum(p) if kind == "tum" else read_relations(p)
    except LogFormatError as e:
        assert str(p) in str(e)
        return
    if kind == "tum":
        t, q = res
        assert q.shape == (len(t), 3) and np.all(np.isfinite(q))
    else:
        assert np.all(np.isfinite(res.delta)) and len(res.t1) == len(res.delta)


FRAME_ARG = st.fixed_dictionaries({
    "t": st.one_of(st.floats(-1, 10, allow_nan=False), st.sampled_from([np.nan, np.inf, "x", None])),
    "ranges": st.sampled_from(["ok", "nan", "short", "str", "2d", "none"]),
    "odom": st.sampled_from(["ok", "nan", "short", "str", "huge"]),
    "image": st.sampled_from(["ok", "none", "float", "small", "gray"]),
})


@settings(max_examples=examples(40))
@given(frames=st.lists(FRAME_ARG, min_size=1, max_size=6))
def test_sequence_writer_append_any_arguments(tmp_path_factory, frames):
    """append raises InputError on bad arguments; the frames it accepted read back exactly."""
    out = tmp_path_factory.mktemp("sw") / "seq"
    accepted = []
    try:
        _write(out, frames, accepted)
    except SequenceError as e:
        assert not accepted and "no frames" in str(e)  # an empty sequence is refused, nothing is left at out
        assert not out.exists()
        return
    r = SequenceReader(out)
    r.verify()
    assert len(r) == len(accepted)
    for fr in r:
        assert np.all(np.isfinite(fr.odom))
        assert fr.image.shape == CAMERA.shape


def _write(out, frames, accepted):
    B = LIDAR.num_beams
    good_r = np.linspace(0.5, 5.0, B).astype(np.float32)
    with SequenceWriter(out, LIDAR, CAMERA, None) as w:
        for f in frames:
            r = {"ok": good_r, "nan": np.full(B, np.nan), "short": good_r[:-1], "str": np.array(["a"] * B),
                 "2d": good_r[None], "none": None}[f["ranges"]]
            o = {"ok": np.array([1.0, 2.0, 0.5]), "nan": np.array([np.nan, 0, 0]), "short": np.zeros(2), "str": "abc",
                 "huge": np.array([1e300, -1e300, 40.0])}[f["odom"]]
            img = {"ok": np.zeros(CAMERA.shape, np.uint8), "none": None, "float": np.zeros(CAMERA.shape),
                   "small": np.zeros((4, 4, 3), np.uint8), "gray": np.zeros(CAMERA.shape[:2], np.uint8)}[f["image"]]
            try:
                w.append(f["t"], r, o, image=img)
                accepted.append(f)
            except InputError as e:
                assert str(out) in str(e)


@pytest.fixture(scope="module")
def small_seq(tmp_path_factory):
    out = tmp_path_factory.mktemp("ss") / "seq"
    with SequenceWriter(out, LIDAR, None, None) as w:
        for i in range(5):
            w.append(i * 0.1, np.full(LIDAR.num_beams, 2.0), np.zeros(3))
    return SequenceReader(out)


@settings(max_examples=examples(40))
@given(i=st.one_of(st.integers(-10**12, 10**12), st.floats(allow_nan=True), st.booleans(), st.text(max_size=3),
                   st.none(), st.tuples(st.integers(0, 3))))
def test_sequence_reader_any_index(small_seq, i):
    """An integer in range gives a frame; out of range IndexError (the sequence protocol); anything else InputError."""
    try:
        fr = small_seq[i]
    except IndexError as e:
        assert str(small_seq.path) in str(e)
        assert isinstance(i, int) and not isinstance(i, bool) and not -5 <= i < 5
        return
    except InputError as e:
        assert str(small_seq.path) in str(e)
        assert not isinstance(i, int) or isinstance(i, bool)
        return
    assert isinstance(i, int) and -5 <= i < 5
    assert fr.scan.num_beams == LIDAR.num_beams


@pytest.mark.parametrize("what", ["missing", "file_not_dir", "empty_dir", "partial"])
def test_sequence_reader_on_non_sequences(tmp_path, what):
    p = tmp_path / ("x.partial" if what == "partial" else "x")
    if what == "file_not_dir":
        p.write_text("hello")
    elif what in ("empty_dir", "partial"):
        p.mkdir()
    with pytest.raises(SequenceError, match=str(p)):
        SequenceReader(p)
