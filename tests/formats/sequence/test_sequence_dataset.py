"""Datasets: split.yaml round trip through Dataset, and refusal of overlapping, missing or absent splits."""

import numpy as np
import pytest
from seqdata import LIDAR

from hybridloc.errors import InputError, SequenceError
from hybridloc.formats.sequence import Dataset, write_dataset_split, write_sequence


def test_dataset_split(tmp_path, frames):
    rng = np.random.default_rng(3)
    for n in ("s0", "s1", "s2"):
        write_sequence(tmp_path / n, LIDAR, None, None, *frames(2 + int(n[1]), rng)[:3])
    write_dataset_split(tmp_path, train=["s0", "s1"], val=[], test=["s2"], meta={"world": "lab"})
    ds = Dataset(tmp_path)
    assert ds.path == tmp_path
    assert ds.split_names("train") == ["s0", "s1"] and ds.split_names("val") == []
    assert [len(s) for s in ds.sequences("train")] == [2, 3]
    assert ds.num_frames("test") == 4
    assert ds.split_names("all") == ["s0", "s1", "s2"]
    assert ds.meta == {"world": "lab"}
    with pytest.raises(InputError, match="unknown split"):
        ds.split_names("training")
    with pytest.raises(InputError, match="both"):
        write_dataset_split(tmp_path, train=["s0"], test=["s0"])
    write_dataset_split(tmp_path, train=["s0", "missing"])
    with pytest.raises(SequenceError, match="missing"):
        Dataset(tmp_path)
    with pytest.raises(SequenceError, match="split.yaml"):
        Dataset(tmp_path / "s0")
