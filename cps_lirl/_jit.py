"""``njit`` from numba when it is installed, else the identity (the kernels are plain numpy-compatible Python).

The inner loops of the projection (:mod:`cps_lirl.projection.qp`), the logic and the planners are written once, in the subset of Python
numba compiles; without numba the same functions run interpreted (correct, about 10x slower). Compiled
kernels are cached on disk next to the module (``cache=True``), so only the first process on a machine
pays the compile time (a few seconds; ``cps-lirl warmup`` pays it at set-up, :mod:`cps_lirl.warmup`). numba checks a
cached kernel against its own file only, so the package's caches, next to the sources and under
``NUMBA_CACHE_DIR`` or numba's user-wide cache, are dropped together when a source a kernel can depend on
changes (:func:`kernel_sources`: the modules that define kernels and, transitively, the package's modules they
import from at module level); an edit elsewhere (the CLI, an agent) keeps them (:func:`drop_stale_caches`).
"""

from __future__ import annotations

import ast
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


def _defines_kernel(tree: ast.Module) -> bool:
    """Whether a module decorates a function with ``njit`` (``@njit``, ``@njit(...)``, ``@numba.njit``)."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for d in node.decorator_list:
                f = d.func if isinstance(d, ast.Call) else d
                if (isinstance(f, ast.Name) and f.id in ("njit", "jit")) or (
                        isinstance(f, ast.Attribute) and f.attr in ("njit", "jit")):
                    return True
    return False


def _module_file(root: Path, dotted: str) -> Path | None:
    """The file of module ``dotted`` under ``root`` (the folder holding the package), if it is there."""
    base = root.joinpath(*dotted.split("."))
    for f in (base.with_suffix(".py"), base / "__init__.py"):
        if f.is_file():
            return f
    return None


def _module_imports(path: Path, package: Path, tree: ast.Module) -> set[Path]:
    """The package's module files that ``path`` imports at module level (not in functions or classes, not under
    ``if TYPE_CHECKING:``): ``from M import name`` counts ``M``, or the submodule ``M.name`` where that is a module."""
    root = package.parent
    rel = path.relative_to(root).with_suffix("").parts
    mod = list(rel[:-1]) if rel[-1] == "__init__" else list(rel)
    out: set[Path] = set()

    def add(dotted: str) -> None:
        if dotted == package.name or dotted.startswith(package.name + "."):
            f = _module_file(root, dotted)
            if f is not None:
                out.add(f)

    def visit(body: list[ast.stmt]) -> None:
        for node in body:
            if isinstance(node, ast.Import):
                for a in node.names:
                    add(a.name)
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = mod[: len(mod) - node.level + (1 if rel[-1] == "__init__" else 0)]
                    name = ".".join(base + ([node.module] if node.module else []))
                else:
                    name = node.module or ""
                for a in node.names:
                    sub = f"{name}.{a.name}"
                    add(sub if _module_file(root, sub) is not None else name)
            elif isinstance(node, ast.If):
                if not (isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING"):
                    visit(node.body)
                    visit(node.orelse)
            elif isinstance(node, ast.Try):
                visit(node.body)
                for h in node.handlers:
                    visit(h.body)
                visit(node.orelse)
                visit(node.finalbody)

    visit(tree.body)
    return out


def kernel_sources(package: Path) -> list[Path]:
    """The ``.py`` files of ``package`` whose source a compiled kernel can depend on, sorted: the modules that
    define a kernel (a function decorated ``njit``), this module (how kernels are compiled) where it is in the
    package, and, transitively, every module of the package those import from at module level (a kernel calls
    the kernels and reads the constants of the modules it imports, and numba freezes both into its code).
    Function-level imports bind no module globals, so they cannot reach a kernel and are not followed."""
    package = Path(package).resolve()
    trees: dict[Path, ast.Module] = {}

    def tree(f: Path) -> ast.Module | None:
        if f not in trees:
            try:
                trees[f] = ast.parse(f.read_bytes(), filename=str(f))
            except (OSError, SyntaxError, ValueError):  # unreadable or mid-edit: counted by its bytes alone
                return None
        return trees[f]

    todo = []
    for f in sorted(package.rglob("*.py")):
        try:
            text = f.read_bytes()
        except OSError:  # pragma: no cover - removed while listing
            continue
        if b"jit" in text and (t := tree(f)) is not None and _defines_kernel(t):
            todo.append(f)
    this = Path(__file__).resolve()
    if this.is_relative_to(package):
        todo.append(this)
    seen: set[Path] = set()
    while todo:
        f = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        t = tree(f)
        if t is not None:
            todo += [g for g in _module_imports(f, package, t) if g not in seen]
    return sorted(seen)


def _kernel_stamp(package: Path) -> str:
    """A hash of the names and contents of :func:`kernel_sources`."""
    h = hashlib.sha1()
    for f in kernel_sources(package):
        try:
            data = f.read_bytes()
        except OSError:  # pragma: no cover - removed while hashing
            data = b""
        h.update(f"{f.relative_to(package)}:{len(data)}:".encode())
        h.update(hashlib.sha1(data).digest())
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
    """Delete every cached kernel of ``package`` when a source a kernel can depend on (:func:`kernel_sources`)
    changed since the last call; True if it deleted any place's kernels.

    numba checks a cached kernel against its own source file only, so a kernel that calls a kernel of another
    module (the EV block kernel calls the QP's first paths) would keep the old callee compiled in after that
    module changes. Each place keeps a stamp of two lines: a hash of the names, sizes and modification times of
    all the package's ``.py`` files (equal: nothing changed, nothing more is read), and a hash of the names and
    contents of the kernel sources (equal after some other file changed: the caches stay; else they are
    dropped). The kernels next to the sources (``__pycache__``, stamp ``package/__pycache__/
    numba-sources.stamp``) and those in each existing out-of-tree cache directory (``external``, default
    :func:`external_cache_dirs`: ``NUMBA_CACHE_DIR`` and numba's user-wide cache; there, the folders of this
    package's modules only, with a stamp named after the package's path) are checked apart, each against its own stamp.
    """
    package = Path(package).resolve()
    full = _sources_stamp(package)
    kernels: list[str] = []  # computed once, when a place's full stamp differs

    def stale(marker: Path) -> bool | None:
        """None: nothing changed; False: only files no kernel depends on; True: drop. Writes the new stamp."""
        old = (_read_stamp(marker) or "").split("\n")
        if old[0] == full:
            return None
        if not kernels:
            kernels.append(_kernel_stamp(package))
        _write_stamp(marker, f"{full}\n{kernels[0]}")
        return len(old) < 2 or old[1] != kernels[0]

    dropped = False
    if stale(package / "__pycache__" / "numba-sources.stamp"):
        _unlink_kernels([*package.rglob("*.nbi"), *package.rglob("*.nbc")])
        dropped = True
    source_dirs = sorted({f.parent for f in package.rglob("*.py")})
    for base in external_cache_dirs() if external is None else external:
        base = Path(base)
        if not base.is_dir():  # nothing cached there yet
            continue
        tag = hashlib.sha1(str(package).encode()).hexdigest()[:16]
        if not stale(base / f"{package.name}-{tag}-numba-sources.stamp"):
            continue
        files: list[Path] = []
        for d in source_dirs:
            folder = base / cache_subpath(d)
            if folder.is_dir():
                files += [*folder.glob("*.nbi"), *folder.glob("*.nbc")]
        _unlink_kernels(files)
        dropped = True
    return dropped


if HAVE_NUMBA:  # pragma: no branch
    drop_stale_caches(Path(__file__).resolve().parent)


def njit(func: Callable[..., Any]) -> Callable[..., Any]:
    """Compile ``func`` in nopython mode with a disk cache (identity without numba)."""
    if _njit is None:
        return func
    return _njit(cache=True, nogil=True)(func)


__all__ = ["HAVE_NUMBA", "cache_subpath", "drop_stale_caches", "external_cache_dirs", "kernel_sources", "njit"]
