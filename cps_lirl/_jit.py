"""``njit`` from numba when it is installed, else the identity (the kernels are plain numpy-compatible Python).

The inner loops of the projection (:mod:`cps_lirl.projection.qp`), the logic and the planners are written once, in the subset of Python
numba compiles; without numba the same functions run interpreted (correct, about 10x slower). Compiled
kernels are cached on disk next to the module (``cache=True``), so only the first process on a machine
pays the compile time (a few seconds).
"""

from __future__ import annotations

from typing import Any, Callable

try:  # pragma: no cover - which branch runs depends on the installation
    from numba import njit as _njit

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover
    _njit = None
    HAVE_NUMBA = False


def njit(func: Callable[..., Any]) -> Callable[..., Any]:
    """Compile ``func`` in nopython mode with a disk cache (identity without numba)."""
    if _njit is None:
        return func
    return _njit(cache=True, nogil=True)(func)


__all__ = ["HAVE_NUMBA", "njit"]
