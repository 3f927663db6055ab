"""Cut the small Intel Research Lab samples used by the tests out of the full data set.

Run from the repository root: ``.venv/bin/python tests/data/intel/make_samples.py /work/shared/data/intel``.
The bag sample copies the original serialized messages (not re-encoded) of the first seconds of
``intel.sort.bag`` into a ROS 1 bag with bz2 chunks, like the original.
"""

from __future__ import annotations

import sys
from pathlib import Path

N_KEYS = 30  # corrected scans in the sample
HERE = Path(__file__).parent


def main(src: Path) -> None:
    import numpy as np
    from rosbags.highlevel import AnyReader
    from rosbags.rosbag1 import Writer

    from hybridloc.datasets import match_scans
    from hybridloc.formats.carmen import read_carmen
    from hybridloc.formats.rosbag import read_bag

    lines = (src / "intel.gfs.log").read_text().splitlines(keepends=True)
    out, n = [], 0
    for line in lines:
        out.append(line)
        if line.startswith("FLASER"):
            n += 1
            if n == N_KEYS:
                break
    (HERE / "intel_sample.gfs.log").write_text("".join(out))
    clog = read_carmen(HERE / "intel_sample.gfs.log")
    bag = read_bag(src / "intel.sort.bag")
    idx = match_scans(clog.laser_arrays()["ranges"], bag.ranges)
    t_end = bag.scan_stamps[idx.max()] + 0.5
    dst = HERE / "intel_sample.bag"
    if dst.exists():
        dst.unlink()
    w = Writer(dst)
    w.set_compression(Writer.CompressionFormat.BZ2)
    with AnyReader([src / "intel.sort.bag"]) as r, w:
        conns = {}
        for con, ts, raw in r.messages():
            if ts * 1e-9 > t_end:
                break
            if con.topic not in conns:
                conns[con.topic] = w.add_connection(con.topic, con.msgtype, msgdef=con.msgdef.data,
                                                    md5sum=con.digest)
            w.write(conns[con.topic], ts, raw)
    stamps = bag.scan_stamps[bag.scan_stamps <= t_end]
    rel = (src / "intel.relations").read_text().splitlines(keepends=True)
    keep = [ln for ln in rel if float(ln.split()[0]) <= t_end and float(ln.split()[1]) <= t_end]
    (HERE / "intel_sample.relations").write_text("".join(keep))
    print(f"{n} FLASER lines, bag up to {t_end:.3f} ({stamps.size} scans), {len(keep)} relations, key idx {idx}")
    assert np.all(np.diff(np.sort(idx)) > 0)


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "/work/shared/data/intel"))
