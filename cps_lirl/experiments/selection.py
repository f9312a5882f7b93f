"""Greedy selection during training (``RunConfig.select_every``): the best checkpoint is kept as ``best.pt``.

Every ``select_every`` episodes the greedy policy plays ``select_episodes`` episodes on seeds
``SELECT_SEED + i`` (apart from the training and evaluation seeds); every score goes to ``selection.csv``,
the best one's checkpoint to ``best.pt`` and its score to ``best.json``. Selection never touches the
agent's random state.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from cps_lirl.agents.base import Agent
from cps_lirl.experiments.rollout import run_episode
from cps_lirl.experiments.rundir import iter_rows
from cps_lirl.io import atomic_write_json, atomic_write_text
from cps_lirl.experiments.views import agent_act, make_agent_env

if TYPE_CHECKING:
    from cps_lirl.experiments.run import RunConfig

SELECT_SEED = 5_000


class Selector:
    """Greedy selection rollouts during training (``RunConfig.select_every``); keeps ``best.pt``."""

    def __init__(self, run_dir: Path, cfg: RunConfig, start: int) -> None:
        self.run_dir, self.cfg = run_dir, cfg
        self._env: Any = None
        self.best = -np.inf
        info = run_dir / "best.json"
        if start > 0 and info.is_file():
            data = json.loads(info.read_text())
            if int(data["episodes_done"]) <= start:
                self.best = float(data["score"])
        self.csv = run_dir / "selection.csv"
        if not cfg.select_every:
            return  # selection off: no files
        if start == 0 or not self.csv.is_file():
            self._write([])
        else:  # resumed: drop scores logged after the checkpoint we resume from
            kept = [r for r in iter_rows(self.csv) if int(r["episodes_done"]) <= start]
            self._write([(int(r["episodes_done"]), float(r["score"])) for r in kept])

    def _write(self, rows: list[tuple[int, float]]) -> None:
        atomic_write_text(self.csv, "episodes_done,score\n" + "".join(f"{e},{sc!r}\n" for e, sc in rows))

    def __call__(self, env: Any, agent: Agent, episodes_done: int) -> float:
        """Score the greedy policy in ``env`` (None: an env of this selector's own)."""
        if env is None:
            if self._env is None:
                self._env = make_agent_env(self.cfg.scenario, self.cfg.agent, self.cfg.alpha, **self.cfg.env_options)
            env = self._env
        greedy = agent_act(agent, explore=False)
        rets = [run_episode(env, greedy, SELECT_SEED + i)["charts/episodic_return"]
                for i in range(self.cfg.select_episodes)]
        score = float(np.mean(rets))
        rows = [(int(r["episodes_done"]), float(r["score"])) for r in iter_rows(self.csv)]
        self._write(rows + [(episodes_done, score)])
        if score > self.best:
            self.best = score
            agent.save(self.run_dir / "best.pt")
            atomic_write_json(self.run_dir / "best.json", {"episodes_done": episodes_done, "score": score,
                                                           "select_episodes": self.cfg.select_episodes})
        return score
