"""The package's kernel caches are dropped together when a source a kernel can depend on changes (numba checks each
kernel against its own file only), and kept when any other module changes."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from cps_lirl._jit import cache_subpath, drop_stale_caches, kernel_sources

PKG = Path(__file__).resolve().parents[1] / "cps_lirl"

KERNEL = "from numba import njit\nfrom pkg.consts import LIMIT\n\n\n@njit\ndef f(x):\n    return x + LIMIT\n"


def _package(tmp_path: Path) -> Path:
    """``pkg``: a kernel module (``kern``) reading a constant of ``consts``, and modules no kernel depends on: ``cli``
    (imports the kernel module), ``hints`` (imported by ``kern`` for annotations only), ``later`` (imported inside a
    function of ``kern``)."""
    pkg = tmp_path / "pkg"
    (pkg / "sub" / "__pycache__").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "consts.py").write_text("LIMIT = 1.0\n")
    (pkg / "hints.py").write_text("class T: ...\n")
    (pkg / "later.py").write_text("Y = 3\n")
    (pkg / "cli.py").write_text("import pkg.kern\n")
    (pkg / "sub" / "kern.py").write_text(KERNEL.replace("from numba import njit\n", "from typing import TYPE_CHECKING\n\n"
                                         "from numba import njit\n\nif TYPE_CHECKING:\n    from pkg.hints import T\n")
                                         + "\n\ndef g():\n    from pkg import later\n    return later.Y\n")
    return pkg


def _edit(path: Path, text: str | None = None) -> None:
    """Rewrite ``path`` (or only move its modification time, ``text=None``) one second later."""
    st = path.stat()
    if text is not None:
        path.write_text(text)
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))


def _cache(pkg: Path) -> list[Path]:
    cached = [pkg / "sub" / "__pycache__" / "kern.f-5.py311.nbi", pkg / "sub" / "__pycache__" / "kern.f-5.py311.1.nbc"]
    for f in cached:
        f.write_bytes(b"0")
    return cached


def test_kernel_sources_are_the_kernel_modules_and_what_they_import(tmp_path):
    pkg = _package(tmp_path)
    assert [f.relative_to(pkg).as_posix() for f in kernel_sources(pkg)] == ["consts.py", "sub/kern.py"]
    (pkg / "sub" / "rel.py").write_text("from ..consts import LIMIT\nfrom pkg import hints\n\n"
                                        "@njit(cache=True)\ndef h():\n    return LIMIT\n")
    got = [f.relative_to(pkg).as_posix() for f in kernel_sources(pkg)]
    assert got == ["consts.py", "hints.py", "sub/kern.py", "sub/rel.py"]  # a relative import; a submodule by name


def test_an_unrelated_edit_keeps_the_caches_and_a_kernel_source_edit_drops_them(tmp_path):
    pkg = _package(tmp_path)
    keep = pkg / "sub" / "__pycache__" / "kern.cpython-311.pyc"
    keep.write_bytes(b"0")
    cached = _cache(pkg)
    assert drop_stale_caches(pkg, [])  # no stamp yet: whatever is cached may be stale
    assert not any(f.exists() for f in cached) and keep.exists()
    cached = _cache(pkg)
    assert not drop_stale_caches(pkg, [])  # nothing changed
    for f, text in ((pkg / "cli.py", "import pkg.kern  # an edit\n"), (pkg / "hints.py", "class T: pass\n"),
                    (pkg / "later.py", "Y = 4\n"), (pkg / "consts.py", None), (pkg / "new.py", "")):
        if f.exists():
            _edit(f, text)  # no kernel reads it, or (consts, text None) only its modification time moved
        else:
            f.write_text(text)
        assert not drop_stale_caches(pkg, []), f.name
        assert all(c.exists() for c in cached), f.name
    _edit(pkg / "consts.py", "LIMIT = 2.0\n")  # a constant a kernel reads
    assert drop_stale_caches(pkg, []) and not any(f.exists() for f in cached)
    cached = _cache(pkg)
    _edit(pkg / "sub" / "kern.py", KERNEL.replace("x + LIMIT", "x - LIMIT"))
    assert drop_stale_caches(pkg, []) and not any(f.exists() for f in cached)
    cached = _cache(pkg)
    (pkg / "k2.py").write_text("from numba import njit\n\n@njit\ndef q():\n    return 1\n")  # a new kernel module
    assert drop_stale_caches(pkg, []) and not drop_stale_caches(pkg, [])


def test_every_kernel_module_of_the_package_is_a_kernel_source():
    """Found by text (a line ``@njit``), apart from the AST walk; and the CLI, the registry, agents and experiment
    code are not kernel sources (an edit there keeps the compiled kernels)."""
    got = {f.relative_to(PKG).as_posix() for f in kernel_sources(PKG)}
    with_njit = {f.relative_to(PKG).as_posix() for f in PKG.rglob("*.py")
                 if re.search(r"^@njit\b", f.read_text(), re.M)}
    assert with_njit and with_njit <= got
    assert {"_jit.py", "logic/spec.py", "projection/first_paths.py"} <= got
    assert not {"cli.py", "registry.py", "warmup.py", "domains/assembly/modes.py"} & got
    assert not any(f.startswith(("agents/", "experiments/")) for f in got)


def test_out_of_tree_caches_are_dropped_for_this_package_only(tmp_path):
    """Under ``NUMBA_CACHE_DIR`` (or numba's user-wide cache) a package's kernels sit in one folder per source
    folder, named by numba's rule; they are dropped when a kernel source changes, and another package's stay."""
    pkg = _package(tmp_path)
    base = tmp_path / "numba-cache"
    ours = [base / cache_subpath(pkg) / "cli.f-1.py311.nbi", base / cache_subpath(pkg / "sub") / "kern.f-3.py311.1.nbc"]
    other = base / cache_subpath(tmp_path / "elsewhere") / "c.h-1.py311.nbi"
    for f in (*ours, other):
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_bytes(b"0")
    assert drop_stale_caches(pkg, [base, tmp_path / "missing"])  # no stamp yet (a missing folder is skipped)
    assert not any(f.exists() for f in ours) and other.exists()
    for f in ours:
        f.write_bytes(b"0")
    assert not drop_stale_caches(pkg, [base])  # nothing changed: the caches stay
    _edit(pkg / "cli.py", "# an edit\n")
    assert not drop_stale_caches(pkg, [base]) and all(f.exists() for f in ours)
    _edit(pkg / "sub" / "kern.py", KERNEL)
    assert drop_stale_caches(pkg, [base])
    assert not any(f.exists() for f in ours) and other.exists()


def test_a_compiled_kernel_follows_the_constant_it_reads(tmp_path):
    """Real numba, a fresh interpreter per run: after an edit to ``cli`` the cached kernel is loaded (its index is
    not rewritten); after an edit to the constant in ``consts`` it is recompiled and returns the new value (numba
    alone would load the stale one: ``kern.py`` did not change)."""
    pytest.importorskip("numba")
    pkg = _package(tmp_path)
    code = ("import sys; from pathlib import Path; from cps_lirl._jit import drop_stale_caches; "
            f"drop_stale_caches(Path({str(pkg)!r}), []); sys.path.insert(0, {str(tmp_path)!r}); "
            "import pkg.sub.kern as k; print(k.f(1.0))")
    (pkg / "sub" / "kern.py").write_text(KERNEL.replace("@njit", "@njit(cache=True)"))
    env = {**os.environ, "PYTHONPATH": str(PKG.parent)}
    env.pop("NUMBA_CACHE_DIR", None)

    def run() -> str:
        return subprocess.run([sys.executable, "-c", code], env=env, check=True, timeout=300, capture_output=True,
                              text=True).stdout.strip()

    assert run() == "2.0"
    (index,) = (pkg / "sub" / "__pycache__").glob("kern.f-*.nbi")
    stamp = index.stat().st_mtime_ns
    _edit(pkg / "cli.py", "# an edit\n")
    assert run() == "2.0" and index.stat().st_mtime_ns == stamp  # loaded from the cache, not recompiled
    _edit(pkg / "consts.py", "LIMIT = 5.0\n")
    assert run() == "6.0"


def test_cache_subpath_is_where_numba_caches(tmp_path):
    """A kernel compiled with ``NUMBA_CACHE_DIR`` set lands in the folder :func:`cache_subpath` names (checked in a
    fresh interpreter, since numba reads the variable when it is imported)."""
    pytest.importorskip("numba")
    mod = tmp_path / "src" / "kern.py"
    mod.parent.mkdir()
    mod.write_text("from numba import njit\n\n@njit(cache=True)\ndef twice(x):\n    return 2 * x\n")
    base = tmp_path / "cache"
    env = {**os.environ, "NUMBA_CACHE_DIR": str(base)}
    subprocess.run([sys.executable, "-c", "import kern; assert kern.twice(2) == 4"], cwd=mod.parent, env=env,
                   check=True, timeout=300)
    assert list((base / cache_subpath(mod.parent)).glob("kern.twice-*.nbi"))
