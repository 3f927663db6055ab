"""MCL benchmark (a thin wrapper over hybridloc.bench.mcl; same as ``hybridloc bench mcl``).

Run: python benchmarks/bench_mcl.py [--quick] [--particles ...] [--beams ...] [--repeat 30]
"""

from __future__ import annotations

import argparse
import sys

from hybridloc.bench import mcl


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=mcl.__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mcl.add_arguments(p)
    return mcl.run(p.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
