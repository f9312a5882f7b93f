"""``njit`` from numba when it is installed, else the identity (the kernels are plain numpy-compatible Python).

The inner loops of the projection (:mod:`cps_lirl.projection.qp`), the logic and the planners are written once, in the subset of Python
numba compiles; without numba the same functions run interpreted (correct, about 10x slower). Compiled
kernels are cached on disk next to the module (``cache=True``), so only the first process on a machine
pays the compile time (a few seconds); the package's caches, next to the sources and under ``NUMBA_CACHE_DIR``
or numba's user-wide cache, are dropped together when any of its sources changes (:func:`drop_stale_caches`).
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


def _sources_stamp(package: Path) -> str:
    """A hash of the names, sizes and modification times of every ``.py`` file under ``package``."""
    h = hashlib.sha1()
    for f in sorted(package.rglob("*.py")):
        try:
            st = f.stat()
        except OSError:  # pragma: no cover - removed while listing
            continue
        h.update(f"{f.relative_to(package)}:{st.st_size}:{st.st_mtime_ns}\n".encode())
    return h.hexdigest()


def cache_subpath(source_dir: Path) -> str:
    """The folder, inside an out-of-tree cache directory, where numba keeps the kernels of the modules in
    ``source_dir`` (numba's own rule where it is importable: the folder's name and the SHA-1 of its absolute path)."""
    probe = str(Path(source_dir).resolve() / "_probe.py")
    try:
        from numba.core.caching import _CacheLocator  # lazy: numba-internal API, not in every numba version

        return _CacheLocator.get_suitable_cache_subpath(probe)
    except (ImportError, AttributeError):  # pragma: no cover - another numba layout: the same rule
        d = os.path.dirname(os.path.abspath(probe))
        return "_".join([os.path.split(d)[-1], hashlib.sha1(d.encode()).hexdigest()])


def external_cache_dirs() -> list[Path]:
    """The out-of-tree directories numba may cache this package's kernels in: ``NUMBA_CACHE_DIR`` when set
    (numba tries it first), and the user-wide cache it falls back to where a ``__pycache__`` is not
    writable."""
    out: list[Path] = []
    if not HAVE_NUMBA:
        return out
    try:
        from numba.core import config  # lazy: numba-internal API, not in every numba version

        if config.CACHE_DIR:
            out.append(Path(config.CACHE_DIR))
    except (ImportError, AttributeError):  # pragma: no cover
        pass
    try:
        from numba.misc.appdirs import AppDirs  # lazy: numba-internal API, not in every numba version

        out.append(Path(AppDirs(appname="numba", appauthor=False).user_cache_dir))
    except (ImportError, AttributeError):  # pragma: no cover
        pass
    return out


def _unlink_kernels(files: list[Path]) -> None:
    for f in files:
        try:
            f.unlink()
        except OSError:  # another process got there first, or a read-only install
            pass


def _write_stamp(marker: Path, stamp: str) -> None:
    try:
        marker.parent.mkdir(exist_ok=True)
        tmp = marker.with_name(f"{marker.name}.{os.getpid()}.tmp")
        tmp.write_text(stamp)
        os.replace(tmp, marker)
    except OSError:  # pragma: no cover - read-only install: numba caches elsewhere
        pass


def _read_stamp(marker: Path) -> str | None:
    try:
        return marker.read_text()
    except OSError:
        return None


def drop_stale_caches(package: Path, external: list[Path] | None = None) -> bool:
    """Delete every cached kernel of ``package`` when any of its ``.py`` files changed since the last call
    (a stamp of their names, sizes and modification times); True if it deleted any place's kernels.

    numba checks a cached kernel against its own source file only, so a kernel that calls a kernel of another
    module (the EV block kernel calls the QP's first paths) would keep the old callee compiled in after that
    module changes. The kernels next to the sources (``__pycache__``, stamp ``package/__pycache__/
    numba-sources.stamp``) and those in each existing out-of-tree cache directory (``external``, default
    :func:`external_cache_dirs`: ``NUMBA_CACHE_DIR`` and numba's user-wide cache; there, the folders of this
    package's modules only, with a stamp named after the package's path) are checked apart, each against its own stamp.
    """
    package = Path(package).resolve()
    stamp = _sources_stamp(package)
    dropped = False
    marker = package / "__pycache__" / "numba-sources.stamp"
    if _read_stamp(marker) != stamp:
        _unlink_kernels([*package.rglob("*.nbi"), *package.rglob("*.nbc")])
        _write_stamp(marker, stamp)
        dropped = True
    source_dirs = sorted({f.parent for f in package.rglob("*.py")})
    for base in external_cache_dirs() if external is None else external:
        base = Path(base)
        if not base.is_dir():  # nothing cached there yet
            continue
        tag = hashlib.sha1(str(package).encode()).hexdigest()[:16]
        marker = base / f"{package.name}-{tag}-numba-sources.stamp"
        if _read_stamp(marker) == stamp:
            continue
        files: list[Path] = []
        for d in source_dirs:
            folder = base / cache_subpath(d)
            if folder.is_dir():
                files += [*folder.glob("*.nbi"), *folder.glob("*.nbc")]
        _unlink_kernels(files)
        _write_stamp(marker, stamp)
        dropped = True
    return dropped


if HAVE_NUMBA:  # pragma: no branch
    drop_stale_caches(Path(__file__).resolve().parent)


def njit(func: Callable[..., Any]) -> Callable[..., Any]:
    """Compile ``func`` in nopython mode with a disk cache (identity without numba)."""
    if _njit is None:
        return func
    return _njit(cache=True, nogil=True)(func)


__all__ = ["HAVE_NUMBA", "cache_subpath", "drop_stale_caches", "external_cache_dirs", "njit"]
