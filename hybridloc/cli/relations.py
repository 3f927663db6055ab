"""``hybridloc relations``: Kümmerle relation error of a trajectory (TUM file or sequence field)."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("relations", help="Kümmerle relation error (translational m, rotational deg) of a trajectory")
    p.add_argument("--trajectory", required=True,
                   help="TUM trajectory file (t x y z qx qy qz qw), or a hybridloc sequence directory")
    p.add_argument("--field", choices=("gt", "odom"), default="gt",
                   help="with a sequence: which poses to score (default gt)")
    p.add_argument("--relations", required=True, help="relations file (t1 t2 dx dy dz roll pitch yaw)")
    p.add_argument("--tolerance-ms", type=float, default=1.0,
                   help="largest stamp difference accepted when looking up poses (default 1 ms)")
    p.add_argument("--mode", choices=("nearest", "interpolate"), default="nearest")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_relations)


def cmd_relations(args) -> int:
    import json
    from pathlib import Path

    import numpy as np

    from hybridloc.errors import InputError
    from hybridloc.formats.relations import read_relations, relation_error

    t, poses = _load_trajectory(Path(args.trajectory), args.field)
    o = np.argsort(t, kind="stable")
    rel = read_relations(args.relations)
    res = relation_error(t[o], poses[o], rel, tolerance_s=args.tolerance_ms * 1e-3, mode=args.mode)
    if res.n == 0:
        raise InputError(f"{args.trajectory}: no relation of {args.relations} has both stamps within "
                         f"{args.tolerance_ms} ms of the trajectory")
    if args.json:
        print(json.dumps(res.summary(), indent=2))
    else:
        print(str(res))
    return 0


def _load_trajectory(path, field: str):
    import numpy as np

    from hybridloc.errors import InputError

    if path.is_dir():
        from hybridloc.formats.sequence import read_sequence

        seq = read_sequence(path)
        poses = seq.gt if field == "gt" else seq.odom
        if poses is None:
            raise InputError(f"{path}: sequence has no ground truth (use --field odom)")
        return np.array(seq.times), np.array(poses)
    from hybridloc.formats.tum import read_tum

    return read_tum(path)
