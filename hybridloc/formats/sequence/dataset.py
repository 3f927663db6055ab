"""Datasets: a folder of sequences plus ``split.yaml`` (:class:`Dataset`, :func:`write_dataset_split`)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import yaml

from hybridloc.errors import InputError, SequenceError
from hybridloc.formats.sequence.header import SPLIT_NAME, SPLITS, is_sequence_dir, yaml_safe
from hybridloc.formats.sequence.reader import SequenceReader
from hybridloc.io_utils import atomic_write_text

__all__ = ["Dataset", "write_dataset_split"]


def write_dataset_split(path, train: Sequence[str] = (), val: Sequence[str] = (), test: Sequence[str] = (),
                        meta: dict | None = None) -> Path:
    """Write ``path/split.yaml`` atomically with the train / val / test sequence names.

    A name may appear in one split only. ``meta`` (optional) is stored under ``meta:``.
    """
    path = Path(path)
    splits = {"train": [str(n) for n in train], "val": [str(n) for n in val], "test": [str(n) for n in test]}
    seen: dict[str, str] = {}
    for s, names in splits.items():
        for n in names:
            if n in seen:
                raise InputError(f"{path / SPLIT_NAME}: sequence '{n}' is in both '{seen[n]}' and '{s}'")
            seen[n] = s
    doc = dict(splits)
    if meta:
        doc["meta"] = yaml_safe(dict(meta), f"{path / SPLIT_NAME}: meta")
    return atomic_write_text(path / SPLIT_NAME, yaml.safe_dump(doc, sort_keys=False))


class Dataset:
    """A folder of sequences plus ``split.yaml`` {train: [names], val: [...], test: [...]}.

    Raises SequenceError naming the folder if it or its split file is missing or malformed, or
    if the split names a sequence that is not there.
    """

    def __init__(self, path):
        self.path = Path(path)
        if not self.path.is_dir():
            raise SequenceError(f"{self.path}: dataset folder not found")
        sp = self.path / SPLIT_NAME
        if not sp.is_file():
            raise SequenceError(f"{self.path}: no {SPLIT_NAME} (not a dataset, or writing was cut off)")
        try:
            doc = yaml.safe_load(sp.read_text()) or {}
        except (yaml.YAMLError, UnicodeDecodeError, OSError) as e:
            raise SequenceError(f"{sp}: unreadable split file ({type(e).__name__})") from None
        if not isinstance(doc, dict):
            raise SequenceError(f"{sp}: expected a mapping with train/val/test lists")
        self._splits: dict[str, list[str]] = {}
        for s in SPLITS:
            names = doc.get(s) or []
            if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
                raise SequenceError(f"{sp}: field '{s}' must be a list of sequence names")
            self._splits[s] = names
        self.meta = dict(doc.get("meta") or {})
        for s, names in self._splits.items():
            for n in names:
                if not is_sequence_dir(self.path / n):
                    raise SequenceError(f"{sp}: split '{s}' names sequence '{n}', which is missing or "
                                        f"incomplete in {self.path}")

    def split_names(self, split: str) -> list[str]:
        """Sequence names of ``split`` ('train', 'val', 'test' or 'all')."""
        if split == "all":
            return [n for s in SPLITS for n in self._splits[s]]
        if split not in SPLITS:
            raise InputError(f"{self.path}: unknown split {split!r}; expected one of {SPLITS} or 'all'")
        return list(self._splits[split])

    def sequences(self, split: str) -> list[SequenceReader]:
        """Readers for the sequences of ``split`` (opened now, so errors show up here)."""
        return [SequenceReader(self.path / n) for n in self.split_names(split)]

    def num_frames(self, split: str) -> int:
        """Total frames of ``split`` (reads the headers only through the readers)."""
        return sum(len(s) for s in self.sequences(split))

    def __repr__(self) -> str:
        n = {s: len(v) for s, v in self._splits.items()}
        return f"Dataset({str(self.path)!r}, {n})"
