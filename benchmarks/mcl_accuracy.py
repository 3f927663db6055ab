"""MCL accuracy on simulated sequences (issue 5 acceptance): tracking and global localization.

Run:
  hybridloc simulate --world restaurant --preset small --out /tmp/mcl_sim_restaurant
  hybridloc simulate --world office --preset small --out /tmp/mcl_sim_office
  python benchmarks/mcl_accuracy.py --restaurant /tmp/mcl_sim_restaurant --office /tmp/mcl_sim_office

Tracking: every sequence of each dataset from its true start pose with raw odometry and scans,
configs/mcl/default.yaml; goal mean position error <= 5 cm and mean heading error <= 1 deg.
Global localization: 50 seeded trials from a uniform start in the restaurant, configs/mcl/global.yaml;
goal >= 90 % within 0.25 m / 0.25 rad; prints the time to converge.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _all_sequences(path):
    from hybridloc.formats.sequence import Dataset

    d = Dataset(path)
    return [s for split in ("train", "val", "test") for s in d.sequences(split)]


def main(argv=None) -> int:
    from hybridloc.bench.mcl import global_localization_trials, tracking_accuracy
    from hybridloc.config import load_params
    from hybridloc.mcl import MCLParams

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--restaurant", default="/tmp/mcl_sim_restaurant")
    p.add_argument("--office", default="/tmp/mcl_sim_office")
    p.add_argument("--trials", type=int, default=50)
    p.add_argument("--tracking-config", default=str(ROOT / "configs/mcl/default.yaml"))
    p.add_argument("--global-config", default=str(ROOT / "configs/mcl/global.yaml"))
    p.add_argument("--json", help="also write the figures to this JSON file")
    a = p.parse_args(argv)
    out = {}
    track = load_params(MCLParams, a.tracking_config)
    for name, path in (("restaurant", a.restaurant), ("office", a.office)):
        if not Path(path).is_dir():
            print(f"{name}: no dataset at {path} (run hybridloc simulate first)")
            continue
        r = tracking_accuracy(_all_sequences(path), track)
        out[f"tracking_{name}"] = r
        ok = r["mean_pos_m"] <= 0.05 and r["mean_head_deg"] <= 1.0
        print(f"tracking {name}: {r['frames']} frames, mean position error {r['mean_pos_m'] * 100:.2f} cm "
              f"(RMSE {r['rmse_pos_m'] * 100:.2f}, max {r['max_pos_m'] * 100:.2f}), mean heading error "
              f"{r['mean_head_deg']:.3f} deg  [goal 5 cm / 1 deg: {'met' if ok else 'NOT met'}]")
    if Path(a.restaurant).is_dir() and a.trials > 0:
        g = global_localization_trials(_all_sequences(a.restaurant), load_params(MCLParams, a.global_config),
                                       trials=a.trials)
        out["global_restaurant"] = g
        print(f"global localization restaurant: {g['converged']}/{g['trials']} converged ({g['rate'] * 100:.0f} %, "
              f"goal >= 90 %: {'met' if g['rate'] >= 0.9 else 'NOT met'}); time to converge median "
              f"{g['median_time_s']:.2f} s, mean {g['mean_time_s']:.2f} s, max {g['max_time_s']:.2f} s; "
              f"wall time per trial {g['mean_wall_s']:.2f} s")
    if a.json:
        from hybridloc.io_utils import atomic_write_text

        atomic_write_text(a.json, json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
