"""A run directory is checked before use: its config against the scenario files it was trained on.

``config.json`` records ``scenario_hash``: the sha256 of every file that defines the run's scenario (the
scenario file of an assembly line or an EV station; SUMO's net, route and additional files of a traffic
scenario; the pilot file a generated ``assembly/elevator-<N>`` is made from) and one hash over them all.
:func:`check_scenario` recomputes it when a run is evaluated or resumed: a file that changed since
training is one line naming the run's ``config.json``, the field and the file. A run written before
this check has no hash: it is used with a logged warning.

The folder's checkpoints are ``checkpoints/ep{N:06d}.pt`` with ``checkpoints/latest.json`` pointing at
the newest (:class:`CheckpointWriter` and :func:`write_checkpoint`, :func:`latest_checkpoint`); its CSV files are
read by :func:`iter_rows`.
"""

from __future__ import annotations

import csv
import hashlib
import json
import logging
import re
import threading
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterator

from cps_lirl.errors import UserError
from cps_lirl.io import atomic_write_bytes, atomic_write_json
from cps_lirl.paths import scenarios_dir
from cps_lirl.registry import SCENARIOS, ScenarioRegistry

if TYPE_CHECKING:
    from cps_lirl.agents.base import Agent

log = logging.getLogger(__name__)

#: keyword options of a scenario's env that name the files defining it
TRAFFIC_FILES = ("net", "routes", "additional")


def _traffic_path(p: str | Path) -> Path:
    """Where the traffic env reads ``p`` (as ``cps_lirl.domains.traffic.env``: as given if it exists, else
    under ``scenarios/``)."""
    p = Path(p)
    return p if p.is_absolute() or p.exists() else scenarios_dir() / p


def _scenario_path(name: str) -> Path | None:
    """The JSON file an assembly or evgrid env reads for scenario ``name`` (a path, a shipped file, or the
    elevator pilot a generated ``assembly/elevator-<N>`` is made from)."""
    p = Path(name)
    if p.suffix == ".json" and p.is_file():
        return p
    shipped = scenarios_dir() / f"{name}.json"
    if shipped.is_file():
        return shipped
    if ScenarioRegistry.ELEVATOR.match(name):
        return scenarios_dir() / "assembly" / "elevator-pilot.json"
    return None


def scenario_files(scenario: str, env_options: dict[str, Any] | None = None) -> dict[str, Path]:
    """The files that define ``scenario`` built with ``env_options``, by role (``scenario``, ``net``, ...)."""
    e = SCENARIOS.entry(scenario)
    kw = {**e.kwargs, **(env_options or {})}
    files: dict[str, Path] = {}
    for role in TRAFFIC_FILES:
        if kw.get(role):
            files[role] = _traffic_path(kw[role])
    sc = kw.get("scenario")
    if isinstance(sc, (str, Path)):
        p = _scenario_path(str(sc))
        if p is not None:
            files["scenario"] = p
    return files


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with path.open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _shown(path: Path) -> str:
    try:
        return str(Path("scenarios") / path.resolve().relative_to(scenarios_dir().resolve()))
    except ValueError:
        return str(path)


def scenario_hash(scenario: str, env_options: dict[str, Any] | None = None) -> dict[str, Any]:
    """``{"sha256": one hash over every file, "files": {role: {"path", "sha256"}}}`` of a scenario (files that
    do not exist are left out: the env names them when it is built)."""
    files = {role: {"path": _shown(p), "sha256": _sha256(p)}
             for role, p in sorted(scenario_files(scenario, env_options).items()) if p.is_file()}
    total = hashlib.sha256("".join(f"{role}={f['sha256']}\n" for role, f in files.items()).encode()).hexdigest()
    return {"sha256": total, "files": files}


def check_scenario(config_path: Path, scenario: str, env_options: dict[str, Any], saved: Any) -> None:
    """The scenario files of a run are those it was trained on (``saved``: config.json's ``scenario_hash``)."""
    if saved is None:
        log.warning("%s: no scenario_hash (a run from before scenario hashes); the scenario files are not checked",
                    config_path)
        return
    if not isinstance(saved, dict) or not isinstance(saved.get("files"), dict):
        raise UserError(f"{config_path}: field 'scenario_hash' is {saved!r}, not a record of sha256 hashes")
    now = scenario_hash(scenario, env_options)
    if now["sha256"] == saved.get("sha256"):
        return
    for role in sorted(set(now["files"]) | set(saved["files"])):
        a, b = saved["files"].get(role), now["files"].get(role)
        if a is None or b is None or a.get("sha256") != b.get("sha256"):
            was = f"sha256 {str(a.get('sha256'))[:12]} ({a.get('path')})" if isinstance(a, dict) else "no such file"
            is_ = f"sha256 {b['sha256'][:12]} ({b['path']})" if b is not None else "no such file"
            raise UserError(f"{config_path}: field 'scenario_hash.files.{role}' does not match scenario {scenario!r}: "
                            f"trained on {was}, now {is_} (the scenario changed since training; restore it or "
                            "train again)")
    raise UserError(f"{config_path}: field 'scenario_hash.sha256' does not match scenario {scenario!r}")


#: a checkpoint's file name, ``ep{N:06d}.pt``
_CHECKPOINT = re.compile(r"ep(\d+)\.pt")


def is_run_dir(path: Path) -> bool:
    return (path / "config.json").is_file() and (path / "checkpoints").is_dir()


def latest_checkpoint(run_dir: Path) -> tuple[int, Path] | None:
    ptr = run_dir / "checkpoints" / "latest.json"
    if not ptr.is_file():
        return None
    try:
        d = json.loads(ptr.read_text())
        done, name = int(d["episodes_done"]), str(d["file"])
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise UserError(f"{ptr}: not a checkpoint pointer ({type(e).__name__}: {e})") from None
    if Path(name).name != name or not name.endswith(".pt"):
        raise UserError(f"{ptr}: field 'file' is {name!r}, not the name of a .pt file in checkpoints/")
    return done, run_dir / "checkpoints" / name


def write_checkpoint(run_dir: Path, data: bytes, episodes_done: int, keep: int = 0) -> Path:
    """Write ``data`` (:meth:`Agent.checkpoint_bytes`) as ``checkpoints/ep{episodes_done:06d}.pt``, point
    ``latest.json`` at it, then (``keep`` > 0) remove the older ``ep*.pt`` beyond the newest ``keep`` (by episode
    number; the one just written is never removed). Each file is written atomically (fsync, then rename), so
    ``latest.json`` always names a complete checkpoint."""
    name = f"ep{episodes_done:06d}.pt"
    folder = run_dir / "checkpoints"
    path = folder / name
    atomic_write_bytes(path, data)
    atomic_write_json(folder / "latest.json", {"episodes_done": episodes_done, "file": name})
    if keep > 0:
        found = sorted((int(m.group(1)), p) for p in folder.glob("ep*.pt") if (m := _CHECKPOINT.fullmatch(p.name)))
        for _, old in found[:-keep]:
            if old != path:
                old.unlink(missing_ok=True)
    return path


class CheckpointWriter:
    """Checkpoints written beside the training: the agent is serialised in the caller's thread (the state at that
    episode, exactly), and the file is written, synced and renamed in a background thread while training goes on.

    A DDPG checkpoint holds the replay buffer (189 MB at J100R5); writing and syncing it took 1-3 s of a run's time
    every ``checkpoint_every`` episodes, most of it waiting for the disk. At most one write is in flight: the next
    :meth:`save` (and :meth:`wait`, and leaving the ``with`` block) waits for it, and an error of the write is
    raised there. A process killed mid-write leaves ``latest.json`` on the previous checkpoint, which is kept until
    the new one is complete.
    """

    def __init__(self, run_dir: Path, keep: int = 0) -> None:
        self.run_dir, self.keep = run_dir, keep
        self._thread: threading.Thread | None = None
        self._error: BaseException | None = None

    def save(self, agent: Agent, episodes_done: int) -> None:
        self.wait()
        data = agent.checkpoint_bytes()
        self._thread = threading.Thread(target=self._write, args=(data, episodes_done),
                                        name=f"checkpoint-{episodes_done}")
        self._thread.start()

    def _write(self, data: bytes, episodes_done: int) -> None:
        try:
            write_checkpoint(self.run_dir, data, episodes_done, self.keep)
        except BaseException as e:  # raised in the training thread by wait()
            self._error = e

    def wait(self) -> None:
        """Wait for the write in flight; raise its error, if any."""
        if self._thread is not None:
            self._thread.join()
            self._thread = None
        if self._error is not None:
            err, self._error = self._error, None
            raise err

    def __enter__(self) -> "CheckpointWriter":
        return self

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
        if exc_type is None:
            self.wait()
        elif self._thread is not None:  # the body's error goes on; the write still finishes
            self._thread.join()
            self._thread = None


def iter_rows(path: Path) -> Iterator[dict[str, str]]:
    with path.open() as f:
        yield from csv.DictReader(f)


__all__ = ["CheckpointWriter", "check_scenario", "is_run_dir", "iter_rows", "latest_checkpoint", "scenario_files",
           "scenario_hash", "write_checkpoint"]
