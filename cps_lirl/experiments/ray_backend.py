"""An experiment's cells as Ray tasks (``cps-lirl compare --backend ray [--address auto|HOST:PORT]``).

:func:`run_cells_ray` runs each cell as one Ray task (``ray.remote`` with one CPU, ``ray.wait`` for the
next finished one, ``ray.get`` its result, ``ray.cancel`` for the rest on an error or Ctrl-C) on

* an existing Ray cluster, ``ray.init(address=...)`` (``auto``: the cluster this machine is a node of;
  ``HOST:PORT``: its head's GCS address; ``ray://HOST:PORT``: Ray Client), or
* a local Ray instance of ``jobs`` CPUs when no address is given (``ray.init(address="local",
  num_cpus=jobs)``, no dashboard), shut down when the cells are done;
* an instance the caller already started (``ray.is_initialized()``): used as it is, left running.

Every cell is submitted at once and asks for one CPU: a cluster runs as many at once as it has CPUs
(``jobs`` only sizes a local instance). A ``HOST:PORT`` address is first tried with one TCP connection
(10 s; Ray's own client retries for minutes); a node that cannot be reached is one line.

Where a cell's files go. The driver writes a random token into ``{out}/.ray-driver``; a task that reads
the same token there runs the cell in ``out`` itself (a shared filesystem: a learner killed mid-way
resumes from its checkpoint there). A task that does not (another machine without the folder) runs it
in a temporary folder of its node, removed afterwards. Either way the task returns the cell's row and
its files, and the driver writes each file it does not have yet, the cell file last (so a cell file on
the driver means the cell's other files are there too), so a cluster without a shared filesystem gives
the same folder. A cell's files are ``cells/{name}.json`` and every file under a top-level folder's
``{name}/`` (compare: ``runs/{name}/``, ``exports/{name}/``), except superseded checkpoints: of a
``checkpoints/`` folder only ``latest.json`` and the file it names travel (a finished cell never resumes;
``final.pt`` and the latest checkpoint are what ``cps-lirl evaluate`` and the run directory checks need).

Every node needs cps-lirl (with its extras, same version as the driver's: a task checks
``cps_lirl.__version__``) and Ray importable by the cluster's Python; a local instance's workers use the
driver's interpreter and path. Ray is imported here only when this backend runs; without it the error
names the extra (``pip install 'cps-lirl[ray]'``).
"""

from __future__ import annotations

import logging
import re
import secrets
import shutil
import socket
import tempfile
from pathlib import Path
from typing import Any, Callable, NamedTuple, Sequence

from cps_lirl.errors import ConfigError, UserError
from cps_lirl.io import atomic_write_bytes, atomic_write_text
from cps_lirl.experiments.rundir import latest_checkpoint

log = logging.getLogger(__name__)

#: the driver's token in the experiment folder: a task that reads it there shares the driver's filesystem
TOKEN_FILE = ".ray-driver"

BACKENDS = ("local", "ray")
ADDRESS_FORMS = ("auto", "HOST:PORT", "ray://HOST:PORT")
_ADDRESS = re.compile(r"^(ray://)?(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9]([A-Za-z0-9.\-]*[A-Za-z0-9])?):(\d{1,5})$")
EXTRA_HINT = "pip install 'cps-lirl[ray]'"


def import_ray() -> Any:
    """The ``ray`` module, or a one-line error naming the extra."""
    try:
        import ray  # lazy: optional extra [ray]
    except ImportError:
        raise UserError(f"backend 'ray' needs Ray, which is not installed: {EXTRA_HINT}") from None
    return ray


def check_backend(where: str, backend: Any, address: Any) -> None:
    """``backend`` is ``local`` or ``ray`` (Ray importable); ``address`` None, or with ``ray`` one of
    ``auto``, ``HOST:PORT``, ``ray://HOST:PORT`` (port 1-65535)."""
    if backend not in BACKENDS:
        raise ConfigError(where, "backend", f"is {backend!r}", BACKENDS)
    if address is None:
        pass
    elif backend != "ray":
        raise ConfigError(where, "address", f"is {address!r} with backend {backend!r}",
                          "an address only with backend 'ray'")
    elif not isinstance(address, str) or not (address == "auto" or ((m := _ADDRESS.match(address))
                                                                      and 1 <= int(m.group(4)) <= 65535)):
        raise ConfigError(where, "address", f"is {address!r}", ADDRESS_FORMS)
    if backend == "ray":
        try:
            import_ray()
        except UserError as e:
            raise UserError(f"{where}: {e}") from None


class CellResult(NamedTuple):
    """What a task returns to the driver."""

    row: dict[str, Any]
    """The cell's row (what ``child`` returned)."""
    files: dict[str, bytes]
    """The cell's files, path relative to the experiment folder -> content; the cell file last."""
    shared: bool
    """The task ran in the driver's folder (shared filesystem) rather than a temporary one."""
    node: str
    """The host name of the node that ran it."""


def cell_files(out: Path, name: str) -> list[Path]:
    """The files of cell ``name`` under ``out``, relative: ``*/{name}/**`` (superseded checkpoints left out),
    then ``cells/{name}.json``."""
    found: list[Path] = []
    for top in sorted(p for p in out.iterdir() if p.is_dir() and p.name != "cells"):
        root = top / name
        if not root.is_dir():
            continue
        skip: set[Path] = set()
        for ptr in root.rglob("checkpoints/latest.json"):
            latest = latest_checkpoint(ptr.parent.parent)
            keep = {ptr} | ({latest[1]} if latest is not None else set())
            skip |= {p for p in ptr.parent.glob("*.pt") if p not in keep}
        found += [p.relative_to(out) for p in sorted(root.rglob("*")) if p.is_file() and p not in skip]
    cell = out / "cells" / f"{name}.json"
    if cell.is_file():
        found.append(cell.relative_to(out))
    return found


def _reads_token(out: Path, token: str) -> bool:
    try:
        return (out / TOKEN_FILE).read_text().strip() == token
    except OSError:
        return False


def _task(child: Callable[..., dict[str, Any]], child_args: tuple, out_at: int, token: str, version: str,
          name: str, cell: tuple) -> CellResult:
    """One cell on a Ray worker: in the driver's folder when it is reachable here, else in a temporary one."""
    import cps_lirl  # lazy: the version installed where this runs (a Ray worker's node)

    node = socket.gethostname()
    if cps_lirl.__version__ != version:
        raise UserError(f"node {node} has cps-lirl {cps_lirl.__version__}, the driver {version} "
                        "(install the same version on every node)")
    out = Path(child_args[out_at])
    shared = _reads_token(out, token)
    where = out if shared else Path(tempfile.mkdtemp(prefix="cps-lirl-cell-"))
    args = list(child_args)
    args[out_at] = str(where)
    try:
        row = child(*args, *cell)
        files = {str(rel): (where / rel).read_bytes() for rel in cell_files(where, name)}
    except UserError as e:
        raise UserError(str(e)) from None  # a ConfigError's own __init__ does not survive pickling
    finally:
        if not shared:
            shutil.rmtree(where, ignore_errors=True)
    return CellResult(row, files, shared, node)


def write_missing(out: Path, files: dict[str, bytes]) -> list[Path]:
    """Write each file of a task's result that ``out`` does not have (atomically, in the given order)."""
    written = []
    for rel, data in files.items():
        r = Path(rel)
        if r.is_absolute() or ".." in r.parts:
            raise UserError(f"backend 'ray': a task returned the file {rel!r}, outside the experiment folder")
        p = out / r
        if not p.exists():
            written.append(atomic_write_bytes(p, data))
    return written


def _failure(ray: Any, cell: str, e: BaseException) -> UserError:
    """A failed task as one line naming the cell (the worker's traceback in the debug log)."""
    cause = getattr(e, "cause", None) if isinstance(e, ray.exceptions.RayTaskError) else None
    log.debug("cell %s failed on a Ray worker:\n%s", cell, e)
    if isinstance(cause, UserError):
        return UserError(f"cell {cell}: {cause}")
    what = cause if cause is not None else e
    text = (str(what).strip().splitlines() or [""])[0]
    hint = " (cps-lirl is not installed on that node)" if "No module named 'cps_lirl'" in str(e) else ""
    return UserError(f"cell {cell} failed on a Ray worker: {type(what).__name__}: {text}{hint} (-v: its traceback)")


def _check_reachable(address: str, timeout: float = 10.0) -> None:
    """A TCP connection to ``HOST:PORT`` opens (else Ray's own client retries for minutes): one line if not."""
    m = _ADDRESS.match(address)
    if m is None:
        return
    host, port = m.group(2).strip("[]"), int(m.group(4))
    try:
        socket.create_connection((host, port), timeout=timeout).close()
    except OSError as e:
        raise UserError(f"backend 'ray': cannot reach the Ray cluster at {address!r} ({e.strerror or e}); "
                        "is its head running (ray start --head) and the port open?") from None


def _init(ray: Any, address: str | None, jobs: int) -> bool:
    """Connect to (or start) Ray; True where this call started it (and so shuts it down)."""
    if ray.is_initialized():
        return False
    if address is not None:
        _check_reachable(address)
    try:
        if address is None:
            ray.init(address="local", num_cpus=jobs, include_dashboard=False)
        else:
            ray.init(address=address)
    except (ConnectionError, RuntimeError, ValueError, TimeoutError) as e:
        first = (str(e).strip().splitlines() or [""])[0]
        what = "start a local Ray instance" if address is None else f"connect to the Ray cluster at {address!r}"
        raise UserError(f"backend 'ray': cannot {what} ({type(e).__name__}: {first})") from None
    return True


def run_cells_ray(todo: Sequence[tuple], jobs: int, child: Callable[..., dict[str, Any]], child_args: tuple,
                  done: Callable[[dict[str, Any]], None], *, out: str | Path, name: Callable[..., str],
                  address: str | None = None) -> None:
    """Run every cell of ``todo`` as a Ray task ``child(*child_args, *cell)``; ``done(row)`` as each finishes.

    ``child_args`` holds the experiment folder as ``str(out)`` (replaced on a node without it by a temporary
    folder); ``name(*cell)`` is the cell's name (its files: :func:`cell_files`). The first failing cell raises
    a one-line :class:`UserError` naming it, and the tasks not yet finished are cancelled, as on Ctrl-C.
    """
    if not todo:
        return
    ray = import_ray()
    import cps_lirl  # lazy: the version installed where this runs (a Ray worker's node)

    out = Path(out)
    try:
        out_at = list(child_args).index(str(out))
    except ValueError:
        raise ValueError(f"run_cells_ray: child_args {child_args!r} do not hold the experiment folder "
                         f"{str(out)!r}") from None
    args = list(child_args)
    args[out_at] = str(out.resolve())  # the same folder from a worker's working directory
    token = secrets.token_hex(16)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / TOKEN_FILE, token + "\n")
    started = False
    pending: list[Any] = []
    try:
        started = _init(ray, address, jobs)
        task = ray.remote(num_cpus=1)(_task)
        refs = {task.remote(child, tuple(args), out_at, token, cps_lirl.__version__, name(*c), c): c for c in todo}
        pending = list(refs)
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)  # report each cell as it ends
            for r in ready:
                cell = name(*refs[r])
                try:
                    res: CellResult = ray.get(r)
                except ray.exceptions.RayError as e:
                    raise _failure(ray, cell, e) from None
                write_missing(out, res.files)
                if not res.shared:
                    log.debug("cell %s ran on %s without the shared folder; %d files copied back", cell, res.node,
                              len(res.files))
                done(res.row)
    except BaseException:
        for r in pending:
            ray.cancel(r)
        raise
    finally:
        if _reads_token(out, token):
            (out / TOKEN_FILE).unlink(missing_ok=True)
        if started:
            ray.shutdown()


__all__ = ["BACKENDS", "CellResult", "cell_files", "check_backend", "import_ray", "run_cells_ray", "write_missing"]
