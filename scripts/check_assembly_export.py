#!/usr/bin/env python
"""Check exported assembly schedules from their files alone, against the URDFs (an outside tool's view).

    python scripts/check_assembly_export.py DIR [DIR ...] [--urdf-dir D] [--json OUT]

Each DIR holds ``schedule.json`` and ``robot.json`` as ``cps-lirl evaluate --export`` (or a sweep's
``exports/<cell>``) writes them; a DIR without them is searched one level down (a sweep's ``exports``).
The script does not import cps_lirl: it reads the two files, loads every arm's URDF with Pinocchio and
re-evaluates every trajectory from its exported parameters. Checked:

* the schedule: every job has operations 0..K-1 once each, in order (an operation starts after the job's
  previous one ends), a workcell runs one operation at a time, every arm starts where it last stood (at
  home first), ``makespan`` is the last end and ``energy_ops`` the sum of the operations' energies;
* every arm motion: its two segments join ``q_start -> q_pick -> q_goal`` and their times add up to the
  motion's duration, which fits in the operation; the time scaling runs from rest at 0 to rest at 1;
  densely sampled (``--dense`` points per segment plus its knots), the joints stay within the URDF's
  position limits, the velocities within the URDF's limits times the arm's ``velocity_scale`` (and the
  exported ``velocity_limits`` are exactly those), the accelerations within ``acceleration_limits``; the
  exported samples agree with the re-evaluated trajectory;
* the joint torques of inverse dynamics (Pinocchio RNEA, the payload as a point mass at ``tool0`` while
  loaded) are reported against the URDF's effort limits (``effort_ratio``; above 1 is a failure).

Prints one JSON line per directory (``ok``, counts, the largest ratios, the first failures) and exits 1
if any directory fails.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from scipy.interpolate import BSpline

TOL_T = 1e-6  # s: times in the schedule
TOL_Q = 1e-9  # rad: pose continuity, segment joins
TOL_RATIO = 1e-9  # relative: limits
TOL_SAMPLE = 1e-6  # exported samples against the re-evaluated trajectory


class Arms:
    """The URDF models of ``robot.json``'s arms, loaded once per file."""

    def __init__(self, urdf_dirs: list[Path]) -> None:
        import pinocchio as pin

        self.pin = pin
        self.urdf_dirs = urdf_dirs
        self._models: dict[str, object] = {}

    def urdf(self, entry: dict) -> Path:
        p = Path(entry["urdf"])
        if p.is_file():
            return p
        for d in self.urdf_dirs:
            hits = sorted(d.rglob(entry["urdf_file"]))
            if hits:
                return hits[0]
        raise FileNotFoundError(f"robot.json: urdf {entry['urdf']!r} is missing; pass --urdf-dir with "
                                f"{entry['urdf_file']!r}")

    def model(self, entry: dict, payload: float):
        key = f"{self.urdf(entry)}|{payload}"
        if key not in self._models:
            pin = self.pin
            model = pin.buildModelFromUrdf(str(self.urdf(entry)))
            if payload > 0:
                if model.existFrame("tool0"):
                    frame = model.frames[model.getFrameId("tool0")]
                    joint, lever = frame.parentJoint, np.array(frame.placement.translation)
                else:
                    joint, lever = model.njoints - 1, np.zeros(3)
                model.inertias[joint] = model.inertias[joint] + pin.Inertia(payload, lever, np.zeros((3, 3)))
            self._models[key] = (model, model.createData())
        return self._models[key]


def _arm_entries(robot: dict) -> dict[tuple[int, int], dict]:
    out = {}
    for w in robot["workcells"]:
        arms = w.get("arms") or [{"arm": 0, **w}]
        for a in arms:
            out[(int(w["robot"]), int(a["arm"]))] = a
    return out


def _motions(op: dict) -> list[tuple[int, dict]]:
    if "arms" in op:
        return [(int(a["arm"]), a) for a in op["arms"]]
    return [(0, op)]


def check_motion(arms: Arms, entry: dict, mo: dict, start: float, dense: int, fail: list[str], where: str,
                 worst: dict[str, float]) -> float:
    """Check one arm motion; returns its duration (the sum of its segments' times)."""
    pin = arms.pin
    segs = mo["trajectory"]["segments"]
    joins = [(np.array(mo["q_start"]), np.array(mo["q_pick"])), (np.array(mo["q_pick"]), np.array(mo["q_goal"]))]
    if len(segs) != 2:
        fail.append(f"{where}: {len(segs)} segments, expected approach and transfer")
        return 0.0
    model0, _ = arms.model(entry, 0.0)
    lo, hi = np.array(model0.lowerPositionLimit), np.array(model0.upperPositionLimit)
    vmax = np.array(model0.velocityLimit) * float(entry["velocity_scale"])
    if "urdf_velocity_limits" in entry and not np.allclose(model0.velocityLimit, entry["urdf_velocity_limits"],
                                                            rtol=1e-12, atol=1e-12):
        fail.append(f"{where}: urdf_velocity_limits {entry['urdf_velocity_limits']} are not the URDF's")
    if not np.allclose(vmax, entry["velocity_limits"], rtol=1e-12, atol=1e-12):
        fail.append(f"{where}: velocity_limits {entry['velocity_limits']} are not the URDF's times velocity_scale")
    amax = np.array(entry["acceleration_limits"], dtype=float)
    effort = np.array(model0.effortLimit)
    t0 = start
    ts_all, q_all, qd_all = [], [], []
    for seg, (qa, qb) in zip(segs, joins):
        q_from, q_to = np.array(seg["q_from"]), np.array(seg["q_to"])
        if np.max(np.abs(q_from - qa)) > TOL_Q or np.max(np.abs(q_to - qb)) > TOL_Q:
            fail.append(f"{where}: segment {seg['name']} does not join q_start -> q_pick -> q_goal")
        T = float(seg["T"])
        if not T > 0:
            fail.append(f"{where}: segment {seg['name']} has T = {T}")
            continue
        knots, sigma = np.array(seg["knots"]), np.array(seg["sigma"])
        spl = BSpline(knots, sigma, 3)
        d1, d2 = spl.derivative(1), spl.derivative(2)
        if abs(spl(0.0)) > 1e-12 or abs(spl(1.0) - 1.0) > 1e-12 or abs(d1(0.0)) > 1e-9 or abs(d1(1.0)) > 1e-9:
            fail.append(f"{where}: segment {seg['name']}'s time scaling is not rest-to-rest from 0 to 1")
        tau = np.union1d(np.linspace(0.0, 1.0, dense), np.clip(knots, 0.0, 1.0))
        s, sd, sdd = spl(tau), d1(tau) / T, d2(tau) / T**2
        dq = q_to - q_from
        q = q_from + s[:, None] * dq
        qd = sd[:, None] * dq
        qdd = sdd[:, None] * dq
        if np.any(q < lo - 1e-12) or np.any(q > hi + 1e-12):
            fail.append(f"{where}: segment {seg['name']} leaves the URDF's joint position limits")
        vr = float(np.max(np.abs(qd) / vmax))
        ar = float(np.max(np.abs(qdd) / amax))
        model, data = arms.model(entry, float(seg["payload_kg"]))
        tq = np.array([pin.rnea(model, data, a, b, c) for a, b, c in zip(q, qd, qdd)])
        er = float(np.max(np.abs(tq) / effort))
        worst["vel_ratio"] = max(worst["vel_ratio"], vr)
        worst["acc_ratio"] = max(worst["acc_ratio"], ar)
        worst["effort_ratio"] = max(worst["effort_ratio"], er)
        if vr > 1 + TOL_RATIO:
            fail.append(f"{where}: segment {seg['name']} reaches {vr:.6f} of a velocity limit")
        if ar > 1 + TOL_RATIO:
            fail.append(f"{where}: segment {seg['name']} reaches {ar:.6f} of an acceleration limit")
        if er > 1 + TOL_RATIO:
            fail.append(f"{where}: segment {seg['name']} needs {er:.4f} of a joint's URDF effort limit")
        ts_all.append((t0, t0 + T, spl, d1, q_from, dq, T))
        t0 += T
    duration = t0 - start
    smp = mo.get("samples")
    if smp and ts_all:
        t = np.array(smp["t"])
        q_s, qd_s = np.array(smp["q"]), np.array(smp["qd"])
        for k, tk in enumerate(t):
            seg = next((x for x in ts_all if tk <= x[1] + 1e-12), ts_all[-1])
            a, b, spl, d1, q_from, dq, T = seg
            u = min(max((tk - a) / T, 0.0), 1.0)
            if np.max(np.abs(q_from + spl(u) * dq - q_s[k])) > TOL_SAMPLE or \
                    np.max(np.abs(d1(u) / T * dq - qd_s[k])) > TOL_SAMPLE:
                fail.append(f"{where}: the exported sample at t = {tk:.6f} is not on the trajectory")
                break
        worst["samples"] += len(t)
    return duration


def check_dir(d: Path, arms: Arms, dense: int) -> dict:
    sched = json.loads((d / "schedule.json").read_text())
    robot = json.loads((d / "robot.json").read_text())
    entries = _arm_entries(robot)
    ops = sched["operations"]
    fail: list[str] = []
    worst = {"vel_ratio": 0.0, "acc_ratio": 0.0, "effort_ratio": 0.0, "samples": 0}
    by_job: dict[int, dict[int, dict]] = {}
    for o in ops:
        if o["op"] in by_job.setdefault(o["job"], {}):
            fail.append(f"job {o['job']}: operation {o['op']} ran twice")
        by_job[o["job"]][o["op"]] = o
    k_ops = 1 + max(o["op"] for o in ops) if ops else 0
    for j, dj in sorted(by_job.items()):
        if sorted(dj) != list(range(k_ops)):
            fail.append(f"job {j}: operations {sorted(dj)}, expected 0..{k_ops - 1}")
        for k in range(1, k_ops):
            if k in dj and k - 1 in dj and dj[k]["start"] < dj[k - 1]["end"] - TOL_T:
                fail.append(f"job {j}: operation {k} starts before operation {k - 1} ends")
    cells = sorted({int(o["robot"]) for o in ops})
    for r in cells:
        seq = sorted((o for o in ops if o["robot"] == r), key=lambda o: o["start"])
        for a, b in zip(seq, seq[1:]):
            if b["start"] < a["end"] - TOL_T:
                fail.append(f"workcell {r}: jobs {a['job']} and {b['job']} overlap")
    last_q: dict[tuple[int, int], np.ndarray] = {}
    for o in sorted(ops, key=lambda o: o["start"]):
        where = f"job {o['job']} op {o['op']}"
        longest = 0.0
        for arm, mo in _motions(o):
            key = (int(o["robot"]), arm)
            entry = entries.get(key)
            if entry is None:
                fail.append(f"{where}: workcell {key[0]} arm {arm} is not in robot.json")
                continue
            q0 = last_q.get(key, np.array(entry["home"], dtype=float))
            if np.max(np.abs(np.array(mo["q_start"]) - q0)) > TOL_Q:
                fail.append(f"{where}: workcell {key[0]} arm {arm} does not start where it stood")
            last_q[key] = np.array(mo["q_goal"], dtype=float)
            dur = check_motion(arms, entry, mo, float(o["start"]), dense, fail, f"{where} arm {arm}", worst)
            if abs(dur - float(mo["motion_duration"])) > TOL_T:
                fail.append(f"{where} arm {arm}: segments take {dur:.9f} s, motion_duration {mo['motion_duration']}")
            longest = max(longest, dur)
        need = longest + (float(o["machine"]["duration"]) if "machine" in o else 0.0)
        if o["end"] - o["start"] < need - TOL_T and not o.get("interrupted", False):
            fail.append(f"{where}: lasts {o['end'] - o['start']:.6f} s, its motions need {need:.6f} s")
        if "energy_parts" in o and abs(sum(o["energy_parts"].values()) - o["energy"]) > 1e-6 * (1 + abs(o["energy"])):
            fail.append(f"{where}: energy_parts do not add up to energy")
    if ops and abs(sched["makespan"] - max(o["end"] for o in ops)) > TOL_T:
        fail.append(f"makespan {sched['makespan']} is not the last end {max(o['end'] for o in ops)}")
    e_ops = sum(o["energy"] for o in ops)
    if abs(e_ops - sched["energy_ops"]) > 1e-6 * (1 + abs(e_ops)):
        fail.append(f"energy_ops {sched['energy_ops']} is not the operations' sum {e_ops}")
    if abs(sched["energy_ops"] + sched["energy_holding"] - sched["energy"]) > 1e-6 * (1 + abs(sched["energy"])):
        fail.append("energy is not energy_ops + energy_holding")
    return {"dir": str(d), "ok": not fail, "scenario": sched.get("scenario"), "operations": len(ops),
            "jobs": len(by_job), "workcells": len(cells), **{k: round(v, 6) for k, v in worst.items()},
            "failures": len(fail), "first_failures": fail[:5]}


def export_dirs(paths: list[Path]) -> list[Path]:
    out = []
    for p in paths:
        if (p / "schedule.json").is_file():
            out.append(p)
        else:
            out += sorted(c for c in p.iterdir() if (c / "schedule.json").is_file())
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dirs", nargs="+", type=Path, help="export directories (or a folder of them)")
    ap.add_argument("--urdf-dir", type=Path, action="append", default=[],
                    help="where to look for a URDF whose recorded path is missing (by file name)")
    ap.add_argument("--dense", type=int, default=200, help="points per segment for the dense check (>= 2)")
    ap.add_argument("--json", type=Path, help="also write all results to this file")
    args = ap.parse_args(argv)
    if args.dense < 2:
        ap.error(f"--dense is {args.dense}; allowed: an integer >= 2")
    dirs = export_dirs(args.dirs)
    if not dirs:
        ap.error(f"no schedule.json under {[str(d) for d in args.dirs]}")
    arms = Arms(args.urdf_dir)
    results = []
    for d in dirs:
        res = check_dir(d, arms, args.dense)
        results.append(res)
        print(json.dumps(res), flush=True)
    bad = sum(not r["ok"] for r in results)
    print(json.dumps({"checked": len(results), "failed": bad,
                      "vel_ratio": max(r["vel_ratio"] for r in results),
                      "acc_ratio": max(r["acc_ratio"] for r in results),
                      "effort_ratio": max(r["effort_ratio"] for r in results)}))
    if args.json:
        tmp = args.json.with_suffix(args.json.suffix + ".tmp")
        tmp.write_text(json.dumps(results, indent=1))
        tmp.replace(args.json)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
