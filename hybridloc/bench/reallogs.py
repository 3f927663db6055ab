"""Real-log benchmark: hybridloc ``mcl`` and ``amcl`` and nav2's AMCL side by side on the public logs.

Run (from the repository root; Intel at full rate and keyframed takes a few minutes on 2 cores)::

    nice -n 10 .venv/bin/hybridloc bench reallogs [--logs intel aces fr079 fr-clinic] [--particles 2000]
        [--quick] [--out reports/reallogs] [--sequences NAME=SEQ ...] [--maps NAME=YAML ...]
        [--relations NAME=REL ...]

For every log of :data:`LOGS` whose ground truth and map are there (else one line says what is missing
and how to make it), at full rate and keyframed (:func:`keyframes`), from the first ground-truth pose
(σ :data:`START_STD`), one row per method: ``odometry`` (raw odometry dead-reckoned from there, a
reference); ``mcl`` (:class:`~hybridloc.mcl.MonteCarloLocalizer`, the shipped ``configs/mcl/default.yaml``,
no per-log parameter, built by :func:`hybridloc.eval.methods.make_method`); ``amcl`` (the same MCL with
KLD sampling up to ``--particles`` and augmented injection); ``nav2`` (nav2's AMCL itself with nav2's
defaults and min = max = ``--particles``, :mod:`hybridloc.bench.nav2_amcl`, optional ``amcl`` bindings).

Columns: Kümmerle relation error (mean translational m / rotational deg; the relations both of whose
stamps are among the run's scans, nearest stamp within the log's tolerance, are counted), position error
against the dense ground truth at every scan of the run (median / p95 / max, share > 0.5 m), filter
steps, and the time in the filter's update calls (one per scan, timed alike for every method, the first
scan left out) per scan and per filter step.
"""

from __future__ import annotations

import dataclasses
import json
import platform
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybridloc.bench.reallogs_run import METHODS, RATES, PreparedLog, benchmark_log
from hybridloc.errors import HybridlocError
from hybridloc.eval.tracking import KEYFRAME_A_RAD, KEYFRAME_D_M, START_STD, keyframes, trajectory_metrics
from hybridloc.resources import real_data_path, resource_path

HELP = "hybridloc mcl / amcl and nav2 AMCL side by side on the real logs (full rate and keyframed)"

__all__ = ["LogEntry", "LOGS", "CACHE_VERSION", "build_intel_sequence", "prepare_log", "quality_lines", "format_table",
           "method_params", "machine_line",
           # re-exported from hybridloc.bench.reallogs_run and hybridloc.eval.tracking
           "KEYFRAME_D_M", "KEYFRAME_A_RAD", "START_STD", "METHODS", "RATES", "PreparedLog", "keyframes",
           "trajectory_metrics", "benchmark_log"]

CACHE_VERSION = 1


@dataclass(frozen=True)
class LogEntry:
    """One real log: where its ground-truth sequence and map come from.

    Attributes:
        name: the log's name (``--logs``; also the sequence's folder name in the cache).
        map_name: map YAML in the shipped ``maps/`` folder.
        relations: the Kümmerle ``.relations`` file, relative to the real-data folder.
        bag: the raw bag, relative to the real-data folder (named in the skip line).
        tolerance_s: relation stamps are matched to the nearest scan within this (s).
        build: ``build(out_dir, progress)`` writes the ground-truth sequence at ``out_dir``; None: the
            sequence is prepared by ``hybridloc groundtruth`` (see :func:`prepare_log`).
    """

    name: str
    map_name: str
    relations: str
    bag: str
    tolerance_s: float = 0.002
    build: object = None


def build_intel_sequence(out_dir, progress: bool = False) -> None:
    """The Intel raw bag joined with its corrected log (dense ground truth for all 13,631 scans), written
    as a sequence at ``out_dir`` with the key-frame hold-out error in its header (``meta.gt_holdout``)."""
    from hybridloc.datasets import build_intel, intel_frames, keyframe_holdout_error
    from hybridloc.formats.convert import write_frames

    rl = build_intel(real_data_path("intel/intel.sort.bag"), real_data_path("intel/intel.gfs.log"), progress=progress)
    frames = intel_frames(rl)
    hold = keyframe_holdout_error(rl.key_idx, rl.key_poses, rl.odom, rl.stamps)
    frames.meta = dict(frames.meta, gt_holdout=dict(hold, what="every 2nd corrected key frame held out"),
                       reallogs_cache=CACHE_VERSION)
    write_frames(out_dir, frames, resource_path("maps", "intel.yaml"), progress)


LOGS = {e.name: e for e in (
    LogEntry("intel", "intel.yaml", "intel/intel.relations", "intel/intel.sort.bag", 0.001, build_intel_sequence),
    LogEntry("aces", "aces.yaml", "aces/aces.relations", "aces/aces.sort.bag"),
    LogEntry("fr079", "fr079.yaml", "fr079/fr079.relations", "fr079/fr079.sort.bag"),
    LogEntry("fr-clinic", "fr-clinic.yaml", "fr-clinic/fr-clinic.relations", "fr-clinic/fr-clinic.sort.bag"),
)}


def prepare_log(entry: LogEntry, cache_dir, sequence=None, map_yaml=None, progress: bool = True, relations=None):
    """A :class:`PreparedLog`, or a string saying why the log is skipped.

    The sequence is ``sequence`` if given, else ``cache_dir/<name>`` (built there by ``entry.build`` when
    missing or from an older cache version); the map is ``map_yaml`` or ``maps/<entry.map_name>``; the
    relations ``relations`` or ``entry.relations`` in the real-data folder.
    """
    from hybridloc.formats.relations import read_relations
    from hybridloc.formats.sequence import read_sequence
    from hybridloc.grid import load_map

    rel_path = Path(relations) if relations else real_data_path(entry.relations, must_exist=False)
    seq_path = Path(sequence) if sequence else Path(cache_dir) / entry.name
    bag = real_data_path(entry.bag, must_exist=False)
    if sequence is None and entry.build is not None and _cache_version(seq_path) != CACHE_VERSION:
        if not bag.exists():
            return f"raw log {bag} not found"
        shutil.rmtree(seq_path, ignore_errors=True)
        entry.build(seq_path, progress)
    if not (seq_path / "sequence.yaml").is_file():
        return (f"no ground-truth sequence at {seq_path}; make it with: hybridloc groundtruth --log {bag} "
                f"--relations {rel_path} --out {seq_path} (or pass --sequences {entry.name}=SEQ)")
    mp = Path(map_yaml) if map_yaml else resource_path("maps", entry.map_name, must_exist=False)
    if not mp.is_file():
        return f"no map {mp} (hybridloc map build --sequence {seq_path} --out {mp}, or pass --maps {entry.name}=YAML)"
    if not rel_path.is_file():
        return f"no relations file {rel_path}"
    seq = read_sequence(seq_path)
    if seq.gt is None:
        return f"sequence {seq_path} has no ground truth"
    return PreparedLog(entry.name, seq, load_map(mp), read_relations(rel_path), entry.tolerance_s, mp)


def _cache_version(seq_path: Path):
    from hybridloc.formats.sequence import read_sequence

    try:
        return read_sequence(seq_path).meta.get("reallogs_cache")
    except HybridlocError:
        return None


def quality_lines(prep: PreparedLog) -> list[str]:
    """The ground truth's own figures: its relation error (in-sample) and any held-out figure in the header."""
    from hybridloc.formats.relations import relation_error

    s = prep.seq
    r = relation_error(s.times, s.gt, prep.relations, tolerance_s=prep.tolerance_s)
    out = [f"{prep.name}: {s.num_frames} scans, map {prep.map_path.name}; ground truth: {s.meta.get('gt', 'given')}",
           f"  ground truth on the relations (in-sample): {r}"]
    held = {k: v for k, v in s.meta.items() if "holdout" in k or "held" in k}
    for k, v in held.items():
        items = v.items() if isinstance(v, dict) else [("", v)]
        out.append(f"  ground truth {k}: " + ", ".join(f"{a} {b:.4g}" if isinstance(b, float) else f"{a} {b}"
                                                      for a, b in items))
    if not held:
        out.append("  ground truth held-out error: not in the sequence header")
    return out


COLUMNS = [("log", "log", "{}"), ("rate", "rate", "{}"), ("method", "method", "{}"), ("particles", "particles", "{}"),
           ("rel_n", "relations", "{}"), ("rel_trans_m", "rel. trans (m)", "{:.4f}"),
           ("rel_rot_deg", "rel. rot (deg)", "{:.3f}"), ("pos_median_m", "pos median (m)", "{:.3f}"),
           ("pos_p95_m", "pos p95 (m)", "{:.3f}"), ("pos_max_m", "pos max (m)", "{:.3f}"),
           ("share_over_0p5", "> 0.5 m", "{:.1%}"), ("scans", "scans", "{}"), ("steps", "filter steps", "{}"),
           ("ms_per_scan", "ms / scan", "{:.2f}"), ("ms_per_step", "ms / step", "{:.2f}")]


def format_table(rows: list[dict]) -> str:
    """The rows as one markdown table (a missing value prints as '–')."""
    def cell(r, key, f):
        v = r.get(key)
        return "–" if v is None or (isinstance(v, float) and not np.isfinite(v)) else f.format(v)

    lines = ["| " + " | ".join(h for _, h, _ in COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    lines += ["| " + " | ".join(cell(r, k, f) for k, _, f in COLUMNS) + " |" for r in rows]
    return "\n".join(lines)


def _pairs(items, what: str) -> dict:
    out = {}
    for it in items or ():
        name, sep, path = it.partition("=")
        if not sep or not name or not path:
            raise HybridlocError(f"--{what}: expected NAME=PATH, got {it!r}")
        out[name] = path
    return out


def add_arguments(ap) -> None:
    ap.add_argument("--logs", nargs="+", default=list(LOGS), help=f"logs to run (default: {' '.join(LOGS)})")
    ap.add_argument("--sequences", nargs="+", metavar="NAME=SEQ", help="ground-truth sequence of a log")
    ap.add_argument("--maps", nargs="+", metavar="NAME=YAML", help="map of a log")
    ap.add_argument("--relations", nargs="+", metavar="NAME=REL", help="relations file of a log")
    ap.add_argument("--config", help="config YAML with an mcl: section (default: the shipped configs/mcl/default.yaml)")
    ap.add_argument("--particles", type=int, default=2000, help="particles of every method (default 2000)")
    ap.add_argument("--methods", nargs="+", choices=METHODS, default=list(METHODS))
    ap.add_argument("--rates", nargs="+", choices=RATES, default=list(RATES))
    ap.add_argument("--nav2-kld", action="store_true",
                    help="nav2 with its default min_particles 500 (KLD) instead of min = max = --particles")
    ap.add_argument("--quick", action="store_true", help="only the first 300 scans of each log (smoke test)")
    ap.add_argument("--limit", type=int, help="only the first N scans of each log")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--cache", default="reports/reallogs/cache", help="prepared sequences (default %(default)s)")
    ap.add_argument("--out", help="write the table here (reallogs.md, reallogs.json) and every estimate as TUM")
    ap.add_argument("--no-progress", action="store_true")


def method_params(config, particles: int):
    """(config, mcl MCLParams, amcl MCLParams) of the hybridloc rows, both at `particles` (amcl: KLD at most that)."""
    from hybridloc.schema import load_config

    cfg = load_config(config or resource_path("configs", "mcl/default.yaml"))
    mcl = dataclasses.replace(cfg.mcl, n_particles=particles)
    am = cfg.amcl_params()
    kld = dataclasses.replace(am.kld, max_particles=particles, min_particles=min(am.kld.min_particles, particles))
    return cfg, mcl, dataclasses.replace(am, n_particles=particles, kld=kld)


def machine_line() -> str:
    """Where and with what the run happened (CPU, cores, numba threads, the amcl bindings' version)."""
    import os
    from importlib import metadata

    import numba

    try:
        amcl_v = metadata.version("amcl")
    except metadata.PackageNotFoundError:
        amcl_v = "not installed"
    return (f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, numba threads "
            f"{numba.get_num_threads()}; python {platform.python_version()}; amcl bindings {amcl_v}")


def run(a) -> int:
    seqs, maps, rels = _pairs(a.sequences, "sequences"), _pairs(a.maps, "maps"), _pairs(a.relations, "relations")
    logs = dict(LOGS)  # a log outside the registry: --logs NAME with --sequences/--maps/--relations NAME=...
    for name in set(a.logs) - set(LOGS):
        if not (name in seqs and name in maps and name in rels):
            raise HybridlocError(f"--logs: {name!r} is not in the registry ({', '.join(LOGS)}); give its "
                                 f"--sequences, --maps and --relations {name}=PATH")
        logs[name] = LogEntry(name, maps[name], rels[name], "")
    limit = 300 if a.quick and a.limit is None else a.limit
    cfg, mcl, amcl_p = method_params(a.config, a.particles)
    print(f"real-log benchmark: {a.particles} particles; mcl/amcl config {cfg.source}; nav2 defaults "
          f"({'KLD from 500' if a.nav2_kld else 'min = max particles'}); known start σ {START_STD}; seed {a.seed}"
          + (f"; first {limit} scans" if limit else ""))
    print(machine_line())
    rows, skipped, trajs = [], {}, {} if a.out else None
    for name in a.logs:
        prep = prepare_log(logs[name], a.cache, seqs.get(name), maps.get(name), not a.no_progress, rels.get(name))
        if isinstance(prep, str):
            skipped[name] = prep
            print(f"{name}: skipped: {prep}")
            continue
        for line in quality_lines(prep):
            print(line)
        t0 = time.perf_counter()
        got = benchmark_log(prep, mcl, amcl_p, a.particles, a.methods, a.rates, limit, a.seed, not a.no_progress,
                            a.nav2_kld, trajectories=trajs)
        print(f"  {name}: {time.perf_counter() - t0:.0f} s")
        rows += got
    table = format_table(rows)
    print(table)
    if a.out:
        out = Path(a.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "reallogs.md").write_text(table + "\n")
        meta = {"particles": a.particles, "config": str(cfg.source), "seed": a.seed, "limit": limit,
                "nav2_kld": a.nav2_kld, "machine": machine_line(), "skipped": skipped}
        (out / "reallogs.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=1, default=float))
        from hybridloc.formats.tum import write_tum

        for key, (t, est) in trajs.items():
            write_tum(out / f"{key}.tum", t, est)
        print(f"wrote {out / 'reallogs.md'}, {out / 'reallogs.json'} and the estimates as TUM ({len(trajs)} files)")
    return 0
