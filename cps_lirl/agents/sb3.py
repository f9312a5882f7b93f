"""Stable-Baselines3 PPO and SAC as external learners (``sb3-ppo``, ``sb3-sac``).

The projection is inside the env (the agent's Box action is a latent, the env projects it onto the feasible
hybrid action), so SB3's algorithms train on it unchanged and every executed action is feasible: the env's
checker counts zero violations (``info["cost"]``, ``cost/episode`` in ``episodes.csv``).

Design: the training loop is SB3's own ``learn`` (``external_loop = True``; :func:`cps_lirl.experiments.run.train`
dispatches on it and calls :meth:`SB3Agent.learn`), so PPO and SAC are exactly SB3's: its rollout buffer, GAE,
timeout bootstrapping, clipped surrogate (PPO); its replay buffer, twin critics, learned entropy coefficient
(SAC). What cps-lirl adds around it:

* a single-agent env is one :class:`~stable_baselines3.common.vec_env.DummyVecEnv` sub-env whose episode ``k``
  is reset with the run's seed of episode ``k`` (:class:`EpisodeSeeds`), the seeds our own loop uses;
* a callback (``EpisodeRows``, :func:`_callback_class`) sums each episode's reward, ``info["cost"]`` and length, takes the env's
  ``episode_metrics`` at its last step, and hands the row to the run (the same keys as
  :func:`cps_lirl.experiments.rollout.run_episode`, plus SB3's latest ``train/*`` values as ``losses/*``),
  which logs it, runs selection and checkpoints every ``checkpoint_every`` episodes; it stops ``learn`` after
  the run's last episode. SB3 stores an off-policy transition after the callback's step, so SAC's episode
  end is handed over at the start of the next collection (transition stored, its gradient step taken);
* checkpoints are data (:mod:`cps_lirl.agents.checkpoint`, read with ``weights_only=True``), never SB3's
  cloudpickled zip: the state dicts SB3 itself names as its torch state (``_get_torch_save_params``: the
  policy, its optimisers, SAC's ``log_ent_coef``), ``num_timesteps``, update and episode counters, torch's
  and numpy's global generator states (SB3 samples actions with torch, minibatches with ``np.random``), the
  action space's generator state (SAC's random warm-up actions) and, for SAC, the
  filled rows of the replay buffer. Loading rebuilds the model from the run's config and loads them.

Multi-agent scenarios (PettingZoo ``ParallelEnv``): parameter sharing, each agent one sub-env of a VecEnv
(:class:`cps_lirl.agents.sb3_vec.ParallelVecEnv`); an episode's row sums the reward over the agents and counts
the env's violations once per step, as our loop does; SB3's ``n_steps`` and ``learning_starts`` count
agent-steps (``num_timesteps`` grows by the number of agents per env step).

Resume: a killed run continues from its last checkpoint (episode count, networks, optimisers, SAC's replay
buffer). A resumed SAC run repeats the uninterrupted one (the same rows, tested). PPO's rollout in progress at
the checkpoint is not saved: the resumed run starts a fresh rollout at the next episode, so a resumed PPO run
does not repeat the uninterrupted one step for step. Likewise the last, incomplete PPO rollout of a run is
never learned from.

Limits: ``num_envs`` 1, no ``init_search`` (no constant-latent start), a Box latent action, agents that stay
for the whole episode; selection (``select_every``) scores in an env of its own, which on a traffic scenario
would be a second libsumo simulation in the process (not supported there). Needs the ``sb3`` extra: ``pip install 'cps-lirl[sb3]'``.
"""

from __future__ import annotations

import gc
import json
import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Callable

import gymnasium
import numpy as np
import torch
from gymnasium import spaces

from cps_lirl.agents.base import Agent, Transition, config_from_options
from cps_lirl.errors import ConfigError, UserError
from cps_lirl.options import option

#: ``learn``'s step budget: the run ends by episodes (the callback stops it), never by this
_NO_STEP_LIMIT = 2**62

_ACTIVATIONS = ("tanh", "relu")


def _sb3(agent: str) -> Any:
    """``stable_baselines3``, or the one-line error that names the extra to install."""
    try:
        import stable_baselines3  # lazy: optional extra (sb3)
    except ImportError:
        raise UserError(f"agent {agent!r} needs Stable-Baselines3, which is not installed: "
                        "pip install 'cps-lirl[sb3]'") from None
    return stable_baselines3


@dataclass
class SB3PPOConfig:
    """SB3 PPO's main hyper-parameters, with SB3's defaults."""

    learning_rate: float = option(3e-4, low=0, low_open=True)
    """Adam learning rate (constant)."""
    n_steps: int = option(2048, low=2)
    """Environment steps per rollout (one env), i.e. per policy update."""
    batch_size: int = option(64, low=2)
    """Minibatch size of the update."""
    n_epochs: int = option(10, low=1)
    """Passes over each rollout."""
    gamma: float = option(0.99, low=0, high=1)
    """Discount factor."""
    gae_lambda: float = option(0.95, low=0, high=1)
    """GAE lambda."""
    clip_range: float = option(0.2, low=0, low_open=True)
    """PPO clip range of the probability ratio (constant)."""
    normalize_advantage: bool = True
    """Normalise advantages per minibatch."""
    ent_coef: float = option(0.0, low=0)
    """Entropy bonus weight."""
    vf_coef: float = option(0.5, low=0)
    """Value loss weight."""
    max_grad_norm: float = option(0.5, low=0, low_open=True)
    """Gradient clipping norm."""
    target_kl: float | None = option(None, low=0, low_open=True)
    """Stop an update's epochs early past this approximate KL (None: never)."""
    use_sde: bool = False
    """Generalised state-dependent exploration instead of a state-independent Gaussian."""
    sde_sample_freq: int = option(-1, low=-1)
    """With ``use_sde``: resample the noise matrix every this many steps (-1: once per rollout)."""
    net_arch: tuple[int, ...] = option((64, 64), low=1)
    """Hidden widths of the policy and of the value network (SB3's default for PPO: 64, 64 each)."""
    activation: str = option("tanh", choices=_ACTIVATIONS)
    """Hidden activation."""
    log_std_init: float = option(0.0, low=-20, high=2)
    """Initial log standard deviation of the Gaussian policy."""
    ortho_init: bool = True
    """Orthogonal initialisation of the networks."""


@dataclass
class SB3SACConfig:
    """SB3 SAC's main hyper-parameters, with SB3's defaults."""

    learning_rate: float = option(3e-4, low=0, low_open=True)
    """Adam learning rate of actor, critics and entropy coefficient (constant)."""
    buffer_size: int = option(1_000_000, low=1)
    """Replay buffer size (transitions)."""
    learning_starts: int = option(100, low=0)
    """Steps of uniformly random actions before learning starts."""
    batch_size: int = option(256, low=1)
    """Minibatch size of each gradient step."""
    tau: float = option(0.005, low=0, high=1)
    """Polyak coefficient of the target critics."""
    gamma: float = option(0.99, low=0, high=1)
    """Discount factor."""
    train_freq: int = option(1, low=1)
    """Environment steps between updates."""
    gradient_steps: int = option(1, low=-1)
    """Gradient steps per update (-1: as many as steps collected)."""
    ent_coef: str = "auto"
    """Entropy coefficient: ``auto`` (learned, starting at 1), ``auto_X`` (learned, starting at X > 0) or a
    fixed number > 0."""
    target_update_interval: int = option(1, low=1)
    """Gradient steps between target critic updates."""
    target_entropy: float | None = None
    """Target entropy of the learned coefficient (None: SB3's ``auto``, minus the action dimension)."""
    use_sde: bool = False
    """Generalised state-dependent exploration."""
    sde_sample_freq: int = option(-1, low=-1)
    """With ``use_sde``: resample the noise matrix every this many steps (-1: once per rollout)."""
    net_arch: tuple[int, ...] = option((256, 256), low=1)
    """Hidden widths of the actor and of each critic (SB3's default for SAC: 256, 256)."""
    activation: str = option("relu", choices=_ACTIVATIONS)
    """Hidden activation."""


_ENT_COEF = re.compile(r"^auto(_(?P<init>.+))?$")


def _check_ent_coef(value: str, where: str) -> str | float:
    allowed = "auto, auto_X with X > 0, or a number > 0"
    m = _ENT_COEF.match(value)
    text = value if m is None else m.group("init")
    if m is not None and text is None:
        return "auto"
    try:
        x = float(text)
    except (TypeError, ValueError):
        raise ConfigError(where, "ent_coef", f"is {value!r}", allowed) from None
    if not np.isfinite(x) or x <= 0:
        raise ConfigError(where, "ent_coef", f"is {value!r}", allowed)
    return value if m is not None else x


class EpisodeSeeds(gymnasium.Wrapper):
    """The ``k``-th reset (counting from ``first``) uses ``seed_of(k)``, whatever seed the VecEnv passes: the
    episodes are the run's episodes ``first, first + 1, ...``, seeded as in our own loop."""

    def __init__(self, env: Any, seed_of: Callable[[int], int], first: int) -> None:
        super().__init__(env)
        self.seed_of, self.next_episode = seed_of, int(first)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> Any:
        s = self.seed_of(self.next_episode)
        self.next_episode += 1
        return self.env.reset(seed=s, options=options)


@lru_cache(maxsize=None)
def _callback_class() -> type:
    from stable_baselines3.common.callbacks import BaseCallback  # lazy: optional extra

    class EpisodeRows(BaseCallback):
        """Our episode rows from SB3's steps; stops ``learn`` after the run's last episode."""

        def __init__(self, agent: SB3Agent, first: int, last: int, on_episode: Callable[[int, dict], None],
                     defer: bool) -> None:
            super().__init__(verbose=0)
            self.agent, self.next_ep, self.last, self.on_episode, self.defer = agent, first, last, on_episode, defer
            self.ret, self.cost, self.n = 0.0, 0.0, 0
            self.ended: list[dict[str, float]] = []
            self.stop = False

        def _on_step(self) -> bool:
            if self.stop:  # SAC: the step after the run's last episode is not part of the run
                self.model.num_timesteps -= self.training_env.num_envs
                return False
            infos, dones = self.locals["infos"], np.asarray(self.locals["dones"])
            self.ret += float(np.sum(self.locals["rewards"]))  # over the agents, as our loop sums them
            self.cost += max(float(i.get("cost", 0)) for i in infos)  # each agent's info has the env's count
            self.n += 1
            if dones.any():
                assert dones.all(), "an episode ends for every agent at once (sb3_vec.ParallelVecEnv)"
                m = next((dict(i["episode_metrics"]) for i in infos if "episode_metrics" in i), {})
                m.update({"charts/episodic_return": self.ret, "cost/episode": self.cost, "charts/length": float(self.n)})
                self.ended.append(m)
                self.ret, self.cost, self.n = 0.0, 0.0, 0
            if not self.defer:
                self._hand_over()
            return not self.stop

        def _on_rollout_start(self) -> None:
            if self.defer:
                self._hand_over()

        def _hand_over(self) -> None:
            for m in self.ended:
                self.agent._episode_done(int(m["charts/length"]))
                self.on_episode(self.next_ep, m)
                self.next_ep += 1
                if self.next_ep >= self.last:
                    self.stop = True
            self.ended = []

    return EpisodeRows


class SB3Agent(Agent):
    """An SB3 algorithm behind the agent contract; :meth:`learn` is its training loop (see the module doc)."""

    external_loop = True
    algo = ""
    """The algorithm's class name in ``stable_baselines3``."""
    config_class: type
    defer_episode_end = False

    def __init__(self, env: Any = None, seed: int = 0, device: str = "auto", obs_dim: int | None = None,
                 act_dim: int | None = None, **options: Any) -> None:
        where = f"agent {self.name}"
        self.cfg = config_from_options(self.config_class, options, where)
        if env is None:
            raise UserError(f"{where} is built on a scenario's env (its observation and action spaces); "
                            "train it with 'cps-lirl train SCENARIO --agent " + self.name + "'")
        sb3 = _sb3(self.name)
        # SB3's learn leaves reference cycles (its frames' locals) that hold an earlier run's env until the next
        # collection; collected now, that env (a traffic env's libsumo simulation, one per process) is closed
        # before this agent's env starts, e.g. for the evaluation right after training in the same process
        gc.collect()
        self.multiagent = hasattr(env, "possible_agents")  # a PettingZoo ParallelEnv (domains.base.is_multiagent)
        if self.multiagent:  # parameter sharing: one policy, each agent one sub-env (sb3_vec.ParallelVecEnv)
            a0 = env.possible_agents[0]
            if any(env.observation_space(a) != env.observation_space(a0) or env.action_space(a) != env.action_space(a0)
                   for a in env.possible_agents):
                raise ConfigError(where, "scenario", "has agents with different spaces; sb3 agents share one policy",
                                  "a scenario whose agents have the same observation and action spaces")
            self.obs_space, self.act_space = env.observation_space(a0), env.action_space(a0)
        else:
            self.obs_space, self.act_space = env.observation_space, env.action_space
        n_envs = len(env.possible_agents) if self.multiagent else 1
        if not isinstance(self.act_space, spaces.Box):
            raise ConfigError(where, "scenario", f"has a {type(self.act_space).__name__} action space",
                              "a scenario with a Box latent action")
        super().__init__(spaces.flatdim(self.obs_space), spaces.flatdim(self.act_space), seed, device)
        self.episodes = 0
        policy = "MultiInputPolicy" if isinstance(self.obs_space, spaces.Dict) else "MlpPolicy"
        model = getattr(sb3, self.algo)(policy, env=None, seed=seed, device=str(self.device), verbose=0,
                                        _init_setup_model=False, **self._kwargs(where))
        model.observation_space, model.action_space, model.n_envs = self.obs_space, self.act_space, n_envs
        model._setup_model()
        self.model = model

    def _kwargs(self, where: str) -> dict[str, Any]:
        raise NotImplementedError

    def _policy_kwargs(self) -> dict[str, Any]:
        act = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU}[self.cfg.activation]
        return {"net_arch": list(self.cfg.net_arch), "activation_fn": act}

    # --- acting ----------------------------------------------------------------------------------
    def act(self, obs: np.ndarray, explore: bool = True) -> np.ndarray:
        """SB3's ``predict`` on the observation our loop flattened (unflattened by name, exactly)."""
        o = spaces.unflatten(self.obs_space, np.asarray(obs, np.float32))
        a, _ = self.model.predict(o, deterministic=not explore)
        return np.asarray(a, np.float32).reshape(self.act_space.shape)

    def observe(self, t: Transition, stream: Any = 0) -> None:
        raise UserError(f"agent {self.name!r} trains in SB3's own loop (learn), not from observed transitions")

    def start_at(self, latent: np.ndarray) -> None:
        raise ConfigError("train", "init_search", f"is set for agent {self.name!r}, which trains in SB3's own loop",
                          "0 for this agent, or an agent with a start: lirl-ddpg, lirl-td3, lirl-ppo")

    # --- training --------------------------------------------------------------------------------
    def learn(self, env: Any, first: int, last: int, seed_of: Callable[[int], int],
              on_episode: Callable[[int, dict[str, float]], None]) -> None:
        """Episodes ``first .. last - 1`` with SB3's ``learn``; ``on_episode(ep, row)`` after each."""
        from stable_baselines3.common.logger import Logger  # lazy: optional extra [sb3]
        from stable_baselines3.common.vec_env import DummyVecEnv  # lazy: optional extra [sb3]

        if self.multiagent:
            from cps_lirl.agents.sb3_vec import ParallelVecEnv  # lazy: imports SB3

            venv = ParallelVecEnv(env, seed_of, first)
        else:
            venv = DummyVecEnv([lambda: EpisodeSeeds(env, seed_of, first)])
        self.model.set_env(venv)  # reset at learn's start
        self.model.set_logger(Logger(folder=None, output_formats=[]))  # values only (no files, no stdout)
        cb = _callback_class()(self, first, last, on_episode, self.defer_episode_end)
        try:
            self.model.learn(total_timesteps=_NO_STEP_LIMIT, callback=cb, log_interval=None,
                             reset_num_timesteps=False, progress_bar=False)
        finally:  # nothing of SB3's keeps the run's env alive after the run (libsumo: one simulation per process):
            self.model.env = None  # SB3's locals live on in reference cycles until a collection; they keep the
            cb.locals, cb.globals = {}, {}  # VecEnv, so the VecEnv lets go of the env
            if self.multiagent:
                venv.env = None
            else:
                venv.envs = []

    def _episode_done(self, length: int) -> None:
        self.episodes += 1
        self.steps += length
        self.last_losses = {"losses/" + k[len("train/"):]: float(v)
                            for k, v in self.model.logger.name_to_value.items()
                            if k.startswith("train/") and np.isscalar(v)}

    # --- checkpoints (data only) ----------------------------------------------------------------
    def state_dict(self) -> dict[str, Any]:
        from stable_baselines3.common.save_util import recursive_getattr  # lazy: optional extra [sb3]

        m = self.model
        modules, tensors = m._get_torch_save_params()
        st: dict[str, Any] = {
            "modules": {n: recursive_getattr(m, n).state_dict() for n in modules},
            "tensors": {n: recursive_getattr(m, n).detach().cpu().clone() for n in tensors},
            "num_timesteps": int(m.num_timesteps), "n_updates": int(m._n_updates), "episode_num": int(m._episode_num),
            "episodes": int(self.episodes), "torch_rng": torch.get_rng_state(), "numpy_rng": _numpy_global_rng(),
            "action_space_rng": json.dumps(m.action_space.np_random.bit_generator.state),
        }
        if self.device.type == "cuda":
            st["cuda_rng"] = torch.cuda.get_rng_state(self.device)
        return st

    def load_state_dict(self, st: dict[str, Any]) -> None:
        from stable_baselines3.common.save_util import recursive_getattr  # lazy: optional extra [sb3]

        m = self.model
        modules, tensors = m._get_torch_save_params()
        for n in modules:  # the policy first (SB3's order), then its optimisers
            recursive_getattr(m, n).load_state_dict(st["modules"][n])
        with torch.no_grad():
            for n in tensors:  # in place: the entropy optimiser holds this very tensor
                recursive_getattr(m, n).copy_(st["tensors"][n])
        m.num_timesteps, m._n_updates, m._episode_num = (int(st["num_timesteps"]), int(st["n_updates"]),
                                                         int(st["episode_num"]))
        self.episodes = int(st["episodes"])
        torch.set_rng_state(st["torch_rng"])
        _set_numpy_global_rng(st["numpy_rng"])
        if "cuda_rng" in st and self.device.type == "cuda":
            torch.cuda.set_rng_state(st["cuda_rng"], self.device)
        m.action_space.np_random.bit_generator.state = json.loads(st["action_space_rng"])


def _numpy_global_rng() -> dict[str, Any]:
    """numpy's global generator as data: SB3 samples minibatches with ``np.random`` (the replay buffer's rows,
    the rollout's permutation)."""
    kind, keys, pos, has_gauss, cached = np.random.get_state()
    return {"kind": str(kind), "keys": torch.from_numpy(keys.astype(np.int64)), "pos": int(pos),
            "has_gauss": int(has_gauss), "cached_gaussian": float(cached)}


def _set_numpy_global_rng(st: dict[str, Any]) -> None:
    np.random.set_state((st["kind"], st["keys"].numpy().astype(np.uint32), int(st["pos"]), int(st["has_gauss"]),
                         float(st["cached_gaussian"])))


class SB3PPOAgent(SB3Agent):
    """``sb3-ppo``: Stable-Baselines3 PPO on the latent."""

    name = "sb3-ppo"
    algo = "PPO"
    config_class = SB3PPOConfig

    def _kwargs(self, where: str) -> dict[str, Any]:
        c = self.cfg
        return {"learning_rate": c.learning_rate, "n_steps": c.n_steps, "batch_size": c.batch_size,
                "n_epochs": c.n_epochs, "gamma": c.gamma, "gae_lambda": c.gae_lambda, "clip_range": c.clip_range,
                "normalize_advantage": c.normalize_advantage, "ent_coef": c.ent_coef, "vf_coef": c.vf_coef,
                "max_grad_norm": c.max_grad_norm, "target_kl": c.target_kl, "use_sde": c.use_sde,
                "sde_sample_freq": c.sde_sample_freq,
                "policy_kwargs": {**self._policy_kwargs(), "log_std_init": c.log_std_init, "ortho_init": c.ortho_init}}

    def _policy_kwargs(self) -> dict[str, Any]:
        kw = super()._policy_kwargs()
        return {**kw, "net_arch": {"pi": kw["net_arch"], "vf": kw["net_arch"]}}


class SB3SACAgent(SB3Agent):
    """``sb3-sac``: Stable-Baselines3 SAC on the latent; the replay buffer is in every checkpoint."""

    name = "sb3-sac"
    algo = "SAC"
    config_class = SB3SACConfig
    defer_episode_end = True  # SB3 stores the step's transition after the callback's step

    def _kwargs(self, where: str) -> dict[str, Any]:
        c = self.cfg
        return {"learning_rate": c.learning_rate, "buffer_size": c.buffer_size, "learning_starts": c.learning_starts,
                "batch_size": c.batch_size, "tau": c.tau, "gamma": c.gamma, "train_freq": c.train_freq,
                "gradient_steps": c.gradient_steps, "ent_coef": _check_ent_coef(c.ent_coef, where),
                "target_update_interval": c.target_update_interval,
                # SB3's "auto", computed here (SB3 reads it from an env, and the model is built before one)
                "target_entropy": (float(-np.prod(self.act_space.shape).astype(np.float32))
                                   if c.target_entropy is None else float(c.target_entropy)),
                "use_sde": c.use_sde, "sde_sample_freq": c.sde_sample_freq, "policy_kwargs": self._policy_kwargs()}

    _BUFFER = ("observations", "next_observations", "actions", "rewards", "dones", "timeouts")

    def state_dict(self) -> dict[str, Any]:
        st = super().state_dict()
        rb = self.model.replay_buffer
        n = rb.buffer_size if rb.full else rb.pos

        def rows(a: Any) -> Any:
            return {k: rows(v) for k, v in a.items()} if isinstance(a, dict) else torch.from_numpy(a[:n].copy())

        st["replay"] = {**{k: rows(getattr(rb, k)) for k in self._BUFFER}, "pos": int(rb.pos), "full": bool(rb.full)}
        return st

    def load_state_dict(self, st: dict[str, Any]) -> None:
        super().load_state_dict(st)
        rb, rep = self.model.replay_buffer, st["replay"]
        pos, full = int(rep["pos"]), bool(rep["full"])
        n = int(rep["rewards"].shape[0])
        if not 0 <= pos < rb.buffer_size or n != (rb.buffer_size if full else pos):
            raise ValueError(f"replay buffer of {n} rows, pos {pos}, full {full} does not fit a buffer of "
                             f"{rb.buffer_size}")

        def put(dst: Any, src: Any) -> None:
            if isinstance(dst, dict):
                for k in dst:
                    put(dst[k], src[k])
            else:
                dst[:n] = src.numpy()

        for k in self._BUFFER:
            put(getattr(rb, k), rep[k])
        rb.pos, rb.full = pos, full


__all__ = ["SB3Agent", "SB3PPOAgent", "SB3PPOConfig", "SB3SACAgent", "SB3SACConfig"]
