"""``hybridloc`` entry point: discovers the command modules and turns HybridlocError into one line."""

from __future__ import annotations

import argparse
import importlib
import logging
import pkgutil
import sys

import hybridloc
from hybridloc.errors import HybridlocError

_ORDER = ["replay", "simulate", "train", "label", "evaluate", "kidnap", "calibrate", "groundtruth", "map", "import",
          "split", "relations", "bench", "export"]


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="hybridloc",
        description="Monte Carlo localization joined with an uncertainty-aware image+LiDAR pose network.",
    )
    p.add_argument("--version", action="version", version=f"hybridloc {hybridloc.__version__}")
    p.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    import hybridloc.cli as pkg

    names = [m.name for m in pkgutil.iter_modules(pkg.__path__) if m.name not in ("main", "common")]
    names.sort(key=lambda n: (_ORDER.index(n.rstrip("_")) if n.rstrip("_") in _ORDER else 99, n))
    for name in names:
        mod = importlib.import_module(f"hybridloc.cli.{name}")
        if hasattr(mod, "register"):
            mod.register(sub)
    return p


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=[logging.WARNING, logging.INFO, logging.DEBUG][min(args.verbose, 2)],
        format="%(levelname)s %(name)s: %(message)s",
    )
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        rc = args.func(args)
    except HybridlocError as e:
        print(f"hybridloc {args.command}: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"hybridloc {args.command}: interrupted", file=sys.stderr)
        return 130
    return int(rc or 0)


if __name__ == "__main__":
    sys.exit(main())
