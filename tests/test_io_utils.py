import os
import signal
import subprocess
import sys
import textwrap

import pytest

from hybridloc.io_utils import atomic_dir, atomic_path, atomic_write_text


def test_atomic_files_get_normal_permissions(tmp_path):
    p = atomic_write_text(tmp_path / "a.txt", "hello")
    um = os.umask(0)
    os.umask(um)
    assert (p.stat().st_mode & 0o777) == (0o666 & ~um)
    with atomic_dir(tmp_path / "d") as d:
        (d / "x").write_text("1")
    assert ((tmp_path / "d").stat().st_mode & 0o777) == (0o777 & ~um)


def test_failed_write_leaves_old_file(tmp_path):
    atomic_write_text(tmp_path / "a.txt", "old")
    with pytest.raises(RuntimeError), atomic_path(tmp_path / "a.txt") as tmp:
        tmp.write_text("partial")
        raise RuntimeError("boom")
    assert (tmp_path / "a.txt").read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]


def test_killed_writer_leaves_old_file_or_nothing(tmp_path):
    """A real process killed with SIGKILL in the middle of a large write."""
    code = textwrap.dedent(f"""
        import sys, time
        from hybridloc.io_utils import atomic_path
        with atomic_path({str(tmp_path / 'big.bin')!r}) as tmp:
            with open(tmp, 'wb') as f:
                f.write(b'x' * 1000)
                f.flush()
                print('writing', flush=True)
                time.sleep(30)
    """)
    (tmp_path / "big.bin").write_bytes(b"complete")
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE)
    assert proc.stdout.readline().strip() == b"writing"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert (tmp_path / "big.bin").read_bytes() == b"complete"
