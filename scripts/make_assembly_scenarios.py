"""Generate the assembly scenario files and their normalisation statistics.

Usage::

    python scripts/make_assembly_scenarios.py [--only J10R3 ...] [--episodes N]

Writes ``scenarios/assembly/<name>.json``. The layout (poses, payloads, workcells) is written out
below; the normalisation statistics (mean and standard deviation of makespan [s] and energy [J])
come from random feasible rollouts: the ``random`` policy (uniform latent through the projection,
trajectories decoded over the whole box, ``trajectory_decode="box"``, so the scale does not depend on
how a method decodes its latent) with seeds ``0..episodes-1``, on the scenario's own physics. Re-run it after changing the physics
or the layout; the files record how their statistics were made.
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path


from cps_lirl.domains.assembly.env import rollout_statistics
from cps_lirl.io import atomic_write_json

HOME = [0.0, -1.571, 1.571, -1.571, -1.571, 0.0]
# Each operation fetches its part at "pick" (approach, unloaded) and brings it to "goal" (transfer,
# carrying payload_kg). Joint configurations [rad] of a UR arm around one assembly fixture.
OPERATIONS = [
    {"name": "place bottom shell", "pick": [1.2, -1.0, 1.3, -1.9, -1.571, 0.3],
     "goal": [0.0, -1.2, 1.5, -1.9, -1.571, 0.0], "payload_kg": 1.5},
    {"name": "small gear assembling", "pick": [-0.9, -1.1, 1.6, -2.0, -1.571, -0.5],
     "goal": [0.05, -1.15, 1.45, -1.85, -1.571, 0.4], "payload_kg": 0.4},
    {"name": "large gear assembling", "pick": [-1.4, -1.3, 1.8, -2.0, -1.571, 0.6],
     "goal": [-0.05, -1.15, 1.45, -1.85, -1.571, -0.4], "payload_kg": 1.0},
    {"name": "top shell", "pick": [1.6, -0.9, 1.1, -1.8, -1.571, 1.0],
     "goal": [0.0, -1.25, 1.5, -1.85, -1.571, 0.2], "payload_kg": 1.3},
    {"name": "move reducer to buffer", "pick": [0.0, -1.3, 1.55, -1.85, -1.571, 0.0],
     "goal": [2.2, -0.8, 0.9, -1.6, -1.571, 0.0], "payload_kg": 3.5},
]
CELLS = {  # robot model and speed override of each workcell
    "J10R3": [("ur5", 1.0), ("ur5", 1.0), ("ur5", 0.8)],
    "J20R3": [("ur5", 1.0), ("ur5", 1.0), ("ur5", 0.8)],
    "J50R5": [("ur5", 1.0), ("ur5", 1.0), ("ur5", 0.8), ("ur5", 0.8), ("ur10", 1.0)],
    "J100R5": [("ur5", 1.0), ("ur5", 1.0), ("ur5", 0.8), ("ur10", 1.0), ("ur10", 0.8)],
}
JOBS = {"J10R3": 10, "J20R3": 20, "J50R5": 50, "J100R5": 100}
EPISODES = {"J10R3": 200, "J20R3": 200, "J50R5": 100, "J100R5": 50}


def layout(name: str) -> dict:
    return {
        "name": f"assembly/{name}",
        "description": f"reducer assembly, {JOBS[name]} jobs x {len(CELLS[name])} robot workcells, 5 operations per reducer",
        "jobs": JOBS[name],
        "operations": OPERATIONS,
        "workcells": [{"robot": r, "home": HOME, "eligible_ops": [0, 1, 2, 3, 4], "velocity_scale": v} for r, v in CELLS[name]],
        "robot": {"accel_limits": [6.0] * 6, "duration_ratio": 4.0},
        "motor": {},
        "alpha": 0.5,
    }


def statistics(data: dict, episodes: int) -> dict:
    return rollout_statistics(data, episodes)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="*", default=list(JOBS))
    ap.add_argument("--episodes", type=int, default=None)
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "scenarios" / "assembly")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    for name in args.only:
        data = layout(name)
        data["normalisation"] = statistics(data, args.episodes or EPISODES[name])
        path = atomic_write_json(args.out / f"{name}.json", data)
        logging.info("%s: %s", path, data["normalisation"])


if __name__ == "__main__":
    main()
