"""Benchmark the map layer (ray casting rays/s, distance field build time): see hybridloc/bench/grid.py.

Run: python benchmarks/bench_grid.py [--rays 100000] [--repeat 5]   (same as `hybridloc bench grid`)
"""

import argparse
import sys

from hybridloc.bench import grid

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=grid.__doc__)
    grid.add_arguments(ap)
    sys.exit(grid.run(ap.parse_args()))
