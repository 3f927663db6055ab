"""``hybridloc map build``: occupancy map from a sequence's ground-truth poses (log-odds ray casting);
a sequence with per-frame start angles (version 2) has them folded into the poses
(:func:`hybridloc.formats.sequence.fold_angle_offsets`).

Not a top-level command: :mod:`hybridloc.cli.map` adds it to the ``map`` command through
:func:`register_build` (this module has no ``register``, so ``hybridloc.cli.main`` skips it).
"""

from __future__ import annotations


def register_build(msub) -> None:
    """Add ``build`` to the ``map`` command's sub-subparsers ``msub``."""
    b = msub.add_parser("build", help="build a map_server map from a sequence by log-odds ray casting from gt poses")
    b.add_argument("--sequence", required=True, help="hybridloc sequence with ground truth")
    b.add_argument("--resolution", type=float, default=0.05, help="cell size in metres (default 0.05)")
    b.add_argument("--out", required=True, help="map YAML to write (the image goes beside it)")
    b.add_argument("--image-format", choices=("pgm", "png"), default="pgm",
                   help="image beside the YAML: pgm (default) or png (lossless, far smaller for large sparse maps)")
    b.add_argument("--max-usable-range", type=float, default=30.0,
                   help="longer returns only clear free space (m, default 30)")
    b.add_argument("--every", type=int, default=1, help="use every N-th frame (default 1)")
    b.add_argument("--min-hits", type=int, default=1, help="end points an occupied cell needs (default 1)")
    b.add_argument("--obstacle-thickness", type=float, default=None,
                   help="alpha of PR table 9.2: a return clears free space only up to alpha/2 before its end "
                        "point (m; default 0: up to the end cell)")
    b.set_defaults(func=cmd_build, command="map build")


def cmd_build(args) -> int:
    import numpy as np

    from hybridloc.errors import InputError, SequenceError
    from hybridloc.formats.sequence import fold_angle_offsets, read_sequence
    from hybridloc.mapping import MapBuildParams, build_map

    seq = read_sequence(args.sequence)
    if seq.gt is None:
        raise SequenceError(f"{args.sequence}: sequence has no ground truth poses to build a map from")
    if args.every < 1:
        raise InputError(f"--every must be >= 1, got {args.every}")
    extra = {} if args.obstacle_thickness is None else {"obstacle_thickness_m": args.obstacle_thickness}
    params = MapBuildParams(resolution_m=args.resolution, max_usable_range_m=args.max_usable_range,
                            min_hits=args.min_hits, **extra)
    sl = slice(None, None, args.every)
    poses = np.asarray(seq.gt[sl])
    if seq.angle_min is not None:  # version 2: each scan's own start angle, folded into its pose
        poses = fold_angle_offsets(poses, seq.angle_min[sl], seq.lidar)
    grid = build_map(poses, np.asarray(seq.ranges[sl]), seq.lidar, params, progress=True)
    from pathlib import Path

    grid.save(args.out, f"{Path(args.out).stem}.{args.image_format}")
    info = grid.info()
    print(f"{args.out}: {info['width_cells']} x {info['height_cells']} cells at {info['resolution_m']} m, "
          f"free {info['free_area_m2']:.1f} m2, occupied {info['occupied_area_m2']:.1f} m2, "
          f"from {len(range(len(seq))[sl])} scans")
    return 0
