"""``hybridloc import``: a CARMEN log or ROS bag -> hybridloc sequence.

Thin over :func:`hybridloc.formats.convert.import_log`; a bag with ``--corrected-log`` goes through
the dataset builder :func:`hybridloc.datasets.import_intel` instead (dense ground truth).
"""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("import", help="convert a CARMEN log or ROS 1/2 bag into a hybridloc sequence")
    p.add_argument("--log", required=True, help="CARMEN .log file, ROS 1 .bag or ROS 2 bag folder")
    p.add_argument("--out", required=True, help="sequence directory to write")
    p.add_argument("--corrected-log", help="corrected CARMEN log (e.g. intel.gfs.log) joined with a bag: "
                   "its poses become ground truth (dense, along raw odometry)")
    p.add_argument("--keyframes-only", action="store_true",
                   help="with --corrected-log: keep only the scans matched to corrected scans")
    p.add_argument("--corrected", action="store_true",
                   help="CARMEN log: the laser pose of each line is the corrected pose (ground truth)")
    p.add_argument("--laser", default="FLASER", help="CARMEN laser message to read (FLASER, RLASER, ROBOTLASER1)")
    p.add_argument("--no-strict", action="store_true", help="CARMEN log: skip malformed lines with a warning")
    p.add_argument("--map", help="map_server YAML this sequence belongs to (stored in the header)")
    p.add_argument("--scan-topic")
    p.add_argument("--odom-topic")
    p.add_argument("--image-topic")
    p.add_argument("--camera-hfov-deg", type=float, help="horizontal field of view of the bag's camera")
    p.add_argument("--angle-increment-deg", type=float,
                   help="override the beam step recorded in the sequence (deg)")
    p.set_defaults(func=cmd_import)


def cmd_import(args) -> int:
    import math

    from hybridloc.formats.convert import existing_log, import_log, is_bag

    angle_increment_rad = None if args.angle_increment_deg is None else math.radians(args.angle_increment_deg)
    if args.corrected_log is not None and is_bag(existing_log(args.log)):
        from hybridloc.datasets import import_intel

        seq = import_intel(args.log, args.corrected_log, args.out, keyframes_only=args.keyframes_only,
                           map_yaml=args.map, angle_increment_rad=angle_increment_rad, progress=True)
    else:
        seq = import_log(
            args.log, args.out, map_yaml=args.map, laser_kind=args.laser, corrected=args.corrected,
            strict=not args.no_strict, scan_topic=args.scan_topic, odom_topic=args.odom_topic,
            image_topic=args.image_topic,
            camera_hfov_rad=None if args.camera_hfov_deg is None else math.radians(args.camera_hfov_deg),
            angle_increment_rad=angle_increment_rad, progress=True,
        )
    print(f"{seq.path}: {len(seq)} frames, {seq.lidar.num_beams} beams, "
          f"gt: {'yes' if seq.gt is not None else 'no'}, images: {'yes' if seq.images is not None else 'no'}, "
          f"{float(seq.times[-1] - seq.times[0]):.1f} s")
    return 0
