"""The hybridloc sequence format: one recorded run of a robot (scans, images, odometry, ground truth).

On-disk layout (documented in ``docs/sequence_format.md``)::

    SEQ/                      a directory; its name is the sequence name
      sequence.yaml           header, written LAST: format, version, frame count, sensors, map, arrays
      times.npy               (F,)       float64  time stamps (s), non-decreasing
      ranges.npy              (F, B)     float32  LiDAR ranges (m); NaN / inf / out of range = no return
      odom.npy                (F, 3)     float64  cumulative odometry pose (x, y, theta) in the odom frame
      gt.npy                  (F, 3)     float64  ground-truth pose in the map frame   [optional]
      images.npy              (F, H, W, 3) uint8  RGB camera frames                    [optional]
      angle_min.npy           (F,)       float64  angle of beam 0 per frame (rad)      [optional, version 2]

Every array is a plain NumPy ``.npy`` file (format 1.0), so the reader memory-maps it and frames
stream lazily. The header lists each array's file, dtype, shape, byte size and CRC-32, so a
truncated or tampered file is refused. The writer fills a hidden ``.SEQ.*.partial`` directory
and renames it into place only when the ``with`` block exits cleanly
(:func:`hybridloc.io_utils.atomic_dir`); a writer killed by a signal therefore leaves no
directory that reads as a sequence.

A dataset is a folder of sequences plus ``split.yaml`` (``train:``, ``val:``, ``test:`` lists of
sequence names).

Modules: ``header`` (names, version, :class:`Frame`), ``writer`` (:class:`SequenceWriter`,
:func:`write_sequence`), ``reader`` (:class:`SequenceReader`, :func:`read_sequence`), ``dataset``
(:class:`Dataset`, :func:`write_dataset_split`); every public name is re-exported here.
"""

from hybridloc.formats.sequence.dataset import Dataset, write_dataset_split
from hybridloc.formats.sequence.header import (
    FORMAT_NAME,
    FORMAT_VERSION,
    FORMAT_VERSIONS,
    HEADER_NAME,
    SPLIT_NAME,
    SPLITS,
    Frame,
    is_sequence_dir,
    yaml_safe,
)
from hybridloc.formats.sequence.reader import SequenceReader, fold_angle_offsets, read_sequence
from hybridloc.formats.sequence.writer import SequenceWriter, write_sequence

__all__ = [
    "FORMAT_NAME",
    "FORMAT_VERSION",
    "FORMAT_VERSIONS",
    "HEADER_NAME",
    "SPLIT_NAME",
    "SPLITS",
    "Frame",
    "SequenceWriter",
    "SequenceReader",
    "read_sequence",
    "fold_angle_offsets",
    "write_sequence",
    "is_sequence_dir",
    "Dataset",
    "write_dataset_split",
    "yaml_safe",
]
