"""``njit`` from numba when it is installed, else the identity (the kernels are plain numpy-compatible Python).

The inner loops of the projection (:mod:`cps_lirl.projection.qp`), the logic and the planners are written once, in the subset of Python
numba compiles; without numba the same functions run interpreted (correct, about 10x slower). Compiled
kernels are cached on disk next to the module (``cache=True``), so only the first process on a machine
pays the compile time (a few seconds); the package's caches are dropped together when any of its sources
changes (:func:`drop_stale_caches`).
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Any, Callable

try:  # pragma: no cover - which branch runs depends on the installation
    from numba import njit as _njit

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover
    _njit = None
    HAVE_NUMBA = False


def drop_stale_caches(package: Path) -> bool:
    """Delete every cached kernel under ``package`` when any of its ``.py`` files changed since the last call
    (a stamp of their names, sizes and modification times in ``package/__pycache__``); True if it did.

    numba checks a cached kernel against its own source file only, so a kernel that calls a kernel of another
    module (the EV block kernel calls the QP's first paths) would keep the old callee compiled in after that
    module changes. Caches elsewhere (``NUMBA_CACHE_DIR``) are not touched.
    """
    h = hashlib.sha1()
    for f in sorted(package.rglob("*.py")):
        try:
            st = f.stat()
        except OSError:  # pragma: no cover - removed while listing
            continue
        h.update(f"{f.relative_to(package)}:{st.st_size}:{st.st_mtime_ns}\n".encode())
    stamp = h.hexdigest()
    marker = package / "__pycache__" / "numba-sources.stamp"
    try:
        if marker.read_text() == stamp:
            return False
    except OSError:
        pass
    for f in [*package.rglob("*.nbi"), *package.rglob("*.nbc")]:
        try:
            f.unlink()
        except OSError:  # another process got there first, or a read-only install
            pass
    try:
        marker.parent.mkdir(exist_ok=True)
        tmp = marker.with_name(f"{marker.name}.{os.getpid()}.tmp")
        tmp.write_text(stamp)
        os.replace(tmp, marker)
    except OSError:  # pragma: no cover - read-only install: numba caches elsewhere
        pass
    return True


if HAVE_NUMBA:  # pragma: no branch
    drop_stale_caches(Path(__file__).resolve().parent)


def njit(func: Callable[..., Any]) -> Callable[..., Any]:
    """Compile ``func`` in nopython mode with a disk cache (identity without numba)."""
    if _njit is None:
        return func
    return _njit(cache=True, nogil=True)(func)


__all__ = ["HAVE_NUMBA", "drop_stale_caches", "njit"]
