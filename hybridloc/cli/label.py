"""``hybridloc label``: self-label a robot's own log by MCL (pseudo ground truth for fine-tuning).

Thin over :func:`hybridloc.datasets.label.label_sequence` (criteria and file layout in its module
docstring); prints the frames kept, their share and, where the source has ground truth, the label error.
"""

from __future__ import annotations

_DESCRIPTION = (
    "Run MCL over a frame range of a sequence from a KNOWN start and write the confidently tracked frames as a "
    "dataset folder (<name>_train, <name>_val, split.yaml, label.json) whose gt is the MCL estimate, for "
    "fine-tuning a network without external ground truth. A frame is kept when a filter step ran on it, at "
    "least --settle steps after the start, with status 'tracking', position spread <= --max-std-m, heading "
    "spread <= --max-std-deg, scan fit >= the lost detector's fit level and cluster weight >= "
    "--min-cluster-weight, no 'lost' verdict since the start (unless --keep-after-lost), and only if every step "
    "of the settle window fits (unless --no-clean-start). --start-from-gt uses the ground truth of the first "
    "selected frame as the start and nothing else (optional: --start x,y,theta needs none); a cold start "
    "(global localization or the network) "
    "is not supported. Where the source has ground truth, label.json scores the labels against it (scoring only)."
)


def register(sub) -> None:
    p = sub.add_parser("label", help="self-label a log by MCL from a known start (pseudo ground truth dataset)",
                       description=_DESCRIPTION)
    p.add_argument("--sequence", required=True, help="source sequence folder")
    p.add_argument("--map", help="map YAML (default: the sequence's own map)")
    p.add_argument("--out", required=True, help="dataset folder to write (replaced only if an earlier label output)")
    p.add_argument("--frames", default=None, metavar="A:B",
                   help="frames [A, B): with a decimal point a fraction in [0, 1] (0:0.6 = the first 60 %%), "
                        "digits only a frame index (100:900); default all")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--start", metavar="X,Y,THETA", help="known start pose in the map frame (m, m, rad)")
    g.add_argument("--start-from-gt", action="store_true",
                   help="start at the ground truth of the first selected frame (the only use of ground truth)")
    p.add_argument("--config", help="config file with an mcl: section (default: configs/mcl/default.yaml)")
    p.add_argument("--val-share", type=float, default=0.15, help="last share of the kept frames for val (0.15)")
    p.add_argument("--seed", type=int, default=0, help="seed of the filter (same seed, same labels)")
    p.add_argument("--every", type=int, default=1, metavar="N", help="write every N-th confident frame (1)")
    p.add_argument("--max-std-m", type=float, default=0.15, help="largest position spread (m, default 0.15)")
    p.add_argument("--max-std-deg", type=float, default=5.0, help="largest heading spread (deg, default 5)")
    p.add_argument("--min-cluster-weight", type=float, default=0.9, help="smallest heaviest-cluster weight (0.9)")
    p.add_argument("--settle", type=int, default=20, metavar="N", help="filter steps after the start before a "
                                                                     "frame counts (20)")
    p.add_argument("--keep-after-lost", action="store_true",
                   help="also label frames after a 'lost' verdict (default: a track once lost is not trusted again)")
    p.add_argument("--no-clean-start", action="store_true",
                   help="do not require every filter step of the settle window to fit the map")
    p.add_argument("--name", help="prefix of the written sequences (default: the source sequence's name)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_label)


def cmd_label(args) -> int:
    from hybridloc.datasets.label import LabelCriteria, label_sequence, parse_frames, parse_start
    from hybridloc.resources import resource_path
    from hybridloc.schema import load_config

    cfg = load_config(args.config or resource_path("configs", "mcl/default.yaml"))
    crit = LabelCriteria(max_std_m=args.max_std_m, max_std_deg=args.max_std_deg,
                         min_cluster_weight=args.min_cluster_weight, settle_steps=args.settle,
                         stop_at_lost=not args.keep_after_lost, clean_start=not args.no_clean_start)
    r = label_sequence(args.sequence, args.map, args.out, frames=parse_frames(args.frames),
                       start=None if args.start is None else parse_start(args.start),
                       start_from_gt=args.start_from_gt, params=cfg.mcl, criteria=crit, val_share=args.val_share,
                       seed=args.seed, progress=not args.quiet, every=args.every, name=args.name)
    print(f"labelled frames {r['frames'][0]}..{r['frames'][1]} of {r['source']}: kept {r['frames_kept']} of "
          f"{r['frames_selected']} ({100 * r['share_kept']:.1f} %; {r['filter_steps']} filter steps, "
          f"{r['frames_confident']} confident) -> train {r['train_frames']}, val {r['val_frames']}")
    e = r["label_error"]
    if e is not None:
        print(f"  label error vs the source's ground truth (scoring only): median {e['position_median_m']:.3f} m, "
              f"p95 {e['position_p95_m']:.3f} m, max {e['position_max_m']:.3f} m, heading median "
              f"{e['heading_median_deg']:.2f} deg")
    print(f"  {r['run_time_s']:.1f} s; dataset: {args.out} (report {args.out}/label.json)")
    return 0
