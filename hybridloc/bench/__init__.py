"""Every benchmark of the project, run as ``hybridloc bench <target>`` (the one benchmarks home).

Targets: ``globalloc`` (global localization on a tiled building map), ``grid``, ``mcl`` (with the C++
reference kernel ``lf_ref.cpp`` vendored beside it), ``mcl_accuracy``, ``reallogs`` (the real logs,
hybridloc beside nav2's AMCL), ``search`` (the global scan search on one sequence), ``sim``, ``net``, ``hybrid``,
``soak``; :mod:`~hybridloc.bench.room` is the
reliability room the soak drives through (also used by the reliability tests),
:mod:`~hybridloc.bench.nav2_amcl` the adapter of nav2's AMCL bindings (optional extra ``nav2``) and
:mod:`~hybridloc.bench.reallogs_run` the runs of ``reallogs``.

Each target is a module ``hybridloc/bench/<target>.py`` that defines

* ``HELP``: one line for ``hybridloc bench --help``;
* ``add_arguments(parser)``: its options on an argparse parser;
* ``run(args) -> int``: runs the benchmark, prints its figures, returns an exit code.

:func:`targets` discovers them (modules without ``run`` are helpers), so adding a target is adding a module.
"""

from __future__ import annotations

import importlib
import pkgutil

__all__ = ["targets"]


def targets() -> dict:
    """{name: module} of every benchmark target in this package (modules with ``run``)."""
    import hybridloc.bench as pkg

    out = {}
    for m in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda m: m.name):
        if m.name.startswith("_"):
            continue
        mod = importlib.import_module(f"hybridloc.bench.{m.name}")
        if hasattr(mod, "run") and hasattr(mod, "add_arguments"):
            out[m.name] = mod
    return out
