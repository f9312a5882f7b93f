"""``assembly/family``: one env over N generated reducer-assembly instances, so that one policy trains on many.

The instances are :func:`~cps_lirl.domains.assembly.generate.instance` seeds ``family_seed .. family_seed + N - 1``,
written (once, atomically) to ``{cache}/assembly-family/generated-<seed>.json``, ``{cache}`` being
``$CPS_LIRL_CACHE`` (default ``~/.cache/cps_lirl``); each is an :class:`~cps_lirl.domains.assembly.env.AssemblyEnv`
built on first use, its normalisation statistics computed then and cached by the file's hash (a 1-3 s once per
instance, :mod:`~cps_lirl.domains.assembly.normalise`). ``reset(seed=s)`` plays instance ``s mod N`` (the training
loop's consecutive episode seeds visit the instances in turn; ``seed=None``: one drawn from ``np_random``) and
that episode runs on it, its objective on its own standardised scale.

Spaces: the ``portable`` observation (:mod:`~cps_lirl.domains.assembly.observe`) and the latent box
``[-1, 1]^(N_FEATURES + 10)`` of single-arm workcells: the same on every instance, so an agent sees one env.
Everything else the framework reads (``spec_logic``, ``projector``, ``checker``, ``decision_state``,
``export_record``, ``objective_normalisation``, ``scenario_name``, ...) is the current instance's, but for
``info["episode_metrics"]``, whose keys must not depend on the instance (:meth:`AssemblyFamilyEnv.pooled`).
Latent actions only: a planner or rule (``dispatch``, ``energy-opt``, ...) plans the instance the env stood on when
it was reset, so its actions (a ``Preference`` or raw ``HybridAction``) are refused in one line; evaluate those on
the instance files.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym

from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.domains.assembly.generate import write_instance
from cps_lirl.errors import ConfigError, UserError
from cps_lirl.logic.spec import HybridAction
from cps_lirl.paths import cache_root
from cps_lirl.projection.projector import Preference


def family_dir() -> Path:
    """``$CPS_LIRL_CACHE/assembly-family`` (default ``~/.cache/cps_lirl/assembly-family``)."""
    return cache_root() / "assembly-family"


class AssemblyFamilyEnv(gym.Env):
    __doc__ = __doc__
    metadata = {"render_modes": []}

    def __init__(self, scenario: str = "assembly/family", family_size: int = 16, family_seed: int = 0,
                 observation: str = "portable", **options: Any) -> None:
        super().__init__()
        if observation != "portable":
            raise ConfigError("env", "observation", f"is {observation!r} (the spaces must not change between "
                              "instances)", ("portable",))
        if int(family_size) < 1 or int(family_seed) < 0:
            raise ConfigError("env", "family_size" if int(family_size) < 1 else "family_seed",
                              f"is {family_size if int(family_size) < 1 else family_seed!r}", "an integer >= 1 (>= 0)")
        self.family_name = str(scenario)
        self.seeds = list(range(int(family_seed), int(family_seed) + int(family_size)))
        self._options = {**options, "observation": "portable"}
        self._members: dict[int, AssemblyEnv] = {}
        self.instance_index = 0  #: the current instance's index into ``seeds``
        self.current = self.member(0)
        self.observation_space = self.current.observation_space
        self.action_space = self.current.action_space

    def member(self, i: int) -> AssemblyEnv:
        """Instance ``i`` of the family (generated, written and built on first use)."""
        if i not in self._members:
            env = AssemblyEnv(str(write_instance(family_dir(), self.seeds[i])), **self._options)
            if "action_space" in self.__dict__ and env.action_space != self.__dict__["action_space"]:
                raise ConfigError("env", "family_seed", f"gives instance {self.seeds[i]} the action "
                                  f"{env.action_space}, not {self.action_space}", "single-arm reducer instances")
            self._members[i] = env
        return self._members[i]

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        n = len(self.seeds)
        self.instance_index = int(seed) % n if seed is not None else int(self.np_random.integers(n))
        self.current = self.member(self.instance_index)
        return self.current.reset(seed=seed, options=options)

    def step(self, action: Any):
        if isinstance(action, (Preference, HybridAction)):  # a planner's: it planned the instance it was reset on
            raise UserError(f"{self.family_name}: the planners and rules plan one instance, and the family changes "
                            "it at every reset; evaluate them on an instance's file (cps-lirl evaluate FILE "
                            "--policy P, FILE from scripts/make_assembly_family.py)")
        obs, reward, terminated, truncated, info = self.current.step(action)
        if "episode_metrics" in info:
            info["episode_metrics"] = self.pooled(info["episode_metrics"])
        return obs, reward, terminated, truncated, info

    def episode_metrics(self) -> dict[str, float]:
        return self.pooled(self.current.episode_metrics())

    def pooled(self, m: dict[str, float]) -> dict[str, float]:
        """The current instance's metrics with the same keys on every instance: ``utilisation_<r>`` pooled into
        ``utilisation_mean`` / ``_min`` / ``_max``; plus ``instance`` (its generator seed), ``jobs``, ``workcells``."""
        util = [v for k, v in m.items() if k.startswith("utilisation_")]
        out = {k: v for k, v in m.items() if not k.startswith("utilisation_")}
        return out | {"utilisation_mean": float(sum(util) / len(util)), "utilisation_min": float(min(util)),
                      "utilisation_max": float(max(util)), "instance": float(self.seeds[self.instance_index]),
                      "jobs": float(self.current.J),
                      "workcells": float(self.current.R)}

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__") or "current" not in self.__dict__:  # copy, pickle and a half-built env
            raise AttributeError(name)
        return getattr(self.__dict__["current"], name)


__all__ = ["AssemblyFamilyEnv", "family_dir"]
