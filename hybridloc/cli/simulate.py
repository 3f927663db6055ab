"""``hybridloc simulate``: write a simulated dataset (sequences + split.yaml + map + preview PNGs)."""

from __future__ import annotations

from pathlib import Path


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
    import time

    from hybridloc.errors import ConfigError
    from hybridloc.sim.recorder import PRESETS, simulate_dataset

    if args.preset not in PRESETS:
        raise ConfigError(f"--preset: unknown preset {args.preset!r}; choose one of {sorted(PRESETS)}")
    if args.sequences is not None and args.sequences < 1:
        raise ConfigError(f"--sequences: must be >= 1, got {args.sequences}")
    params = build_params(args)
    t0 = time.perf_counter()
    out, plans, world = simulate_dataset(args.world, args.preset, args.seed, args.out, params,
                                         progress=not args.quiet, only=args.sequences)
    dt = time.perf_counter() - t0
    n = sum(p.n_frames for p in plans)
    counts = {s: sum(p.n_frames for p in plans if p.split == s) for s in ("train", "val", "test")}
    print(f"{out}: {len(plans)} sequences, {n} frames (train {counts['train']}, val {counts['val']}, "
          f"test {counts['test']}) in {dt:.1f} s ({n / max(dt, 1e-9):.1f} frames/s)")
    if not args.no_plots:
        for f in write_previews(out):
            print(f)
    return 0


def write_previews(out) -> list[Path]:
    """trajectories.png (map + all ground-truth trajectories) and samples.png (frames with scans)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from hybridloc.eval.plots_sim import plot_sample_frame, plot_trajectories
    from hybridloc.formats.sequence import Dataset
    from hybridloc.geometry import transform_points
    from hybridloc.grid import load_map
    from hybridloc.io_utils import atomic_path

    ds = Dataset(out)
    seqs = ds.sequences("all")
    grid = load_map(seqs[0].map_path)
    split_of = {n: s for s in ("train", "val", "test") for n in ds.split_names(s)}
    colors = {"train": "tab:blue", "val": "tab:orange", "test": "tab:green"}
    w, h = grid.size_m
    fig, ax = plt.subplots(figsize=(min(16, max(6, w / 3)), min(12, max(4, h / 3)) + 0.6))
    plot_trajectories(ax, grid, [np.asarray(s.gt) for s in seqs], [split_of[s.name] for s in seqs],
                      [colors[split_of[s.name]] for s in seqs], linewidth=0.8)
    handles = [plt.Line2D([], [], color=c, label=k) for k, c in colors.items()]
    ax.legend(handles=handles, loc="upper right", fontsize=8)
    ax.set_title(f"{out.name}: {len(seqs)} sequences (start: gold circle, end: triangle)")
    files = []
    p = Path(out) / "trajectories.png"
    with atomic_path(p, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, bbox_inches="tight", format="png")
    plt.close(fig)
    files.append(p)
    k = min(6, len(seqs))
    picks = [seqs[int(i)] for i in np.linspace(0, len(seqs) - 1, k).round()]
    fig, axs = plt.subplots(2, k, figsize=(2.6 * k, 4.6), squeeze=False)
    for j, s in enumerate(picks):
        fr = s[len(s) // 2]
        ok = fr.scan.valid
        ang = fr.scan.angles[ok]
        r = fr.scan.ranges[ok].astype(float)
        pts = transform_points(np.asarray(s.lidar.mount_pose), np.stack([r * np.cos(ang), r * np.sin(ang)], -1))
        plot_sample_frame(axs[0, j], axs[1, j], fr.image, pts, f"{s.name} #{fr.index}", s.lidar.range_max_m)
    p = Path(out) / "samples.png"
    with atomic_path(p, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, bbox_inches="tight", format="png")
    plt.close(fig)
    files.append(p)
    return files
