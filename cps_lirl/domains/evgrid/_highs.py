"""One place that creates HiGHS solvers (highspy) with their console output off.

The C++ constructor of the first ``Highs`` in a process prints a banner to standard output before any
option can be set; that would corrupt machine-readable output (``cps-lirl evaluate --json``). The first
construction therefore runs with file descriptor 1 pointed at standard error.
"""

from __future__ import annotations

import ctypes
import os
import sys
from typing import Any

_constructed = False


def _flush_c_stdio() -> None:
    try:
        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):  # pragma: no cover - no C library handle (not Linux/macOS)
        pass


def quiet_highs() -> Any:
    """A ``highspy.Highs`` with ``output_flag`` off; the first one's banner goes to standard error."""
    import highspy  # lazy: optional extra [planners]

    global _constructed
    if _constructed:
        h = highspy.Highs()
    else:
        sys.stdout.flush()
        _flush_c_stdio()
        saved = os.dup(1)
        try:
            os.dup2(2, 1)
            h = highspy.Highs()
            _flush_c_stdio()
        finally:
            os.dup2(saved, 1)
            os.close(saved)
        _constructed = True
    h.setOptionValue("output_flag", False)
    return h


__all__ = ["quiet_highs"]
