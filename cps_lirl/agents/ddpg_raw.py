"""ddpg-raw: lirl-ddpg without the projection, the paper's ablation, acting on the parameterised view.

The same agent as lirl-ddpg (:class:`~cps_lirl.agents.ddpg.DDPGAgent`: its actor and critic, settings,
exploration noise, replay and update, none of it rewritten here); only its action differs. The actor outputs
one flat vector in ``[-1, 1]^(K + K P)``: a score per slot, then every slot's ``P`` parameters. The view
executes the slot with the highest score (the highest *allowed* score with ``mask=True``) with its row of
parameters, mapped onto the slot's box and run unprojected; the critic learns ``Q(s, a)`` on the flat vector as
the actor output it (noise included), so nothing outside the network stands between the policy and the plant.

A transition (:class:`~cps_lirl.agents.param.ParamTransition`) carries the executed slot and the parameters but
not the scores; the agent keeps the scores of each exploring action, keyed by its parameters, and joins them
back in :meth:`DDPGRawAgent.observe`.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass
from typing import Any

import numpy as np

from cps_lirl.agents.base import Agent, config_from_options
from cps_lirl.agents.ddpg import DDPGAgent, DDPGConfig
from cps_lirl.agents.param import ParamAgent, ParamTransition, masked_argmax, param_action
from cps_lirl.agents.transition import Transition
from cps_lirl.errors import ConfigError
from cps_lirl.options import option

#: exploring actions whose scores are kept until their transition is observed (one per open stream suffices)
SCORES_KEPT = 4096


@dataclass
class DDPGRawConfig(DDPGConfig):
    mask: bool = option(False)
    """Execute the highest-scoring *allowed* slot (the slot mask); without it the argmax over all slots."""


class DDPGRawAgent(ParamAgent, DDPGAgent):
    """lirl-ddpg's learner on the flat action ``[scores (K), params (K * P)]``; see the module docstring."""

    name = "ddpg-raw"

    def __init__(self, obs_dim: int, n_slots: int, n_params: int, seed: int = 0, device: str = "auto",
                 **options: Any) -> None:
        cfg = config_from_options(DDPGRawConfig, {**self.defaults, **options}, f"agent {self.name}")
        if cfg.critic_input != "latent":
            raise ConfigError(f"agent {self.name}", "critic_input", f"is {cfg.critic_input!r}, but ddpg-raw has no "
                              "projection: its critic learns on the flat action it outputs", ("latent",))
        K, P = int(n_slots), int(n_params)
        DDPGAgent.__init__(self, obs_dim, K + K * P, seed, device, **{k: v for k, v in options.items() if k != "mask"})
        self.cfg = cfg
        self.n_slots, self.n_params = K, P
        self._scores: OrderedDict[bytes, np.ndarray] = OrderedDict()  # params of an exploring act() -> its scores

    def split(self, flat: np.ndarray, mask: np.ndarray | None) -> dict[str, Any]:
        """The view's action of a flat actor output: the (masked) argmax of the scores, the parameters as (K, P)."""
        K, P = self.n_slots, self.n_params
        flat = np.asarray(flat, np.float32)
        return param_action(masked_argmax(flat[:K], mask if self.cfg.mask else None), flat[K:].reshape(K, P))

    def act(self, obs: np.ndarray, explore: bool = True, mask: np.ndarray | None = None) -> dict[str, Any]:
        flat = DDPGAgent.act(self, obs, explore)
        out = self.split(flat, mask)
        if explore:  # the scores, for observe(): a transition carries the slot and the parameters only
            self._scores[out["params"].tobytes()] = flat[: self.n_slots].copy()
            while len(self._scores) > SCORES_KEPT:
                self._scores.popitem(last=False)
        return out

    def flat_action(self, t: ParamTransition) -> np.ndarray:
        """The flat vector ``[scores, params]`` this agent output for ``t``'s action (the critic's input)."""
        params = np.asarray(t.params, np.float32)
        scores = self._scores.pop(params.tobytes(), None)
        if scores is None:
            raise ValueError(f"agent {self.name}: observe() got parameters that no exploring act() of this agent "
                             "returned (the transition must carry the action's 'params' as act() gave them)")
        return np.concatenate([scores, params.reshape(-1)])

    def observe(self, t: ParamTransition, stream: Any = 0) -> None:  # type: ignore[override]
        DDPGAgent.observe(self, Transition(t.obs, self.flat_action(t), t.reward, t.next_obs, t.terminated,
                                           t.truncated, t.cost), stream)

    def start_at(self, latent: np.ndarray) -> None:
        Agent.start_at(self, latent)  # refuses: this agent acts on the parameterised view, not the latent

    def prefill(self, transitions: list[Transition]) -> None:
        Agent.start_at(self, np.zeros(0))  # refuses likewise: the search's transitions are latents
