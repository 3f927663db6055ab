"""Durability: writers killed mid-write by a real signal leave the old complete file or nothing; training
killed (SIGKILL) and resumed from RUN/last.pt ends exactly where an uninterrupted run with the same seed ends.

Each writer runs in a child process that rewrites its output in a loop, alternating two versions, and prints
one line per completed write; the parent waits for a few completed writes, sleeps a seeded random time and
sends SIGKILL. The final path must then hold a complete version (or nothing, for a first write).
"""

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
TRIALS = 3

PRELUDE = textwrap.dedent(f"""
    import sys, time
    sys.path[:0] = [{str(HERE)!r}, {str(HERE.parent)!r}]  # relworld, and the shared pose_images
    import numpy as np
    import relworld
    out = sys.argv[1]
""")

WRITERS = {
    # each child loops forever: write version k % 2 to `out`, print the version number
    "sequence": """
        from hybridloc.formats.sequence import SequenceWriter
        grid = relworld.make_grid()
        poses = relworld.free_poses(grid, 40, 0)
        R = relworld.ranges_at(grid, poses)
        I = relworld.images_at(poses)
        k = 0
        while True:
            with SequenceWriter(out, relworld.LIDAR, relworld.CAMERA, None, meta={"version": k % 2}) as w:
                for i in range(40):
                    w.append(i * 0.1, R[i], poses[i], gt=poses[i], image=I[i])
            print(k % 2, flush=True)
            k += 1
    """,
    "map": """
        from hybridloc.grid import OccupancyGrid
        d = np.zeros((1200, 1600), np.int16)
        k = 0
        while True:
            d[:, :] = 100 if k % 2 else 0
            d[0, 0] = -1
            OccupancyGrid(d, 0.05, (0.0, 0.0, 0.0)).save(out)
            print(k % 2, flush=True)
            k += 1
    """,
    "checkpoint": """
        import torch
        from hybridloc.net.checkpoint import save_checkpoint
        k = 0
        big = torch.zeros(3_000_000)
        while True:
            save_checkpoint(out, {"net_params": {}, "model_hash": "x", "normalizer": {}, "lidar": {},
                                  "state_dict": {"w": big + (k % 2)}, "version": k % 2})
            print(k % 2, flush=True)
            k += 1
    """,
    "report": """
        from hybridloc.apps.files import write_json
        k = 0
        while True:
            write_json(out, {"version": k % 2, "errors": np.full(200_000, float(k % 2))})
            print(k % 2, flush=True)
            k += 1
    """,
    "tum": """
        from hybridloc.formats.tum import write_tum
        poses = relworld.free_poses(relworld.make_grid(), 50_000, 0)
        k = 0
        while True:
            write_tum(out, np.arange(50_000) * 0.1 + (k % 2), poses)
            print(k % 2, flush=True)
            k += 1
    """,
    "bag": """
        from hybridloc.formats.rosbag import BagData, write_bag
        import pathlib
        grid = relworld.make_grid()
        poses = relworld.free_poses(grid, 400, 0)
        d = BagData(lidar=relworld.LIDAR, scan_stamps=np.arange(400) * 0.1, ranges=relworld.ranges_at(grid, poses),
                    odom_stamps=np.arange(400) * 0.1, odom_poses=poses)
        k = 0
        while True:  # a bag writer refuses to overwrite: each write is a new bag beside `out`
            write_bag(pathlib.Path(out).with_name(f"v{k}.bag"), d)
            print(k % 2, flush=True)
            k += 1
    """,
}


def read_version(kind: str, out: Path):
    """The version a complete output holds; raises if the output is damaged."""
    if kind == "sequence":
        from hybridloc.formats.sequence import SequenceReader

        r = SequenceReader(out)
        r.verify()
        assert len(r) == 40
        return r.meta["version"]
    if kind == "map":
        from hybridloc.grid import load_map

        g = load_map(out)
        assert g.data.shape == (1200, 1600)
        v = int(g.data[5, 5] == 100)
        assert np.all(g.data[1:, :] == g.data[5, 5])
        return v
    if kind == "checkpoint":
        import torch

        ck = torch.load(out, weights_only=True)
        v = ck["version"]
        assert torch.all(ck["state_dict"]["w"] == v)
        return v
    if kind == "report":
        import json

        d = json.loads(out.read_text())
        assert len(d["errors"]) == 200_000 and set(d["errors"]) == {float(d["version"])}
        return d["version"]
    if kind == "tum":
        from hybridloc.formats.tum import read_tum

        t, p = read_tum(out)
        assert len(t) == 50_000
        return int(round(t[0]))
    if kind == "bag":  # every bag that exists is complete
        from hybridloc.formats.rosbag import read_bag

        bags = sorted(out.parent.glob("v*.bag"))
        assert bags
        for b in bags:
            d = read_bag(b)
            assert d.ranges.shape == (400, 64) and d.odom_poses.shape == (400, 3)
        return len(bags)
    raise AssertionError(kind)


def _temporaries(d: Path) -> list[str]:
    return [q.name for q in d.iterdir() if q.name.startswith(".")]


def run_and_kill(kind: str, out: Path, writes_before_kill: int, delay_s: float, env,
                 on_temporary: bool = False) -> list[str]:
    """Start the writer, wait for ``writes_before_kill`` completed writes, then SIGKILL it after ``delay_s``,
    or (``on_temporary``) as soon as a temporary of the next write appears (at most 5 s of polling)."""
    script = out.parent / f"writer_{kind}.py"
    script.write_text(PRELUDE + textwrap.dedent(WRITERS[kind]))
    p = subprocess.Popen([sys.executable, str(script), str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=env, cwd=str(REPO))
    lines = []
    try:
        while len(lines) < writes_before_kill:
            line = p.stdout.readline()
            if not line:
                raise AssertionError(f"writer {kind} died: {p.stderr.read()[-2000:]}")
            lines.append(line.strip())
        if on_temporary:
            t0 = time.monotonic()
            while not _temporaries(out.parent) and time.monotonic() - t0 < 5.0:
                time.sleep(0.0005)
        else:
            time.sleep(delay_s)
        os.kill(p.pid, signal.SIGKILL)
    finally:
        if p.poll() is None:
            p.kill()
        p.wait(timeout=30)
        p.stdout.close()
        p.stderr.close()
    assert p.returncode == -signal.SIGKILL
    return lines


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO) + os.pathsep + env.get("PYTHONPATH", "")
    env["OMP_NUM_THREADS"] = "1"
    return env


@pytest.mark.parametrize("kind", sorted(WRITERS))
def test_writer_killed_mid_write_leaves_a_complete_file(kind, tmp_path):
    """SIGKILL after 1 or 2 completed writes: once at a seeded random moment, then (trials 1, 2) while the next
    write's temporary exists, i.e. certainly mid-write."""
    g = np.random.default_rng(len(kind))
    env = _env()
    name = {"sequence": "seq", "map": "m.yaml", "checkpoint": "last.pt", "report": "metrics.json",
            "tum": "traj.tum", "bag": "log.bag"}[kind]
    for trial in range(TRIALS):
        d = tmp_path / f"t{trial}"
        d.mkdir()
        out = d / name
        lines = run_and_kill(kind, out, writes_before_kill=1 + trial % 2, delay_s=float(g.uniform(0.0, 0.4)), env=env,
                             on_temporary=trial > 0)
        mid = bool(_temporaries(d))  # a temporary left behind: killed mid-write
        if trial > 0:
            assert mid, f"{kind}: the kill was meant to land while a temporary existed"
        v = read_version(kind, out)  # complete, whichever version
        print(f"[durability] {kind} trial {trial}: killed after {len(lines)} writes, mid-write={mid}, "
              f"read back version {v}")
        if kind != "bag":
            assert str(v) in {"0", "1"}
        # nothing that is not hidden lies beside the output (temporary files start with '.')
        visible = sorted(p.name for p in d.iterdir() if not p.name.startswith(".") and not p.name.startswith("writer_"))
        allowed = {name} | ({"m.pgm"} if kind == "map" else set()) | ({f"v{k}.bag" for k in range(50)}
                                                                        if kind == "bag" else set())
        assert set(visible) <= allowed, visible


def test_first_write_killed_leaves_nothing(tmp_path):
    """A sequence writer killed before its first write completes leaves no readable sequence at the path."""
    from hybridloc.errors import SequenceError
    from hybridloc.formats.sequence import SequenceReader

    script = tmp_path / "w.py"
    script.write_text(PRELUDE + textwrap.dedent("""
        from hybridloc.formats.sequence import SequenceWriter
        grid = relworld.make_grid()
        poses = relworld.free_poses(grid, 5, 0)
        R = relworld.ranges_at(grid, poses)
        with SequenceWriter(out, relworld.LIDAR, None, None) as w:
            for i in range(10 ** 9):
                w.append(i * 0.1, R[i % 5], poses[i % 5])
                if i == 100:
                    print("writing", flush=True)
    """))
    out = tmp_path / "seq"
    p = subprocess.Popen([sys.executable, str(script), str(out)], stdout=subprocess.PIPE, text=True, env=_env())
    assert p.stdout.readline().strip() == "writing"
    os.kill(p.pid, signal.SIGKILL)
    p.wait(timeout=30)
    p.stdout.close()
    assert not out.exists()
    partial = [q for q in tmp_path.iterdir() if q.name.startswith(".seq.")]
    assert partial, "the unfinished write should lie in a hidden .partial directory"
    with pytest.raises(SequenceError, match="partial"):
        SequenceReader(partial[0])


# ------------------------------------------------------------------ training: kill and resume
TRAIN_CHILD = textwrap.dedent(f"""
    import sys
    sys.path[:0] = [{str(HERE)!r}, {str(HERE.parent)!r}]  # relworld, and the shared pose_images
    import relworld
    from hybridloc.net.train import train_arrays
    grid = relworld.make_grid()
    tr = relworld.frame_arrays(grid, 64, 0)
    va = relworld.frame_arrays(grid, 16, 100)
    resume = sys.argv[2] == "resume"
    res = train_arrays(tr, va, relworld.tiny_net_params("fusion", int(sys.argv[3])), sys.argv[1], seed=3,
                       resume=resume, progress=False, gate_mc_samples=4)
    print("done", res["epochs_run"], flush=True)
""")

EPOCHS = 4


def _train(script, out, mode, env, kill_after_rows=None):
    p = subprocess.Popen([sys.executable, str(script), str(out), mode, str(EPOCHS)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env)
    if kill_after_rows is None:
        o, e = p.communicate(timeout=300)
        assert p.returncode == 0, e[-3000:]
        return
    log = out / "train_log.csv"
    t0 = time.monotonic()
    try:
        while time.monotonic() - t0 < 300:
            if log.is_file() and len(log.read_text().strip().splitlines()) - 1 >= kill_after_rows:
                break
            if p.poll() is not None:
                raise AssertionError(f"training ended before the kill: {p.stderr.read()[-3000:]}")
            time.sleep(0.01)
        os.kill(p.pid, signal.SIGKILL)
    finally:
        if p.poll() is None:
            p.kill()
        p.wait(timeout=30)
        p.stdout.close()
        p.stderr.close()


def _final_state(run):
    import torch

    ck = torch.load(run / "last.pt", weights_only=True)
    return ck["state_dict"], [(h["epoch"], h["train_loss"], h["val_loss"]) for h in ck["history"]]


@pytest.mark.slow
def test_training_killed_and_resumed_matches_uninterrupted_run_slow(tmp_path):
    """Same test with kills after every epoch count 1..EPOCHS-1 (about 2 min)."""
    _kill_resume_trials(tmp_path, kill_rows=list(range(1, EPOCHS)))


def test_training_killed_and_resumed_matches_uninterrupted_run(tmp_path):
    """SIGKILL during epoch 3 (of 4); resume; weights, loss history and gate equal the uninterrupted run."""
    _kill_resume_trials(tmp_path, kill_rows=[2])


def _kill_resume_trials(tmp_path, kill_rows):
    import torch

    script = tmp_path / "train_child.py"
    script.write_text(TRAIN_CHILD)
    env = _env()
    ref = tmp_path / "ref"
    _train(script, ref, "fresh", env)
    ref_state, ref_hist = _final_state(ref)
    assert len(ref_hist) == EPOCHS
    passed = 0
    for rows in kill_rows:
        run = tmp_path / f"killed_{rows}"
        _train(script, run, "fresh", env, kill_after_rows=rows)
        done = len(torch.load(run / "last.pt", weights_only=True)["history"])
        assert rows <= done < EPOCHS, (rows, done)  # killed after `rows` epochs, before the end
        _train(script, run, "resume", env)
        state, hist = _final_state(run)
        assert hist == ref_hist
        assert state.keys() == ref_state.keys()
        for k in state:
            assert torch.equal(state[k], ref_state[k]), k
        assert (run / "gate.json").read_text() == (ref / "gate.json").read_text()
        passed += 1
        print(f"[durability] training killed after {done} of {EPOCHS} epochs, resumed: identical weights, "
              f"history and gate")
    assert passed == len(kill_rows)
