"""Benchmark network prediction latency for one frame with T = 32 MC-dropout samples, cached encoders
versus naive T full passes, for the small and faithful configurations (see hybridloc/bench/net.py).

Run: python benchmarks/bench_net.py [--configs small faithful] [--T 32] [--repeat 5] [--threads 2]
"""

from __future__ import annotations

import argparse
import sys

from hybridloc.bench import net


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=net.__doc__)
    net.add_arguments(ap)
    return net.run(ap.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
