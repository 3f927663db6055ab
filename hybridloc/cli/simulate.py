"""``hybridloc simulate``: write a simulated dataset (sequences + split.yaml + map + preview PNGs)."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("simulate", help="simulate a dataset (LiDAR, camera, odometry, ground truth) in a world",
                       description="Simulate a serving robot in a world and write a dataset of sequences.")
    p.add_argument("--world", required=True, help="restaurant | office | hotel, or a map_server YAML path")
    p.add_argument("--preset", default="small", help="small (a few hundred frames) or paper (Table 1 sizes)")
    p.add_argument("--seed", type=int, default=0, help="the one seed every random draw derives from")
    p.add_argument("--out", required=True, help="output dataset folder (replaced if it holds a dataset)")
    p.add_argument("--image-size", default=None, metavar="WxH", help="camera image size, e.g. 160x120 "
                   "(default 320x240)")
    p.add_argument("--no-camera", action="store_true", help="a scan-only robot (no images)")
    p.add_argument("--params", default=None, metavar="YAML", help="overrides: mapping with any of lidar, "
                   "lidar_noise, camera, camera_noise, odometry, trajectory, people")
    p.add_argument("--sequences", type=int, default=None, metavar="N", help="only the first N sequences")
    p.add_argument("--no-plots", action="store_true", help="skip trajectories.png and samples.png")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_simulate)


def parse_image_size(s: str) -> tuple[int, int]:
    from hybridloc.errors import ConfigError

    try:
        w, h = (int(v) for v in s.lower().split("x"))
    except ValueError:
        raise ConfigError(f"--image-size: expected WxH such as 320x240, got {s!r}") from None
    if not (8 <= w <= 4096 and 8 <= h <= 4096):
        raise ConfigError(f"--image-size: width and height must be in 8..4096, got {s!r}")
    return w, h


def build_params(args):
    """SimParams from the command line (and --params YAML)."""
    import dataclasses

    from hybridloc.config import load_params, read_yaml
    from hybridloc.errors import ConfigError
    from hybridloc.sensors import CameraSpec, LidarSpec
    from hybridloc.sim.camera import CameraNoiseParams
    from hybridloc.sim.lidar import LidarNoiseParams
    from hybridloc.sim.odometry import OdometryParams
    from hybridloc.sim.people import PeopleParams
    from hybridloc.sim.recorder import SimParams
    from hybridloc.sim.trajectories import TrajectoryParams

    kinds = {"lidar": LidarSpec, "lidar_noise": LidarNoiseParams, "camera": CameraSpec,
             "camera_noise": CameraNoiseParams, "odometry": OdometryParams, "trajectory": TrajectoryParams,
             "people": PeopleParams}
    kw = {}
    if args.params:
        doc = read_yaml(args.params)
        unknown = sorted(set(doc) - set(kinds))
        if unknown:
            raise ConfigError(f"{args.params}: unknown section(s) {unknown}; known: {sorted(kinds)}")
        for k, v in doc.items():
            if not isinstance(v, dict):
                raise ConfigError(f"{args.params}: section '{k}' must be a mapping")
            kw[k] = load_params(kinds[k], v, f"{args.params}: {k}")
    params = SimParams(**kw)
    if args.image_size:
        w, h = parse_image_size(args.image_size)
        params = dataclasses.replace(params, camera=dataclasses.replace(params.camera or CameraSpec(),
                                                                        width_px=w, height_px=h))
    if args.no_camera:
        params = dataclasses.replace(params, camera=None)
    return params


def cmd_simulate(args) -> int:
    from hybridloc.apps.simulate import simulate

    rep = simulate(args.world, args.preset, args.seed, args.out, build_params(args), progress=not args.quiet,
                   only=args.sequences, previews=not args.no_plots)
    print(rep.summary_line())
    for f in rep.previews:
        print(f)
    return 0
