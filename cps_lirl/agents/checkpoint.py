"""Checkpoints are data, not code.

A checkpoint (``final.pt``, ``best.pt``, ``checkpoints/ep*.pt``) is a ``torch.save`` of a dict that holds
only tensors, numbers, strings, lists and dicts, and it is read with ``torch.load(weights_only=True)``,
which builds nothing else. Its fields (format :data:`FORMAT`):

* ``format``: ``"cps-lirl-checkpoint/2"``;
* ``agent``: the agent's name (``lirl-ddpg``, ...); ``config``: the agent's config as JSON text;
* ``rng``: the agent's numpy generator state as JSON text (PCG64's 128-bit integers fit no tensor dtype);
* ``steps``: environment steps seen;
* ``state``: the agent's ``state_dict()``: network and optimiser state dicts (tensors and numbers), the
  replay buffer as tensors, torch generator states as uint8 tensors, pending trajectories as tensors
  (:func:`encode_pending`, :func:`decode_pending`).

Reading (:func:`read_checkpoint`) refuses, in one line naming the file and nothing run
(:class:`~cps_lirl.errors.UserError`, exit status 2 in the CLI): a file that would need unpickling any
other object, a file that is not a checkpoint, a checkpoint of another agent; :func:`check_state` then
compares every tensor with the shape the agent built from the run's config needs.

Checkpoints written before format 2 (format 1: numpy arrays, the generator state as a dict, PPO's pending
trajectories as ``Transition`` tuples) are read with only those classes allowed besides the default
(:func:`_legacy_globals`: numpy's array reconstruction, dtypes and scalars, and ``Transition`` under the
name those files give it, ``cps_lirl.agents.base.Transition``; none of which runs code), so they still
load; :func:`upgrade_checkpoint` (``cps-lirl upgrade-checkpoint FILE``) rewrites one in format 2.
"""

from __future__ import annotations

import io
import json
import logging
import pickle
import re
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import torch

from cps_lirl.agents.transition import Transition
from cps_lirl.errors import UserError
from cps_lirl.io import atomic_write_bytes

log = logging.getLogger(__name__)

FORMAT = "cps-lirl-checkpoint/2"


def _legacy_globals() -> list[Any]:
    """Classes a format-1 checkpoint needs (numpy arrays and ``Transition``): constructors that run no code."""
    from numpy._core import multiarray  # lazy: numpy-internal path (numpy 2's name), needed only for format-1 files

    out: list[Any] = [multiarray._reconstruct, np.ndarray, np.dtype, multiarray.scalar,
                      (Transition, "cps_lirl.agents.base.Transition"),
                      (multiarray._reconstruct, "numpy.core.multiarray._reconstruct"),
                      (multiarray.scalar, "numpy.core.multiarray.scalar")]
    out += [type(np.dtype(t)) for t in ("f2", "f4", "f8", "i1", "i2", "i4", "i8", "u1", "u2", "u4", "u8", "?")]
    return out


#: the refused global in torch's message (``Unsupported global: GLOBAL posix.system ...``)
_GLOBAL = re.compile(r"GLOBAL\s+([\w.]+)")


def _refused(path: Path, err: BaseException) -> UserError:
    text = str(err)
    m = _GLOBAL.search(text)
    if m:
        why = f"loading it would call {m.group(1)}"
    else:  # torch's reason after its long preamble (an opcode it does not read, a byte that starts no pickle)
        tail = text.split("WeightsUnpickler error:")[-1].strip().splitlines()
        why = tail[0].strip() if tail and tail[0].strip() else type(err).__name__
    return UserError(f"{path}: refused: not a checkpoint of tensors, numbers, strings, lists and dicts ({why}); "
                     "nothing in it was run. cps-lirl's own checkpoints of every version load as they are "
                     "('cps-lirl upgrade-checkpoint FILE' rewrites an old one in the current format)")


def _torch_load(path: Path, legacy: bool) -> Any:
    with warnings.catch_warnings():  # torch warns about a foreign file's pickle protocol before refusing it
        warnings.simplefilter("ignore", UserWarning)
        if not legacy:
            return torch.load(path, map_location="cpu", weights_only=True)
        with torch.serialization.safe_globals(_legacy_globals()):
            return torch.load(path, map_location="cpu", weights_only=True)


def load_file(path: str | Path) -> tuple[dict[str, Any], bool]:
    """The checkpoint dict in ``path`` and whether it is format 1 (numpy arrays), never unpickling code."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: checkpoint not found")
    try:
        try:
            ck = _torch_load(path, legacy=False)
        except pickle.UnpicklingError:
            ck = _torch_load(path, legacy=True)
    except pickle.UnpicklingError as e:
        raise _refused(path, e) from None
    except (RuntimeError, EOFError, OSError, ValueError) as e:  # not a torch file, truncated, ...
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise UserError(f"{path}: not a readable checkpoint ({first})") from None
    if not isinstance(ck, dict) or "state" not in ck or not isinstance(ck.get("state"), dict):
        raise UserError(f"{path}: not a cps-lirl checkpoint (no field 'state' holding the agent's state)")
    if ck.get("format", None) not in (FORMAT, None):
        raise UserError(f"{path}: field 'format' is {ck.get('format')!r}; this cps-lirl reads {FORMAT!r}")
    return ck, "format" not in ck


def to_tensors(obj: Any) -> Any:
    """numpy arrays and numpy scalars in ``obj`` (dicts, lists, tuples) as tensors and Python numbers."""
    if isinstance(obj, np.ndarray):
        return torch.from_numpy(np.array(obj, copy=True))
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, dict):
        return {k: to_tensors(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [to_tensors(v) for v in obj]
    if isinstance(obj, tuple) and not hasattr(obj, "_fields"):
        return tuple(to_tensors(v) for v in obj)
    return obj


def as_numpy(x: Any, dtype: Any = None) -> np.ndarray:
    """A tensor or array-like as a numpy array (a copy; ``dtype`` when given)."""
    if isinstance(x, torch.Tensor):
        x = x.detach().cpu().numpy()
    return np.array(x, dtype=dtype, copy=True)


def encode_rng(gen: np.random.Generator) -> str:
    return json.dumps(gen.bit_generator.state)


def decode_rng(path: Path, gen: np.random.Generator, value: Any) -> None:
    try:
        gen.bit_generator.state = json.loads(value) if isinstance(value, str) else value
    except (TypeError, ValueError, KeyError) as e:
        raise UserError(f"{path}: field 'rng' is not a {type(gen.bit_generator).__name__} state ({e})") from None


#: per-transition fields of pending trajectories in a checkpoint (stacked over every transition)
_ROWS = ("obs", "latent", "next_obs", "executed")


def _key_out(key: Any) -> str:
    return json.dumps(key)


def _key_in(text: str) -> Any:
    def tup(x: Any) -> Any:
        return tuple(tup(v) for v in x) if isinstance(x, list) else x
    return tup(json.loads(text))


def encode_pending(streams: dict[Any, list[Transition]], ready: list[list[Transition]], n: int, obs_dim: int,
                   act_dim: int) -> dict[str, Any]:
    """Trajectories not yet learned from, as tensors: every transition's fields stacked (``ready`` ones first,
    then one per stream, in order), their ``lengths``, and the streams' ids as JSON text."""
    trajs = [*ready, *streams.values()]
    flat = [t for traj in trajs for t in traj]
    dims = {"obs": obs_dim, "next_obs": obs_dim, "latent": act_dim, "executed": act_dim}
    out: dict[str, Any] = {"n": int(n), "n_ready": len(ready), "keys": [_key_out(k) for k in streams],
                           "lengths": torch.tensor([len(traj) for traj in trajs], dtype=torch.int64)}
    for k in _ROWS:
        if not flat:
            out[k] = torch.zeros((0, dims[k]), dtype=torch.float32)
            continue
        rows = [getattr(t, k) if getattr(t, k) is not None else np.zeros(dims[k], np.float32) for t in flat]
        out[k] = torch.from_numpy(np.stack([np.asarray(r) for r in rows]))
    out["has_executed"] = torch.tensor([t.executed is not None for t in flat], dtype=torch.bool)
    out["reward"] = torch.tensor([float(t.reward) for t in flat], dtype=torch.float64)
    out["cost"] = torch.tensor([float(t.cost) for t in flat], dtype=torch.float64)
    out["terminated"] = torch.tensor([bool(t.terminated) for t in flat], dtype=torch.bool)
    out["truncated"] = torch.tensor([bool(t.truncated) for t in flat], dtype=torch.bool)
    return out


def decode_pending(p: dict[str, Any]) -> tuple[dict[Any, list[Transition]], list[list[Transition]], int]:
    """``(streams, ready, n)`` of :func:`encode_pending` (a format-1 dict of ``Transition`` lists passes)."""
    if "streams" in p:  # format 1, read with Transition allowed
        return ({k: [Transition(*t) for t in v] for k, v in p["streams"].items()},
                [[Transition(*t) for t in traj] for traj in p["ready"]], int(p["n"]))
    cols = {k: as_numpy(p[k]) for k in (*_ROWS, "has_executed", "reward", "cost", "terminated", "truncated")}
    trajs, i = [], 0
    for length in as_numpy(p["lengths"]).tolist():
        trajs.append([Transition(cols["obs"][j], cols["latent"][j], float(cols["reward"][j]), cols["next_obs"][j],
                                 bool(cols["terminated"][j]), bool(cols["truncated"][j]), float(cols["cost"][j]),
                                 cols["executed"][j] if cols["has_executed"][j] else None)
                      for j in range(i, i + int(length))])
        i += int(length)
    n_ready = int(p["n_ready"])
    keys = [_key_in(k) for k in p["keys"]]
    if len(keys) != len(trajs) - n_ready:
        raise ValueError(f"pending: {len(keys)} stream ids for {len(trajs) - n_ready} open trajectories")
    return dict(zip(keys, trajs[n_ready:])), trajs[:n_ready], int(p["n"])


def check_state(path: Path, need: Any, got: Any, field: str = "state") -> None:
    """Every tensor that the fresh agent's state ``need`` has, with its shape, in the checkpoint's ``got``.

    A tensor whose needed first dimension is 0 (a record of variable length: the replay buffer, pending
    trajectories) is checked on its other dimensions. Raises a one-line :class:`UserError` naming the field.
    """
    if isinstance(need, torch.Tensor):
        if not isinstance(got, torch.Tensor):
            raise UserError(f"{path}: field {field!r} is a {type(got).__name__}, not a tensor")
        ok = tuple(got.shape) == tuple(need.shape) or (
            need.dim() >= 1 and need.shape[0] == 0 and got.dim() == need.dim() and got.shape[1:] == need.shape[1:])
        if not ok:
            raise UserError(f"{path}: field {field!r} has shape {tuple(got.shape)}, the agent of this run needs "
                            f"{tuple(need.shape)} (a checkpoint of another scenario or agent config?)")
    elif isinstance(need, dict):
        if not isinstance(got, dict):
            raise UserError(f"{path}: field {field!r} is a {type(got).__name__}, not a dict")
        for k, v in need.items():
            if k not in got:
                raise UserError(f"{path}: field {field + '.' + str(k)!r} is missing (a checkpoint of another agent "
                                "or agent config?)")
            check_state(path, v, got[k], f"{field}.{k}")
    elif isinstance(need, (list, tuple)) and field.endswith("param_groups"):
        if not isinstance(got, (list, tuple)) or len(got) != len(need):
            raise UserError(f"{path}: field {field!r} does not match the agent's optimiser")
        for i, (a, b) in enumerate(zip(need, got)):
            if len(a.get("params", ())) != len(b.get("params", ()) if isinstance(b, dict) else ()):
                raise UserError(f"{path}: field '{field}.{i}.params' does not match the agent's optimiser")


def check_optimisers(path: Path, agent: Any) -> None:
    """Each loaded optimiser's per-parameter state (Adam's moments) has its parameter's shape."""
    for name, opt in vars(agent).items():
        if not isinstance(opt, torch.optim.Optimizer):
            continue
        for g, group in enumerate(opt.param_groups):
            for i, p in enumerate(group["params"]):
                for k, v in opt.state.get(p, {}).items():
                    if isinstance(v, torch.Tensor) and v.dim() > 0 and v.shape != p.shape:
                        raise UserError(f"{path}: field 'state.{name}.state' entry {k!r} of parameter {i} (group {g}) "
                                        f"has shape {tuple(v.shape)}, its parameter {tuple(p.shape)}")


def read_checkpoint(path: str | Path, agent: Any) -> dict[str, Any]:
    """The checkpoint in ``path`` for ``agent`` (format 2; a format-1 file is upgraded in memory), checked."""
    path = Path(path)
    ck, legacy = load_file(path)
    if legacy:
        ck = _upgraded(path, ck, agent.name)
        log.warning("%s: checkpoint format 1 (before %s), read with numpy arrays allowed; "
                    "'cps-lirl upgrade-checkpoint %s' rewrites it", path, FORMAT, path)
    name = ck.get("agent")
    if name != agent.name:
        raise UserError(f"{path}: field 'agent' is {name!r}, but this run's agent is {agent.name!r} "
                        "(a checkpoint of another run?)")
    check_state(path, agent.state_dict(), ck["state"])
    for key in ("rng", "steps"):
        if key not in ck:
            raise UserError(f"{path}: field {key!r} is missing (not a checkpoint written by cps-lirl)")
    return ck


def _upgraded(path: Path, ck: dict[str, Any], agent_name: str | None = None) -> dict[str, Any]:
    try:
        return upgrade(ck, agent_name)
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as e:
        raise UserError(f"{path}: an old-format checkpoint that cps-lirl did not write ({type(e).__name__}: {e})") \
            from None


def upgrade(ck: dict[str, Any], agent_name: str | None = None) -> dict[str, Any]:
    """A format-1 checkpoint dict in format 2 (numpy arrays as tensors, the generator state as JSON)."""
    st = dict(ck["state"])
    pend = st.get("pending")
    if isinstance(pend, dict) and "streams" in pend:  # PPO: its dims from the mean network and log_std
        obs_dim, act_dim = int(np.shape(st["mu"]["0.weight"])[1]), int(np.shape(st["log_std"])[0])
        st["pending"] = encode_pending(pend["streams"], pend["ready"], int(pend["n"]), obs_dim, act_dim)
    rng = ck.get("rng")
    return {"format": FORMAT, "agent": ck.get("agent", agent_name), "config": ck.get("config", "{}"),
            "rng": rng if isinstance(rng, str) else json.dumps(rng), "steps": int(ck.get("steps", 0)),
            "state": to_tensors(st)}


def upgrade_checkpoint(path: str | Path) -> bool:
    """Rewrite a format-1 checkpoint file in format 2 (atomically); False when it is format 2 already."""
    path = Path(path)
    ck, legacy = load_file(path)
    if not legacy:
        return False
    buf = io.BytesIO()
    torch.save(_upgraded(path, ck), buf)
    atomic_write_bytes(path, buf.getvalue())
    return True


__all__ = ["FORMAT", "as_numpy", "check_optimisers", "check_state", "decode_pending", "decode_rng", "encode_pending",
           "encode_rng", "load_file", "read_checkpoint", "to_tensors", "upgrade", "upgrade_checkpoint"]
