"""Generate the elevator door-header scenario files and their normalisation statistics.

Usage::

    python scripts/make_elevator_scenarios.py [--jobs 5 20] [--episodes N]

Writes ``scenarios/assembly/elevator-pilot.json`` (the 5-workpiece pilot order) and
``scenarios/assembly/elevator-<N>.json`` for every other ``--jobs`` entry. The line definition
(below) is the pilot's; a larger order is the same line with more workpieces. The registry also
accepts ``assembly/elevator-<N>`` for any N >= 1 without a file: it builds it from the pilot file the
same way (:func:`cps_lirl.domains.assembly.env.elevator_scenario`), with statistics from fewer rollouts.

The plant (paper, field study): two parallel lines; each line has one hanging-plate workcell with
two industrial robots and one assembly machine; every workpiece needs O1 (tension-spring-bracket
assembly), O2 (door-lock assembly), O3 (hanging-plate transfer), in order, all on the line it was
assigned to (``"routing": "same_workcell"``). Our model of one operation (see
:class:`cps_lirl.domains.assembly.env.CellMotion`): both arms (UR10 from example-robot-data, mounted facing
each other across the machine's fixture, so arm B's base angles mirror arm A's) make their own
motion from where they stand: an unloaded approach to their part's pick pose, a loaded transfer to
its place pose at the fixture; then the machine works for ``machine_s`` seconds (pressing the
spring bracket, driving the door-lock screws, resetting the fixture). The operation lasts until
both arms have arrived and the machine step is done.

Machine steps and machine power are modelling assumptions (the paper gives neither): 10 s (press-fit
and rivet the spring bracket), 14 s (drive the door-lock screws) and 3 s (unclamp and reset the
fixture), at 500 W while the machine works. The steps were chosen so that one workpiece takes about
40 s on a line, the scale of the paper's pilot (132.1 s for three workpieces on a line); they are
the same for every schedule, so they shift every method's makespan and energy alike (the machine's
energy is reported apart, ``energy_machine``). The poses, payloads and machine numbers are written
out below.

The normalisation statistics (mean and standard deviation of makespan [s] and energy [J]) come from
random feasible rollouts: the ``random`` policy (uniform latent through the projection) with seeds
``0..episodes-1`` (:func:`cps_lirl.domains.assembly.env.rollout_statistics`, the same procedure as
``scripts/make_assembly_scenarios.py``).
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from cps_lirl.domains.assembly.env import rollout_statistics
from cps_lirl.io import atomic_write_json

HOME_A = [0.0, -1.571, 1.571, -1.571, -1.571, 0.0]
HOME_B = [0.0, -1.571, 1.571, -1.571, -1.571, 0.0]
# Joint configurations [rad] of the two UR10 arms of one hanging-plate workcell. Arm A fetches the
# heavier parts on the feeder side, arm B the small parts and the jig on the other side.
OPERATIONS = [
    {"name": "O1 tension-spring-bracket assembly", "machine_s": 10.0, "arms": [
        {"pick": [1.3, -1.1, 1.5, -2.0, -1.571, 0.3], "goal": [0.2, -1.25, 1.6, -1.9, -1.571, 0.0],
         "payload_kg": 0.8},   # arm A: the bracket from its feeder onto the plate
        {"pick": [-1.0, -1.0, 1.3, -1.9, -1.571, -0.4], "goal": [-0.2, -1.25, 1.6, -1.9, -1.571, 0.0],
         "payload_kg": 0.3},   # arm B: the tension spring from its magazine onto the bracket
    ]},
    {"name": "O2 door-lock assembly", "machine_s": 14.0, "arms": [
        {"pick": [-1.3, -1.2, 1.7, -2.0, -1.571, 0.5], "goal": [0.1, -1.2, 1.5, -1.85, -1.571, 0.2],
         "payload_kg": 1.6},   # arm A: the door lock from its rack into position
        {"pick": [-0.6, -1.1, 1.4, -1.9, -1.571, 0.0], "goal": [-0.1, -1.2, 1.5, -1.85, -1.571, -0.2],
         "payload_kg": 0.5},   # arm B: the lock cover plate and screws
    ]},
    {"name": "O3 hanging-plate transfer", "machine_s": 3.0, "arms": [
        {"pick": [0.0, -1.3, 1.6, -1.85, -1.571, 0.0], "goal": [2.0, -0.9, 1.0, -1.7, -1.571, 0.0],
         "payload_kg": 6.0},   # arm A: the assembled hanging plate to the outfeed conveyor
        {"pick": [-0.15, -1.3, 1.6, -1.85, -1.571, 0.0], "goal": [-1.6, -1.0, 1.2, -1.8, -1.571, 0.0],
         "payload_kg": 1.0},   # arm B: the locating jig back to its rack
    ]},
]
MACHINE_POWER_W = 500.0
EPISODES = 200


def line_definition(jobs: int) -> dict:
    """The elevator door-header scenario with ``jobs`` workpieces (5: the pilot order)."""
    name = "elevator-pilot" if jobs == 5 else f"elevator-{jobs}"
    cell = lambda i: {"name": f"line {i} hanging-plate workcell", "eligible_ops": [0, 1, 2],  # noqa: E731
                      "machine_power_w": MACHINE_POWER_W,
                      "arms": [{"robot": "ur10", "home": HOME_A, "velocity_scale": 1.0},
                               {"robot": "ur10", "home": HOME_B, "velocity_scale": 1.0}]}
    return {
        "name": f"assembly/{name}",
        "description": f"elevator door-header lines: {jobs} workpieces, 2 parallel lines x (2 UR10 + 1 assembly "
                       "machine), 3 operations per workpiece on its line",
        "jobs": jobs,
        "operations_per_job": 3,
        "routing": "same_workcell",
        "latent": "per_workcell",
        "operations": OPERATIONS,
        "workcells": [cell(0), cell(1)],
        "robot": {"accel_limits": [6.0] * 6, "duration_ratio": 4.0},
        "motor": {},
        "alpha": 0.5,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, nargs="*", default=[5, 20])
    ap.add_argument("--episodes", type=int, default=EPISODES)
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "scenarios" / "assembly")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    for jobs in args.jobs:
        data = line_definition(jobs)
        data["normalisation"] = rollout_statistics(data, args.episodes)
        path = atomic_write_json(args.out / f"{data['name'].split('/')[1]}.json", data)
        logging.info("%s: %s", path, data["normalisation"])


if __name__ == "__main__":
    main()
