"""The package's kernel caches are dropped together when any source changes (numba checks each kernel against
its own file only)."""

from __future__ import annotations

import os

from cps_lirl._jit import drop_stale_caches


def test_caches_are_dropped_when_any_source_changes(tmp_path):
    pkg = tmp_path / "pkg"
    (pkg / "sub" / "__pycache__").mkdir(parents=True)
    (pkg / "a.py").write_text("x = 1\n")
    (pkg / "sub" / "b.py").write_text("y = 2\n")
    cached = [pkg / "sub" / "__pycache__" / "b.f-1.py311.nbi", pkg / "sub" / "__pycache__" / "b.f-1.py311.1.nbc"]
    keep = pkg / "sub" / "__pycache__" / "b.cpython-311.pyc"
    for f in (*cached, keep):
        f.write_bytes(b"0")
    assert drop_stale_caches(pkg, [])  # no stamp yet: whatever is cached may be stale
    assert not any(f.exists() for f in cached) and keep.exists()
    for f in cached:
        f.write_bytes(b"0")
    assert not drop_stale_caches(pkg, [])  # nothing changed: the caches stay
    assert all(f.exists() for f in cached)
    st = (pkg / "a.py").stat()  # another module's source changes (its mtime), not the cached kernel's own file
    os.utime(pkg / "a.py", ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))
    assert drop_stale_caches(pkg, [])
    assert not any(f.exists() for f in cached) and keep.exists()
    (pkg / "c.py").write_text("")  # a new module counts too
    assert drop_stale_caches(pkg, []) and not drop_stale_caches(pkg, [])


def test_out_of_tree_caches_are_dropped_for_this_package_only(tmp_path):
    """Under ``NUMBA_CACHE_DIR`` (or numba's user-wide cache) a package's kernels sit in one folder per source
    folder, named by numba's rule; they are dropped when a source changes, and another package's stay."""
    from cps_lirl._jit import cache_subpath

    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "a.py").write_text("x = 1\n")
    (pkg / "sub" / "b.py").write_text("y = 2\n")
    base = tmp_path / "numba-cache"
    ours = [base / cache_subpath(pkg) / "a.f-1.py311.nbi", base / cache_subpath(pkg / "sub") / "b.g-3.py311.1.nbc"]
    other = base / cache_subpath(tmp_path / "elsewhere") / "c.h-1.py311.nbi"
    for f in (*ours, other):
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_bytes(b"0")
    assert drop_stale_caches(pkg, [base, tmp_path / "missing"])  # no stamp yet (a missing folder is skipped)
    assert not any(f.exists() for f in ours) and other.exists()
    for f in ours:
        f.write_bytes(b"0")
    assert not drop_stale_caches(pkg, [base])  # nothing changed: the caches stay
    assert all(f.exists() for f in ours)
    (pkg / "sub" / "b.py").write_text("y = 3\n")
    assert drop_stale_caches(pkg, [base])
    assert not any(f.exists() for f in ours) and other.exists()


def test_cache_subpath_is_where_numba_caches(tmp_path):
    """A kernel compiled with ``NUMBA_CACHE_DIR`` set lands in the folder :func:`cache_subpath` names (checked in a
    fresh interpreter, since numba reads the variable when it is imported)."""
    import subprocess
    import sys

    import pytest

    pytest.importorskip("numba")
    from cps_lirl._jit import cache_subpath

    mod = tmp_path / "src" / "kern.py"
    mod.parent.mkdir()
    mod.write_text("from numba import njit\n\n@njit(cache=True)\ndef twice(x):\n    return 2 * x\n")
    base = tmp_path / "cache"
    env = {**os.environ, "NUMBA_CACHE_DIR": str(base)}
    subprocess.run([sys.executable, "-c", "import kern; assert kern.twice(2) == 4"], cwd=mod.parent, env=env,
                   check=True, timeout=300)
    assert list((base / cache_subpath(mod.parent)).glob("kern.twice-*.nbi"))
