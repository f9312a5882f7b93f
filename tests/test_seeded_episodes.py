"""Seeded episodes of every domain are bit-identical to the stored fingerprints.

The fingerprints in ``tests/data/episode_hashes.json`` were recorded before the code moved into one
package per domain (issue 17); a refactor that changes a single bit of an observation, a reward, a
cost or an exported metric fails here. Regenerate them only for a change that is meant to alter
behaviour, and say so in the commit: ``python tests/test_seeded_episodes.py --write``.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
STORE = HERE / "data" / "episode_hashes.json"

#: (key, scenario, env options, projection mode, steps at most)
CASES = (
    ("assembly-J10R3-lirl", "assembly/J10R3", {}, "lirl", 10_000),
    ("assembly-J10R3-raw", "assembly/J10R3", {}, "raw", 10_000),
    ("assembly-elevator-pilot", "assembly/elevator-pilot", {}, "lirl", 10_000),
    ("evgrid-default", "evgrid/default", {"horizon": 96}, "lirl", 10_000),
    ("evgrid-default-raw", "evgrid/default", {"horizon": 48}, "raw", 10_000),
    ("traffic-grid3x5", "traffic/grid3x5", {"horizon": 300}, "lirl", 10_000),
    ("traffic-grid3x5-raw", "traffic/grid3x5", {"horizon": 600}, "raw", 10_000),
    ("traffic-spider", "traffic/spider", {"horizon": 600}, "lirl", 10_000),
)


def _feed(h: "hashlib._Hash", obj) -> None:
    """Hash an observation / info structure exactly (arrays by dtype, shape and bytes)."""
    if isinstance(obj, dict):
        for k in sorted(obj, key=str):
            h.update(str(k).encode())
            _feed(h, obj[k])
    elif isinstance(obj, (list, tuple)):
        h.update(b"[")
        for v in obj:
            _feed(h, v)
        h.update(b"]")
    elif isinstance(obj, np.ndarray):
        h.update(str(obj.dtype).encode() + str(obj.shape).encode())
        h.update(np.ascontiguousarray(obj).tobytes())
    elif isinstance(obj, (bool, np.bool_)):
        h.update(b"T" if obj else b"F")
    elif isinstance(obj, (int, np.integer)):
        h.update(b"i" + str(int(obj)).encode())
    elif isinstance(obj, (float, np.floating)):
        h.update(b"f" + np.float64(obj).tobytes())
    elif obj is None or isinstance(obj, str):
        h.update(repr(obj).encode())
    else:  # objects in info (projection results): their repr is not part of the contract
        h.update(type(obj).__name__.encode())


#: info keys whose values are timings or object handles, not behaviour
VOLATILE = ("time", "seconds", "projection", "solve", "wall")


def _stable(info: dict) -> dict:
    return {k: v for k, v in info.items() if not any(t in str(k) for t in VOLATILE)}


def fingerprint(scenario: str, options: dict, mode: str, max_steps: int, seed: int = 3) -> str:
    import cps_lirl

    env = cps_lirl.make(scenario, projection=mode, **options)
    h = hashlib.sha256()
    rng = np.random.default_rng(seed)
    if hasattr(env, "possible_agents"):  # PettingZoo
        obs, infos = env.reset(seed=seed)
        _feed(h, obs)
        steps = 0
        while env.agents and steps < max_steps:
            acts = {a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents}
            obs, rew, term, trunc, infos = env.step(acts)
            _feed(h, [obs, rew, term, trunc, {a: _stable(i) for a, i in infos.items()}])
            steps += 1
    else:
        obs, info = env.reset(seed=seed)
        _feed(h, [obs, _stable(info)])
        for _ in range(max_steps):
            a = rng.uniform(-1, 1, env.action_space.shape).astype(np.float32)
            obs, rew, term, trunc, info = env.step(a)
            _feed(h, [obs, float(rew), term, trunc, _stable(info)])
            if term or trunc:
                break
    env.close()
    return h.hexdigest()


def _case_params():
    out = []
    for key, scen, opts, mode, n in CASES:
        marks = []
        if scen.startswith("traffic"):
            marks.append(pytest.mark.skipif(not _has_sumo(), reason="SUMO extra not installed"))
        out.append(pytest.param(key, scen, opts, mode, n, id=key, marks=marks))
    return out


def _has_sumo() -> bool:
    try:
        import libsumo  # noqa: F401
    except ImportError:
        return False
    return True


@pytest.mark.parametrize("key,scenario,options,mode,max_steps", _case_params())
def test_seeded_episode_is_bit_identical(key, scenario, options, mode, max_steps):
    stored = json.loads(STORE.read_text())
    assert fingerprint(scenario, options, mode, max_steps) == stored[key], (
        f"{key}: a seeded episode changed; if that is intended, regenerate with "
        f"`python tests/test_seeded_episodes.py --write` and say why in the commit")


if __name__ == "__main__":
    if "--write" not in sys.argv:
        raise SystemExit("usage: python tests/test_seeded_episodes.py --write")
    result = {key: fingerprint(s, o, m, n) for key, s, o, m, n in CASES}
    STORE.parent.mkdir(exist_ok=True)
    STORE.write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps(result, indent=1))
