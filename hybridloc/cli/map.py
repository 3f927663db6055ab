"""``hybridloc map info|show|build``: inspect and render map_server maps (``build``: :mod:`.map_build`)."""

from __future__ import annotations

import json

from hybridloc.cli import map_build


def register(sub) -> None:
    p = sub.add_parser("map", help="inspect, render and build occupancy maps")
    msub = p.add_subparsers(dest="map_command", metavar="MAP_COMMAND", required=True)
    i = msub.add_parser("info", help="size, resolution, origin and free/occupied/unknown area of a map")
    i.add_argument("map", help="map_server YAML file")
    i.add_argument("--json", action="store_true", help="print JSON instead of text")
    i.set_defaults(func=cmd_info)
    s = msub.add_parser("show", help="render a map to a PNG")
    s.add_argument("map", help="map_server YAML file")
    s.add_argument("--out", required=True, help="output PNG")
    s.add_argument("--distance", action="store_true", help="overlay the distance-to-obstacle field")
    s.set_defaults(func=cmd_show)
    map_build.register_build(msub)


def cmd_info(args) -> int:
    from hybridloc.grid import load_map

    info = load_map(args.map).info()
    if args.json:
        print(json.dumps(info, indent=2))
        return 0
    print(f"map:        {info['source']}")
    print(f"size:       {info['width_cells']} x {info['height_cells']} cells, "
          f"{info['width_m']:.2f} x {info['height_m']:.2f} m")
    print(f"resolution: {info['resolution_m']:.4f} m/cell")
    o = info["origin"]
    print(f"origin:     x={o[0]:.3f} m, y={o[1]:.3f} m, yaw={o[2]:.3f} rad")
    print(f"mode:       {info['mode']}")
    print(f"free:       {info['free_area_m2']:.2f} m2")
    print(f"occupied:   {info['occupied_area_m2']:.2f} m2")
    print(f"unknown:    {info['unknown_area_m2']:.2f} m2")
    return 0


def cmd_show(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hybridloc.eval.plots import plot_map
    from hybridloc.grid import load_map
    from hybridloc.io_utils import atomic_path

    grid = load_map(args.map)
    w, h = grid.size_m
    fig, ax = plt.subplots(figsize=(min(12, max(4, w / 4)), min(12, max(4, h / 4))))
    plot_map(ax, grid, distance=args.distance)
    ax.set_title(str(args.map))
    with atomic_path(args.out, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=120, bbox_inches="tight", format="png")
    plt.close(fig)
    print(args.out)
    return 0
