"""Simulator benchmark (a thin wrapper over hybridloc.bench.sim; same as ``hybridloc bench sim``).

Run: python benchmarks/bench_sim.py [--quick] [--world restaurant] [--frames 200] [--probes 100]
"""

from __future__ import annotations

import argparse
import sys

from hybridloc.bench import sim


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=sim.__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sim.add_arguments(p)
    return sim.run(p.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
