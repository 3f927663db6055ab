"""``hybridloc bench <target>``: run a benchmark of hybridloc/bench/<target>.py and print its figures."""

from __future__ import annotations


def register(sub) -> None:
    from hybridloc.bench import targets

    p = sub.add_parser("bench", help="run a benchmark (mcl, ...) and print its figures")
    bsub = p.add_subparsers(dest="bench_target", metavar="TARGET", required=True)
    for name, mod in targets().items():
        t = bsub.add_parser(name, help=getattr(mod, "HELP", name), description=(mod.__doc__ or "").strip())
        mod.add_arguments(t)
        t.set_defaults(func=mod.run)
