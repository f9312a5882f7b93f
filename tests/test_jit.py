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
    assert drop_stale_caches(pkg)  # no stamp yet: whatever is cached may be stale
    assert not any(f.exists() for f in cached) and keep.exists()
    for f in cached:
        f.write_bytes(b"0")
    assert not drop_stale_caches(pkg)  # nothing changed: the caches stay
    assert all(f.exists() for f in cached)
    st = (pkg / "a.py").stat()  # another module's source changes (its mtime), not the cached kernel's own file
    os.utime(pkg / "a.py", ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))
    assert drop_stale_caches(pkg)
    assert not any(f.exists() for f in cached) and keep.exists()
    (pkg / "c.py").write_text("")  # a new module counts too
    assert drop_stale_caches(pkg) and not drop_stale_caches(pkg)
