"""Benchmark HybridLocalizer.step() latency: see hybridloc/bench/hybrid.py.

Run: python benchmarks/bench_hybrid.py [--model RUN] [--sequence SEQ] [--particles 2000 20000] [--beams 180]
(same as `hybridloc bench hybrid`)
"""

import argparse
import sys

from hybridloc.bench import hybrid

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=hybrid.__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    hybrid.add_arguments(ap)
    sys.exit(hybrid.run(ap.parse_args()))
