"""hybridloc.kernelcache: numba's cache files are deleted once when a source changes, and kept otherwise."""

import os

from hybridloc import kernelcache


def _tree(tmp_path):
    (tmp_path / "pkg" / "__pycache__").mkdir(parents=True)
    (tmp_path / "pkg" / "sub" / "__pycache__").mkdir(parents=True)
    (tmp_path / "pkg" / "a.py").write_text("x = 1\n")
    (tmp_path / "pkg" / "sub" / "b.py").write_text("y = 2\n")
    return tmp_path / "pkg"


def _caches(root):
    for d in (root / "__pycache__", root / "sub" / "__pycache__"):
        (d / "k.f-1.py311.nbi").write_bytes(b"index")
        (d / "k.f-1.py311.1.nbc").write_bytes(b"code")


def test_a_changed_helper_clears_every_cache_file_once(tmp_path):
    root = _tree(tmp_path)
    _caches(root)
    assert kernelcache.refresh(root) == 4  # no stamp yet: the caches may predate any source
    _caches(root)
    assert kernelcache.refresh(root) == 0 and len(list(root.rglob("*.nb?"))) == 4  # nothing changed: kept
    b = root / "sub" / "b.py"
    st = b.stat()
    os.utime(b, ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000))  # an edit of a helper in another file
    assert kernelcache.refresh(root) == 4 and not list(root.rglob("*.nb?"))
    (root / "c.py").write_text("z = 3\n")  # a new module counts too
    _caches(root)
    assert kernelcache.refresh(root) == 4


def test_keep_turns_the_check_off_and_a_read_only_tree_is_left_alone(tmp_path, monkeypatch):
    root = _tree(tmp_path)
    _caches(root)
    monkeypatch.setenv("HYBRIDLOC_NUMBA_CACHE", "keep")
    assert kernelcache.refresh(root) == 0 and len(list(root.rglob("*.nb?"))) == 4
    monkeypatch.delenv("HYBRIDLOC_NUMBA_CACHE")
    assert kernelcache.refresh(tmp_path / "missing") == 0  # nothing there: no error, nothing written
    assert not (tmp_path / "missing").exists()
