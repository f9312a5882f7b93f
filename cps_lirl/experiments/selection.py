"""Greedy selection during training (``RunConfig.select_every``): the best checkpoint is kept as ``best.pt``.

Every ``select_every`` episodes the greedy policy plays ``select_episodes`` episodes on seeds
``SELECT_SEED + i`` (apart from the training and evaluation seeds); every score goes to ``selection.csv``,
the best one's checkpoint to ``best.pt`` and its score to ``best.json``. Selection never touches the
agent's random state.

Selection is not free: its greedy episodes are env steps that training does not count (``episodes.csv`` has
training's: ``charts/length`` per episode; ``charts/steps`` counts the learner's transitions, one per agent and
decision in a multi-agent env). ``selection.csv`` gives each score's env steps (``env_steps``, the sum of its
episodes' ``charts/length``) and ``best.json`` the steps spent on selection up to and including the best score
(``selection_env_steps``) and in all (``selection_env_steps_total``, updated at every score), so that a
comparison at equal budget can add them to training's. An agent with a ``policy_version`` (lirl-ddpg and the
agents built on it: a counter that changes whenever its greedy policy may have changed) is not played again while
the counter stands where it was last scored (before learning starts, or between updates): the same greedy policy
on the same seeds scores the same, so the row repeats the score with ``env_steps`` 0. After a resume the first
score is always played.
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
        self._best_info: dict[str, Any] = {}
        info = run_dir / "best.json"
        if start > 0 and info.is_file():
            data = json.loads(info.read_text())
            if int(data["episodes_done"]) <= start:
                self.best, self._best_info = float(data["score"]), data
        self.csv = run_dir / "selection.csv"
        self.env_steps = 0  # env steps of every selection rollout so far (this run's, resumed ones included)
        self._scored: tuple[Any, float] | None = None  # (policy_version, score) of the last rollouts played
        if not cfg.select_every:
            return  # selection off: no files
        if start == 0 or not self.csv.is_file():
            self._write([])
        else:  # resumed: drop scores logged after the checkpoint we resume from
            kept = [self._row(r) for r in iter_rows(self.csv) if int(r["episodes_done"]) <= start]
            self._write(kept)
            self.env_steps = sum(n for _, _, n in kept)

    @staticmethod
    def _row(r: dict[str, str]) -> tuple[int, float, int]:
        return int(r["episodes_done"]), float(r["score"]), int(r.get("env_steps") or 0)  # 0: not recorded (older run)

    def _write(self, rows: list[tuple[int, float, int]]) -> None:
        atomic_write_text(self.csv, "episodes_done,score,env_steps\n" + "".join(f"{e},{sc!r},{n}\n" for e, sc, n in rows))

    def __call__(self, env: Any, agent: Agent, episodes_done: int) -> float:
        """Score the greedy policy in ``env`` (None: an env of this selector's own)."""
        version = getattr(agent, "policy_version", None)
        if version is not None and self._scored is not None and self._scored[0] == version:
            score, steps = self._scored[1], 0  # the policy scored last time, unchanged
        else:
            score, steps = self._play(env, agent)
            self._scored = (version, score) if version is not None else None
        self.env_steps += steps
        rows = [self._row(r) for r in iter_rows(self.csv)]
        self._write(rows + [(episodes_done, score, steps)])
        if score > self.best:
            self.best = score
            agent.save(self.run_dir / "best.pt")
            self._best_info = {"episodes_done": episodes_done, "score": score,
                               "select_episodes": self.cfg.select_episodes, "selection_env_steps": self.env_steps}
        atomic_write_json(self.run_dir / "best.json", {**self._best_info, "selection_env_steps_total": self.env_steps})
        return score

    def _play(self, env: Any, agent: Agent) -> tuple[float, int]:
        """The greedy policy's mean return over the selection episodes, and their env steps."""
        if env is None:
            if self._env is None:
                self._env = make_agent_env(self.cfg.scenario, self.cfg.agent, self.cfg.alpha, **self.cfg.env_options)
            env = self._env
        greedy = agent_act(agent, explore=False)
        ms = [run_episode(env, greedy, SELECT_SEED + i) for i in range(self.cfg.select_episodes)]
        return float(np.mean([m["charts/episodic_return"] for m in ms])), int(sum(m["charts/length"] for m in ms))
