"""The checkable record of a traffic episode (``TrafficEnv.export_record``): what it writes, read from the env after
the episode, each file written atomically (:mod:`cps_lirl.io`)."""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Any

from cps_lirl.io import atomic_write_json, atomic_write_text


def write_record(env: Any, directory: str | Path) -> list[Path]:
    """``signals.csv`` (time, tls_id, state: what SUMO showed during ``[time, time + 1)``, every simulated second
    from SUMO's begin; after a warm-up of ``W`` s its seconds are the rows at ``time = -W .. -1``, the programs'
    states before the take-over at ``begin_s``, :mod:`~cps_lirl.domains.traffic.start`), ``metrics.json``, the
    network and ``timeseries.csv``: every ``QUEUE_SAMPLE_S`` s ``time`` [s], ``vehicles`` in the network,
    ``approach_vehicles`` and ``halting`` (speed < 0.1 m/s) on the intersections' approach lanes, ``queue`` =
    halting / intersections (the samples the ``queue`` metric averages) and ``mean_waiting_s`` = the approach
    lanes' summed current waiting times / approach_vehicles (SUMO ``lane.getWaitingTime``; 0 with none); the
    ``time`` columns count from ``begin_s``. Also SUMO's ``tripinfo.xml`` / ``emissions.xml`` when ``tripinfo`` /
    ``emissions`` are set, and the programs file the env built (``static.generated.add.xml`` /
    ``actuated.generated.add.xml``)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    ids = env.possible_agents
    lines = ["time,tls_id,state"]
    warm = [(k - len(env.warmup_log), states) for k, states in enumerate(env.warmup_log)]
    for t, states in [*warm, *env.signal_log]:
        lines.extend(f"{t},{tid},{st}" for tid, st in zip(ids, states))
    p1 = atomic_write_text(directory / "signals.csv", "\n".join(lines) + "\n")
    meta = {"scenario": env.scenario_name, "net": env.net_path.name,
            "routes": ",".join(r.name for r in env.routes_paths), "signals": env.signals,
            "projection": env.mode, "begin_s": env.episode_begin, "horizon_s": env.horizon,
            "start_window_s": env.start_window, "warmup_s": env.warmup, "reward": env.reward_name,
            "observation": env.observation_name,
            "sumo_args": env.sumo_args, "programs": env.generated.name if env.generated else None,
            "rules": {"min_green": env.rules.min_green, "max_green": env.rules.max_green,
                      "max_red": env.rules.max_red,
                      "yellow_s": {t.inter.tls_id: t.yellow_s for t in env.tables},
                      "allred_s": {t.inter.tls_id: t.allred_s for t in env.tables}},
            "sumo": {"net": str(env.net_path), "routes": [str(r) for r in env.routes_paths],
                     "additional_files": [str(a) for a in env.additional_files],
                     "seed": getattr(env, "sumo_seed", None),  # what replays it (traffic.gui)
                     "begin": env.episode_begin - env.warmup, "warmup_s": env.warmup},  # SUMO's own start
            "metrics": env.last_metrics}
    p2 = atomic_write_json(directory / "metrics.json", meta)
    tmp = directory / (env.net_path.name + ".tmp")
    shutil.copyfile(env.net_path, tmp)
    p3 = directory / env.net_path.name
    os.replace(tmp, p3)
    rows = ["time,vehicles,approach_vehicles,halting,queue,mean_waiting_s"]
    rows.extend(f"{t},{v},{c:g},{h:g},{q:.6g},{w:.6g}" for t, v, c, h, q, w in env._series)
    p4 = atomic_write_text(directory / "timeseries.csv", "\n".join(rows) + "\n")
    kept = [Path(env._tripinfo)] if env.tripinfo else []
    kept += [Path(env._emission_file)] if env.emissions else []
    kept += [env.generated] if env.generated is not None else []
    kept += [env.light_metrics.output]  # SUMO's lane data behind metrics["per_light"]
    out = [p1, p2, p3, p4]
    for src in kept:  # SUMO's own outputs asked for, and the programs this env built
        if src.is_file():
            tmp = directory / (src.name + ".tmp")
            shutil.copyfile(src, tmp)
            os.replace(tmp, directory / src.name)
            out.append(directory / src.name)
    return out


__all__ = ["write_record"]
