"""``hybridloc split``: cut a sequence in time into a train / val / test dataset folder (thin over
:func:`hybridloc.datasets.splits.split_sequence`)."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("split", help="cut a sequence in time into a train / val / test dataset",
                       description="Cut SEQ into consecutive blocks (default: the first 60 %% train, 15 %% val, "
                                   "the last 25 %% test) written as <name>_train/_val/_test with split.yaml: fit "
                                   "on one part of a log, score on another.")
    p.add_argument("--sequence", required=True, help="sequence folder")
    p.add_argument("--out", required=True, help="dataset folder to write")
    p.add_argument("--fractions", type=float, nargs=3, default=(0.6, 0.15, 0.25), metavar=("TRAIN", "VAL", "TEST"))
    p.add_argument("--map", default=None, help="map YAML to name in the headers (default: the sequence's)")
    p.add_argument("--name", default=None, help="prefix of the sequence names (default: the sequence's name)")
    p.set_defaults(func=cmd_split)


def cmd_split(args) -> int:
    from hybridloc.datasets.splits import split_sequence

    ds = split_sequence(args.sequence, args.out, tuple(args.fractions), map_yaml=args.map, name=args.name)
    for split in ("train", "val", "test"):
        for s in ds.sequences(split):
            print(f"{split:5s} {s.name}: {len(s)} frames")
    print(f"dataset: {args.out}")
    return 0
