"""Episode loops: one episode in this process, or one per subprocess env in lockstep.

:func:`run_episode` plays a Gymnasium or PettingZoo env with ``act(obs, agent_id) -> action``; learners get
each :class:`~cps_lirl.agents.base.Transition` through ``observe``. On the parameterised view of an env (an
observation with ``slot_mask``, :mod:`cps_lirl.domains.base`) the mask is taken out of the observation by name
and handed over on its own: ``act(obs, agent_id, mask)``, and learners get a
:class:`~cps_lirl.agents.param.ParamTransition`. The loops are generators that yield
``("reset", seed)`` / ``("step", action)`` and are sent the env's answer, so the same loop drives an env in
this process and a :class:`~cps_lirl.experiments.subproc.RemoteEnv`. Observations are flattened by
:class:`Flattener`, never sliced by position.

A learner's transition carries the step's reward less ``info["reward_offset"]`` where the env reports one: a
part of the reward that every episode gets (the assembly objective's centring terms on an episode's last step,
+27.7 at J10R3 against about -0.6 per decision). A constant shared by every episode changes no ranking of
policies, but as a spike at the end it dominated the critic's targets (issue 21). The episode's return and its
metrics keep the env's reward.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces

from cps_lirl.agents.base import Transition
from cps_lirl.agents.param import ParamTransition
from cps_lirl.domains.base import is_multiagent

#: the observation entry of the parameterised view that is a mask, not an input
SLOT_MASK = "slot_mask"


class Flattener:
    """Flattens Dict observations with ``gymnasium.spaces.flatten`` (never by position); the parameterised
    view's ``slot_mask`` is left out of the vector (:meth:`mask` reads it by name)."""

    def __init__(self, space: Any) -> None:
        self.masked = isinstance(space, spaces.Dict) and SLOT_MASK in space.spaces
        if self.masked:
            space = spaces.Dict({k: v for k, v in space.spaces.items() if k != SLOT_MASK})
        self.space = space
        self.dim = int(spaces.flatdim(space))
        self._flatten = spaces.flatten

    def __call__(self, obs: Any) -> np.ndarray:
        if self.masked:
            obs = {k: v for k, v in obs.items() if k != SLOT_MASK}
        return np.asarray(self._flatten(self.space, obs), dtype=np.float32)

    def mask(self, obs: Any) -> np.ndarray | None:
        """The slot mask of a parameterised view's observation (None for any other env)."""
        return np.asarray(obs[SLOT_MASK]) > 0.5 if self.masked else None


def _act(act: Any, o: np.ndarray, agent: Any, mask: np.ndarray | None) -> Any:
    return act(o, agent) if mask is None else act(o, agent, mask)


def _transition(o: np.ndarray, a: Any, r: float, o2: np.ndarray, term: bool, trunc: bool, c: float,
                info: dict[str, Any], m: np.ndarray | None, m2: np.ndarray | None) -> Transition | ParamTransition:
    if isinstance(a, dict):  # a parameterised action {"slot", "params"}
        return ParamTransition(o, int(a["slot"]), np.asarray(a["params"], np.float32), r, o2, term, trunc, c, m, m2)
    return Transition(o, np.asarray(a, np.float32), r, o2, term, trunc, c, _executed(info, a))



def run_episode(env: Any, act: Any, seed: int, observe: Any = None) -> dict[str, float]:
    """One episode; ``act(obs, agent_id) -> action``; ``observe(transition, agent_id)`` for learners.

    Returns the env's episode metrics plus ``charts/episodic_return``, ``cost/episode`` and
    ``charts/length``.
    """
    loop = _parallel_loop if is_multiagent(env) else _single_loop
    gen = loop(env, act, seed, observe)
    try:
        request = next(gen)
        while True:  # the loop's requests, answered by the env in this process
            kind, arg = request
            request = gen.send(env.reset(seed=arg) if kind == "reset" else env.step(arg))
    except StopIteration as stop:
        return stop.value


def run_episodes(envs: Any, act: Any, seeds: list[int], observe: Any = None) -> list[dict[str, float]]:
    """One episode per seed on subprocess envs (:class:`~cps_lirl.experiments.subproc.SubprocEnvs`), in lockstep.

    Every child steps at once; the parent answers them in env order (its transitions, then its next
    actions), so the result depends only on the seeds and the agent. ``observe`` gets stream
    ``(env index, agent id)``.
    """
    if len(seeds) > len(envs):
        raise ValueError(f"run_episodes: {len(seeds)} seeds for {len(envs)} environments")
    gens: dict[int, Any] = {}
    for k, sd in enumerate(seeds):
        env = envs.envs[k]
        obs_k = None if observe is None else (lambda t, a, k=k: observe(t, (k, a)))
        gens[k] = (_parallel_loop if env.multiagent else _single_loop)(env, act, sd, obs_k)
        env.send(next(gens[k]))
    out: dict[int, dict[str, float]] = {}
    while gens:
        for k in sorted(gens):
            try:
                envs.envs[k].send(gens[k].send(envs.envs[k].recv()))
            except StopIteration as stop:
                out[k] = stop.value
                del gens[k]
    return [out[k] for k in range(len(seeds))]


def _single_loop(env: Any, act: Any, seed: int, observe: Any):
    """Episode loop of a Gymnasium env; yields ``("reset", seed)`` / ``("step", action)``, is sent the answer."""
    obs_space = env.observation_space
    flat = Flattener(obs_space)
    obs, _ = yield ("reset", seed)
    o, m = flat(obs), flat.mask(obs)
    ret, cost, n = 0.0, 0.0, 0
    metrics: dict[str, float] = {}
    while True:
        a = _act(act, o, None, m)
        obs2, r, term, trunc, info = yield ("step", a)
        o2, m2 = flat(obs2), flat.mask(obs2)
        ret += float(r)
        cost += float(info.get("cost", 0))
        n += 1
        if observe is not None:
            observe(_transition(o, a, _learned(r, info), o2, bool(term), bool(trunc), float(info.get("cost", 0)), info, m, m2),
                    None)
        o, m = o2, m2
        if term or trunc:
            metrics = dict(info.get("episode_metrics", {}))
            break
    metrics.update({"charts/episodic_return": ret, "cost/episode": cost, "charts/length": float(n)})
    return metrics


def _learned(r: Any, info: dict[str, Any]) -> float:
    """The reward a learner gets: the env's less its ``reward_offset`` (see the module doc)."""
    return float(r) - float(info.get("reward_offset", 0.0))


def _executed(info: dict[str, Any], a: Any) -> np.ndarray | None:
    ex = info.get("executed_latent")
    return None if ex is None else np.asarray(ex, np.float32)


def _parallel_loop(env: Any, act: Any, seed: int, observe: Any):
    """Parameter sharing: each agent's own ``(obs, z, r, obs')`` is a transition of the shared learner.

    Where an env says per agent whether its action was used this step (``info["decision"]``, e.g.
    a traffic light in the middle of a green), an ignored action makes no transition: its reward
    is added to the agent's last decision, whose transition ends at the agent's next decision (or
    the episode's end) -- the semi-Markov view, so the learner never sees actions that did nothing.
    Yields ``("reset", seed)`` / ``("step", actions)`` and is sent the env's answer.
    """
    flat = Flattener(env.observation_space(env.possible_agents[0]))
    obs, _ = yield ("reset", seed)
    ret, cost, n = 0.0, 0.0, 0
    metrics: dict[str, float] = {}
    pending: dict[Any, list] = {}  # agent -> [obs, action, reward so far, cost so far, info, slot mask]

    def emit(a: Any, o_next: np.ndarray, terminated: bool, truncated: bool, m_next: np.ndarray | None) -> None:
        p = pending.pop(a, None)
        if p is not None and observe is not None:
            observe(_transition(p[0], p[1], p[2], o_next, terminated, truncated, p[3], p[4], p[5], m_next), a)

    while env.agents:
        o = {a: flat(obs[a]) for a in env.agents}
        m = {a: flat.mask(obs[a]) for a in env.agents}
        actions = {a: _act(act, o[a], a, m[a]) for a in env.agents}
        obs2, rew, term, trunc, infos = yield ("step", actions)
        n += 1
        step_cost = 0.0
        for a in actions:
            info = infos.get(a, {})
            ret += float(rew.get(a, 0.0))
            r = _learned(rew.get(a, 0.0), info)
            c = float(info.get("cost", 0))
            step_cost = max(step_cost, c)  # every agent reports the whole env's count of this step
            if info.get("decision", True) or a not in pending:
                emit(a, o[a], False, False, m[a])  # the previous decision ends where this one starts
                pending[a] = [o[a], actions[a], r, c, info, m[a]]
            else:  # ignored action: its step belongs to the running decision
                pending[a][2] += r
                pending[a][3] += c
            done_t, done_tr = bool(term.get(a, False)), bool(trunc.get(a, False))
            if a in obs2 and (done_t or done_tr or "decision" not in info):
                emit(a, flat(obs2[a]), done_t, done_tr, flat.mask(obs2[a]))
            if "episode_metrics" in info:
                metrics = dict(info["episode_metrics"])
        cost += step_cost
        obs = obs2
    metrics.update({"charts/episodic_return": ret, "cost/episode": cost, "charts/length": float(n)})
    return metrics

