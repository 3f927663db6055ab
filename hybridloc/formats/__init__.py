"""File formats at the boundary: the hybridloc sequence format (``sequence``) and robot logs.

Everything is converted here into one canonical layout (NumPy arrays, :class:`~hybridloc.sensors.Scan`,
poses (N, 3)). ``import hybridloc.formats`` does not import torch.
"""

from hybridloc.formats.sequence import (
    Dataset,
    Frame,
    SequenceReader,
    SequenceWriter,
    is_sequence_dir,
    read_sequence,
    write_dataset_split,
    write_sequence,
)

__all__ = [
    "Dataset",
    "Frame",
    "SequenceReader",
    "SequenceWriter",
    "is_sequence_dir",
    "read_sequence",
    "write_dataset_split",
    "write_sequence",
]
