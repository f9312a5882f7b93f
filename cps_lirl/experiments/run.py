"""Training and evaluation runs: config, run directory, metrics, checkpoints, resume.

A run directory ``{out}/{scenario}__{agent}__{seed}__{time}`` holds

* ``config.json``: the resolved :class:`RunConfig` plus the code version and the sha256 of the files
  that define the scenario (checked on evaluate and resume, :mod:`cps_lirl.experiments.rundir`);
* ``episodes.csv``: one row per training episode (domain metrics, ``charts/``, ``cost/`` and
  ``losses/`` keys);
* ``checkpoints/ep{N:06d}.pt`` every ``checkpoint_every`` episodes (the newest ``keep_checkpoints`` kept, written
  beside the training: :class:`~cps_lirl.experiments.rundir.CheckpointWriter`) and ``checkpoints/latest.json``
  pointing at the newest; ``final.pt`` when training ends (data only: tensors, numbers, strings, lists and dicts,
  read without running code, :mod:`cps_lirl.agents.checkpoint`);
* ``search.json`` with ``init_search``: the search for the start (its best latent, score, history);
* ``evaluation.json`` after ``evaluate`` (the latest), and ``evaluations/seed{S}_n{N}[...].json`` per
  setting (seed, episodes, alpha, env options), so evaluating again with other settings loses nothing.

Everything is written atomically. ``train(..., resume=True)`` continues from the latest checkpoint:
episode seeds are a function of (seed, episode), the agent's networks, optimisers, replay buffer
and random generators are in the checkpoint, so a resumed run repeats the uninterrupted one.

The episode loops are in :mod:`cps_lirl.experiments.rollout`, the greedy selection of ``best.pt`` in
:mod:`cps_lirl.experiments.selection`, the projected critic's hook in :mod:`cps_lirl.experiments.projected_critic`,
and the run folder's checks, checkpoint pointer and CSV reader in :mod:`cps_lirl.experiments.rundir`.
"""

from __future__ import annotations

import csv
import datetime as _dt
import io
import json
import logging
import platform
import random
import subprocess
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from cps_lirl import __version__
from cps_lirl.agents.base import Agent, Transition
from cps_lirl.agents.search import cem_search, check_search
from cps_lirl.errors import ConfigError, UserError, check_alpha
from cps_lirl.io import atomic_write_json, atomic_write_text
from cps_lirl.domains.base import is_multiagent
from cps_lirl.experiments.projected_critic import projection_hook
from cps_lirl.experiments.rollout import Flattener, run_episode, run_episodes
from cps_lirl.experiments.rundir import CheckpointWriter, check_scenario, is_run_dir, latest_checkpoint, scenario_hash
from cps_lirl.experiments.selection import Selector
from cps_lirl.experiments.subproc import SubprocEnvs
from cps_lirl.experiments.transfer import check_spaces, transfer_options
from cps_lirl.experiments.views import acts_on_slots, agent_act, agent_dims, make_agent_env
from cps_lirl.registry import AGENTS, POLICIES, SCENARIOS, load_entry, make_env

log = logging.getLogger(__name__)


@dataclass
class RunConfig:
    """One training run."""

    scenario: str
    """Scenario name (``cps-lirl scenarios``)."""
    agent: str
    """Agent name (``cps-lirl agents``)."""
    episodes: int = 200
    """Training episodes."""
    seed: int = 0
    """Seed of everything (networks, exploration, episode seeds)."""
    alpha: float | None = None
    """Trade-off weight where the domain has one (None: the scenario's)."""
    env_options: dict[str, Any] = field(default_factory=dict)
    """Extra keyword options of the environment."""
    agent_options: dict[str, Any] = field(default_factory=dict)
    """Agent config overrides (see the agent's config dataclass)."""
    checkpoint_every: int = 10
    """Episodes between checkpoints."""
    keep_checkpoints: int = 2
    """Checkpoints kept in ``checkpoints/``: the newest ``keep_checkpoints`` (0: every one). A checkpoint holds the
    whole training state, the replay buffer included (189 MB at J100R5 with DDPG's 100,000 transitions), so keeping
    every one of a 1,000-episode run would take 19 GB; resume needs only the newest. ``final.pt`` and ``best.pt``
    are kept regardless."""
    device: str = "auto"
    """torch device (``auto``: CUDA when present, else CPU)."""
    num_envs: int = 1
    """Environments collecting episodes at once, each in its own process (1: this process, as before).
    Episodes ``ep .. ep + num_envs - 1`` run in lockstep for the same agent; their transitions reach it
    in env order, so a fixed seed and ``num_envs`` give the same run."""
    select_every: int = 0
    """Episodes between greedy selection rollouts (0: off). Every ``select_every`` episodes the greedy
    policy runs ``select_episodes`` episodes (seeds ``selection.SELECT_SEED + i``, apart from the training and
    evaluation seeds); the checkpoint with the best mean return is kept as ``best.pt`` (its score in
    ``best.json``, every score in ``selection.csv``) and :func:`evaluate` uses it instead of
    ``final.pt``. Selection never touches the agent's random state, so the training itself is the
    same with or without it."""
    select_episodes: int = 1
    """Greedy episodes per selection rollout (1 suffices for a deterministic plant)."""
    select_initial: bool = False
    """Also score the untrained policy (``episodes_done`` 0) before the first episode, so that
    ``best.pt`` is never worse than the start on the selection episodes; where it stays the best,
    evaluation uses the untrained policy. Needs ``select_every > 0``."""
    init_search: int = 0
    """Episodes of a cross-entropy search for the best *constant* latent before training (0: off), in
    iterations of ``init_search_pop`` episodes (rounded down); see :mod:`cps_lirl.agents.search`. The agent
    then starts at the latent found (``Agent.start_at``) and learns state-dependent corrections; the
    search's transitions fill an off-policy agent's replay buffer (``Agent.prefill``); ``search.json``
    records the search. With ``select_every`` the started policy is scored before the first episode
    (as ``select_initial``), so ``best.pt`` is never worse than the search's latent on the selection
    episodes. The search's episodes come on top of ``episodes``."""
    init_search_pop: int = 16
    """Population of each search iteration (the elite is its best quarter)."""
    init_search_std: float = 0.5
    """Initial per-entry std of the search around the zero latent (the domain's default)."""
    torch_threads: int = 1
    """CPU threads of torch. The networks are small: one thread is as fast on an idle machine and
    several times faster on a busy one (measured: a 60-128-64-17 MLP update took 1-4 ms with one
    thread, 15-28 ms with two, on 2 loaded cores)."""


def code_version() -> dict[str, str]:
    out = {"cps_lirl": __version__, "python": platform.python_version(), "torch": torch.__version__}
    try:
        root = Path(__file__).resolve().parents[2]
        out["git"] = subprocess.run(["git", "-C", str(root), "describe", "--always", "--dirty"], capture_output=True,
                                    text=True, timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        pass
    return out


def seed_everything(seed: int) -> None:
    """The one place global generators are seeded (torch; numpy generators are explicit objects)."""
    random.seed(seed)
    torch.manual_seed(seed)


def configure_torch(threads: int) -> None:
    if threads < 1:
        raise ConfigError("train", "torch_threads", f"is {threads}", "a positive integer")
    torch.set_num_threads(int(threads))



def episode_seed(seed: int, episode: int) -> int:
    return int(seed) * 1_000_003 + int(episode)


build_env = make_env  # the env of a run (unknown scenario names list the known ones)


def _spaces(env: Any) -> tuple[Any, Any]:
    if is_multiagent(env):
        a0 = env.possible_agents[0]
        return env.observation_space(a0), env.action_space(a0)
    return env.observation_space, env.action_space


def build_agent(name: str, env: Any, seed: int, options: dict[str, Any], device: str = "auto") -> Agent:
    obs_space, act_space = _spaces(env)
    if external_loop(name):  # it trains in its own loop (SB3's learn), built on the env's spaces
        return AGENTS.build(name, env=env, seed=seed, device=device, **options)
    return AGENTS.build(name, **agent_dims(env, Flattener(obs_space).dim, act_space), seed=seed, device=device,
                        **options)


def external_loop(name: str) -> bool:
    """Whether the agent of this name plays its training episodes in its own loop (``external_loop = True``:
    SB3's ``learn``); :func:`train` then hands it the env and logs, selects and checkpoints what it reports."""
    return bool(getattr(load_entry(AGENTS.entry(name).target), "external_loop", False))


# ------------------------------------------------------------------------------------------------
# metrics sink
# ------------------------------------------------------------------------------------------------
class EpisodeLog:
    """``episodes.csv`` (always) and TensorBoard (when installed); header fixed by the first row."""

    def __init__(self, path: Path, tensorboard_dir: Path | None = None) -> None:
        self.path = path
        self.rows: list[dict[str, Any]] = []
        if path.exists():
            with path.open() as f:
                self.rows = list(csv.DictReader(f))
        self.tb = None
        if tensorboard_dir is not None:
            try:
                from torch.utils.tensorboard import SummaryWriter  # lazy: optional (tensorboard), slow to import

                self.tb = SummaryWriter(str(tensorboard_dir))
            except Exception:  # tensorboard not installed: CSV only
                self.tb = None

    def truncate(self, n_episodes: int) -> None:
        self.rows = [r for r in self.rows if int(r["episode"]) < n_episodes]
        self._write()

    def append(self, row: dict[str, Any]) -> None:
        self.rows.append(row)
        self._write()
        if self.tb is not None:
            for k, v in row.items():
                if isinstance(v, (int, float)) and k != "episode":
                    self.tb.add_scalar(k, v, int(row["episode"]))

    def _write(self) -> None:
        if not self.rows:
            atomic_write_text(self.path, "")
            return
        keys: list[str] = []
        for r in self.rows:
            keys.extend(k for k in r if k not in keys)
        buf = io.StringIO()
        w = csv.DictWriter(buf, fieldnames=keys, lineterminator="\n")
        w.writeheader()
        w.writerows(self.rows)
        atomic_write_text(self.path, buf.getvalue())


# ------------------------------------------------------------------------------------------------
# train
# ------------------------------------------------------------------------------------------------
def run_name(cfg: RunConfig, time: str | None = None) -> str:
    """``{scenario}__{agent}__{seed}__{time}``; a scenario given by the path of its file is named by the file's
    stem (``station__lirl-ppo__0__...``), and a name never starts with ``-`` (it would read as a flag)."""
    t = _dt.datetime.now().strftime("%Y%m%d-%H%M%S-%f") if time is None else time
    scenario = Path(cfg.scenario).stem if cfg.scenario.endswith(".json") else cfg.scenario.replace("/", "-")
    scenario = "".join(ch if ch.isalnum() or ch in "-_.=" else "-" for ch in scenario).lstrip("-.") or "scenario"
    return f"{scenario}__{cfg.agent}__{cfg.seed}__{t}"


def load_run_config(run_dir: Path) -> RunConfig:
    if not is_run_dir(run_dir):
        raise UserError(f"{run_dir} is not a run directory (no config.json and checkpoints/); "
                        "give a directory written by 'cps-lirl train'")
    path = run_dir / "config.json"
    try:
        data = json.loads(path.read_text())
        cfg = RunConfig(**data["run"])
    except (OSError, ValueError) as e:
        raise UserError(f"{path}: not a readable run config ({e})") from None
    except (KeyError, TypeError) as e:
        raise UserError(f"{path}: field 'run' is not a run config ({type(e).__name__}: {e})") from None
    check_scenario(path, cfg.scenario, cfg.env_options, data.get("scenario_hash"))
    return cfg


def write_run_config(run_dir: Path, cfg: RunConfig, agent: Agent) -> Path:
    """``config.json``: the run config, the agent's config, the code version and the scenario's file hashes."""
    return atomic_write_json(run_dir / "config.json", {"run": asdict(cfg), "agent_config": agent.config_dict(),
                                                       "code": code_version(),
                                                       "scenario_hash": scenario_hash(cfg.scenario, cfg.env_options)})


def find_resumable(out: Path, cfg: RunConfig) -> Path | None:
    """The newest run under ``out`` with the same scenario, agent and seed (or ``out`` itself)."""
    if is_run_dir(out):
        return out
    prefix = run_name(cfg, time="")
    cands = sorted(p for p in out.glob(prefix + "*") if is_run_dir(p))
    return cands[-1] if cands else None


def train(cfg: RunConfig, out: str | Path = "runs", resume: bool = False, progress: bool = True) -> Path:
    """Train ``cfg.agent`` on ``cfg.scenario``; returns the run directory."""
    out = Path(out)
    SCENARIOS.entry(cfg.scenario)
    AGENTS.entry(cfg.agent)
    if cfg.alpha is not None:
        cfg.alpha = check_alpha(cfg.alpha)
    if cfg.episodes < 1:
        raise ConfigError("train", "episodes", f"is {cfg.episodes}", "a positive integer")
    if cfg.num_envs < 1:
        raise ConfigError("train", "num_envs", f"is {cfg.num_envs}", "a positive integer")
    if not isinstance(cfg.checkpoint_every, int) or cfg.checkpoint_every < 1:
        raise ConfigError("train", "checkpoint_every", f"is {cfg.checkpoint_every!r}", "a positive integer")
    if not isinstance(cfg.keep_checkpoints, int) or cfg.keep_checkpoints < 0:
        raise ConfigError("train", "keep_checkpoints", f"is {cfg.keep_checkpoints!r}", "an integer >= 0 (0: every one)")
    if cfg.select_every < 0 or cfg.select_episodes < 1:
        raise ConfigError("train", "select_every/select_episodes", f"are {cfg.select_every}/{cfg.select_episodes}",
                          "select_every >= 0 (0: off), select_episodes >= 1")
    if not isinstance(cfg.select_initial, bool) or (cfg.select_initial and not cfg.select_every):
        raise ConfigError("train", "select_initial", f"is {cfg.select_initial!r} with select_every {cfg.select_every}",
                          "True or False; True needs select_every > 0")
    if not isinstance(cfg.init_search, int) or cfg.init_search < 0:
        raise ConfigError("train", "init_search", f"is {cfg.init_search!r}", "an integer >= 0 (0: off)")
    if cfg.init_search:
        check_search(cfg.init_search, cfg.init_search_pop, max(cfg.init_search_pop // 4, 1), cfg.init_search_std,
                     "train: init_search")
    run_dir: Path | None = find_resumable(out, cfg) if resume else None
    start = 0
    if run_dir is not None:
        saved = load_run_config(run_dir)
        saved.episodes = cfg.episodes
        cfg = saved
    seed_everything(cfg.seed)
    configure_torch(cfg.torch_threads)
    env = make_agent_env(cfg.scenario, cfg.agent, cfg.alpha, **cfg.env_options)
    agent = build_agent(cfg.agent, env, cfg.seed, cfg.agent_options, cfg.device)
    if cfg.num_envs > 1 and acts_on_slots(cfg.agent):
        raise ConfigError("train", "num_envs", f"is {cfg.num_envs} for {cfg.agent!r}",
                          "1 (the parameterised view runs in this process)")
    if cfg.num_envs > 1 and external_loop(cfg.agent):
        raise ConfigError("train", "num_envs", f"is {cfg.num_envs} for {cfg.agent!r}",
                          "1 (the agent's own loop plays one env in this process)")
    if run_dir is not None:
        ck = latest_checkpoint(run_dir)
        if ck is not None:
            start, path = ck
            agent.load(path)
            log.info("resuming %s from %s (%d episodes done)", run_dir, path.name, start)
        else:
            log.info("resuming %s from the start (no checkpoint yet)", run_dir)
    else:
        run_dir = out / run_name(cfg)
        (run_dir / "checkpoints").mkdir(parents=True, exist_ok=False)
    write_run_config(run_dir, cfg, agent)
    elog = EpisodeLog(run_dir / "episodes.csv", run_dir / "tb")
    elog.truncate(start)
    hook = projection_hook(agent, env)
    if hook is not None and cfg.num_envs > 1:
        raise ConfigError("train", "num_envs", f"is {cfg.num_envs} with critic_input='projected'",
                          "1 (the projected critic reads the env's last projection in this process)")
    act = agent_act(agent, explore=True)

    def observe(t: Transition, stream: Any) -> None:
        if hook is not None:  # the transition's step is the env's last (the loops observe right after it)
            hook.capture(env)
            hook.remember(agent, t)
        agent.observe(t, stream)

    if cfg.init_search and start == 0:
        _search_start(cfg, env, agent, run_dir, progress)
    select = Selector(run_dir, cfg, start)
    if (cfg.select_initial or cfg.init_search) and cfg.select_every and start == 0:
        select(env, agent, 0)
    bar = _progress(range(start, cfg.episodes), progress, f"train {cfg.agent} on {cfg.scenario}", start, cfg.episodes)
    with CheckpointWriter(run_dir, cfg.keep_checkpoints) as ckpt:  # files written beside the training
        if external_loop(cfg.agent):  # the agent's loop plays episodes start.. on env; each one reported comes here

            def episode_done(ep: int, m: dict[str, float]) -> None:
                _log_episode(elog, bar, agent, ep, m)
                if hasattr(bar, "update"):
                    bar.update(1)
                if cfg.select_every and (ep + 1) % cfg.select_every == 0:
                    select(None, agent, ep + 1)  # in the selector's own env: the training env is mid-episode
                if (ep + 1) % cfg.checkpoint_every == 0 or ep + 1 == cfg.episodes:
                    ckpt.save(agent, ep + 1)

            if start < cfg.episodes:
                agent.learn(env, start, cfg.episodes, lambda ep: episode_seed(cfg.seed, ep), episode_done)
            if hasattr(bar, "close"):
                bar.close()
        elif cfg.num_envs == 1:
            for ep in bar:
                m = run_episode(env, act, episode_seed(cfg.seed, ep), observe)
                _log_episode(elog, bar, agent, ep, m)
                if cfg.select_every and (ep + 1) % cfg.select_every == 0:
                    select(env, agent, ep + 1)
                if (ep + 1) % cfg.checkpoint_every == 0 or ep + 1 == cfg.episodes:
                    ckpt.save(agent, ep + 1)
        else:  # batches of num_envs episodes; a checkpoint falls on a batch end so that resume repeats the run
            env.close()
            with SubprocEnvs(cfg.scenario, cfg.num_envs, cfg.alpha, cfg.env_options) as envs:
                for first in range(start, cfg.episodes, cfg.num_envs):
                    eps = list(range(first, min(first + cfg.num_envs, cfg.episodes)))
                    ms = run_episodes(envs, act, [episode_seed(cfg.seed, ep) for ep in eps], observe)
                    for ep, m in zip(eps, ms):
                        _log_episode(elog, None, agent, ep, m)
                    if hasattr(bar, "update"):
                        bar.update(len(eps))
                    done = eps[-1] + 1
                    if cfg.select_every and done // cfg.select_every > first // cfg.select_every:
                        select(None, agent, done)  # in its own env in this process (the training env is closed)
                    if done // cfg.checkpoint_every > first // cfg.checkpoint_every or done == cfg.episodes:
                        ckpt.save(agent, done)
            if hasattr(bar, "close"):
                bar.close()
    agent.save(run_dir / "final.pt")
    return run_dir


#: episode index of the search's first iteration in :func:`episode_seed` (apart from training episodes)
SEARCH_EPISODE = 900_000


def _search_start(cfg: RunConfig, env: Any, agent: Agent, run_dir: Path, progress: bool) -> None:
    """``RunConfig.init_search``: CEM over constant latents, then the agent starts at the best one."""
    seen: list[Transition] = []
    pop = cfg.init_search_pop
    iters = cfg.init_search // pop
    bar = _progress(range(iters * pop), progress, f"search a start for {cfg.agent} on {cfg.scenario}", 0, iters * pop)
    tick = getattr(bar, "update", None)

    def score(z: np.ndarray, seed: int) -> dict[str, float]:
        z32 = z.astype(np.float32)
        m = run_episode(env, lambda _o, _a: z32, seed, lambda t, _s: seen.append(t))
        if tick is not None:
            tick(1)
        return m

    res = cem_search(score, agent.act_dim, iters, pop, max(pop // 4, 1), cfg.init_search_std, seed=cfg.seed,
                     seeds_of=lambda i: [episode_seed(cfg.seed, SEARCH_EPISODE + i)])
    if hasattr(bar, "close"):
        bar.close()
    agent.start_at(res.latent)
    agent.prefill(seen)
    atomic_write_json(run_dir / "search.json", {"method": "cem", "pop": pop, "elite": max(pop // 4, 1),
                                                "init_std": cfg.init_search_std, **res.summary()})
    log.info("init_search: %d episodes, best constant latent scores %.4f (violations %d)", res.episodes, res.score,
             int(res.violations))


def _log_episode(elog: EpisodeLog, bar: Any, agent: Agent, ep: int, m: dict[str, float]) -> None:
    scalars = {k: v for k, v in m.items() if not isinstance(v, dict)}  # traffic's per_light stays out of the CSV
    elog.append({"episode": ep, **scalars, **agent.last_losses, "charts/steps": agent.steps})
    if hasattr(bar, "set_postfix"):
        bar.set_postfix(ret=f"{m['charts/episodic_return']:.3f}", viol=int(m.get("violations", m["cost/episode"])))


def _progress(it: Any, on: bool, desc: str, initial: int, total: int) -> Any:
    if not on:
        return it
    from tqdm.auto import tqdm  # lazy: progress bars only

    return tqdm(it, desc=desc, initial=initial, total=total, unit="ep", dynamic_ncols=True)


# ------------------------------------------------------------------------------------------------
# evaluate
# ------------------------------------------------------------------------------------------------
@dataclass
class EvalResult:
    source: str
    scenario: str
    controller: str
    episodes: list[dict[str, float]]
    exported: list[str]
    settings: dict[str, Any] = field(default_factory=dict)  # seed, episodes, alpha, env options of the evaluation
    normalisation: str | None = None  # assembly: which statistics standardise the objective (block, computed, cached)

    def summary(self) -> dict[str, Any]:
        keys = [k for k in self.episodes[0] if isinstance(self.episodes[0][k], (int, float))]
        mean = {k: float(np.mean([e[k] for e in self.episodes])) for k in keys}
        std = {k: float(np.std([e[k] for e in self.episodes])) for k in keys}
        out = {"source": self.source, "scenario": self.scenario, "controller": self.controller,
               "n_episodes": len(self.episodes), "settings": self.settings, "mean": mean, "std": std,
               "episodes": self.episodes, "exported": self.exported}
        return out | ({"normalisation": self.normalisation} if self.normalisation is not None else {})


def evaluate(source: str, policy: str | None = None, episodes: int | None = 5, seed: int = 10_000,
             alpha: float | None = None, export: str | Path | None = None, env_options: dict[str, Any] | None = None,
             policy_options: dict[str, Any] | None = None, scenario: str | None = None) -> EvalResult:
    """Evaluate a trained run (``source`` = run directory) or a named policy on a scenario.

    ``episodes=None``: one per day of a replayed session file of several days (the env's ``n_days``), else 5.
    The first episode's checkable record is exported to ``export`` when given. ``scenario`` (run directories): evaluate
    on another scenario of the run's domain, the run's env options kept but its network inputs
    (:mod:`cps_lirl.experiments.transfer`; spaces that differ are one UserError line).
    """
    if episodes is not None and episodes < 1:
        raise ConfigError("evaluate", "episodes", f"is {episodes}", "a positive integer")
    if alpha is not None:
        alpha = check_alpha(alpha)
    src = Path(source)
    env_options = dict(env_options or {})
    if policy is None:
        if source in SCENARIOS:
            raise UserError(f"evaluate {source}: give --policy NAME (allowed: {', '.join(POLICIES.names())}) "
                            "or a run directory")
        cfg = load_run_config(src)
        configure_torch(cfg.torch_threads)
        run_alpha = cfg.alpha if alpha is None else alpha
        target, run_opts, moved = transfer_options(cfg.scenario, scenario, cfg.env_options, env_options)
        env = make_agent_env(target, cfg.agent, run_alpha, **{**run_opts, **env_options})
        if moved:  # the policy's networks are sized by the trained spaces (the trained env is built, not run)
            trained_env = make_agent_env(cfg.scenario, cfg.agent, run_alpha, **cfg.env_options)
            try:
                check_spaces(trained_env, env, cfg.scenario, target)
            except UserError:
                env.close()
                raise
            finally:
                trained_env.close()
        agent = build_agent(cfg.agent, env, cfg.seed, cfg.agent_options, cfg.device)
        ck = src / "final.pt"
        if cfg.select_every and (src / "best.pt").is_file():
            ck = src / "best.pt"
        elif not ck.is_file():
            latest = latest_checkpoint(src)
            if latest is None:
                raise UserError(f"{src} has no final.pt and no checkpoint to evaluate")
            ck = latest[1]
        agent.load(ck)
        act = agent_act(agent, explore=False)
        scenario, controller = target, f"{cfg.agent} ({src.name})"
        if target != cfg.scenario:
            controller = f"{cfg.agent} ({src.name}, trained on {cfg.scenario})"
    else:
        if scenario is not None:
            raise UserError(f"evaluate {source}: --scenario is for run directories (a policy is evaluated on SOURCE)")
        SCENARIOS.entry(source)
        pol = POLICIES.build(policy, **(policy_options or {}))
        env = build_env(source, alpha, **{**getattr(pol, "env_options", {}), **env_options})
        scenario, controller = source, policy
        pol.reset(env, seed)
        raw_env = env.unwrapped if hasattr(env, "unwrapped") else env
        act = lambda o, a, mask=None: pol.act(raw_env, o, a, **({} if mask is None else {"mask": mask}))  # noqa: E731
    if episodes is None:
        days = getattr(env.unwrapped if hasattr(env, "unwrapped") else env, "n_days", None)
        episodes = days if days is not None and days > 1 else 5
        if days is not None and days > 1:
            log.info("evaluate: %d episodes, one per day of the session file", episodes)
    rows = []
    exported: list[str] = []
    for i in range(episodes):
        m = run_episode(env, act, seed + i)
        if policy is not None and hasattr(pol, "episode_info"):  # planners: solver status, bound, gap
            m.update(pol.episode_info())
        rows.append(m)
        if i == 0 and export is not None:
            target = env.unwrapped if hasattr(env, "unwrapped") else env
            exported = [str(p) for p in target.export_record(Path(export))]
    settings = {"seed": int(seed), "episodes": int(episodes), "alpha": alpha, "env_options": env_options}
    if policy is None and scenario != cfg.scenario:
        settings["trained_on"] = cfg.scenario
    res = EvalResult(str(source), scenario, controller, rows, exported, settings,
                     getattr(env.unwrapped if hasattr(env, "unwrapped") else env, "objective_normalisation", None))
    if export is not None:
        atomic_write_json(Path(export) / "evaluation.json", res.summary())
    if policy is None:
        # the latest evaluation, and one file per setting that is never overwritten by another setting
        atomic_write_json(src / "evaluation.json", res.summary())
        on = {"scenario": scenario} if scenario != cfg.scenario else {}  # another scenario: its own file
        atomic_write_json(src / "evaluations" / f"{evaluation_name(seed, episodes, alpha, {**on, **env_options})}.json",
                          res.summary())
    return res


def evaluation_name(seed: int, episodes: int, alpha: float | None, env_options: dict[str, Any] | None) -> str:
    """File stem of an evaluation's record under ``RUN/evaluations/``: its seed, episodes, alpha and env options."""
    parts = [f"seed{int(seed)}", f"n{int(episodes)}"]
    if alpha is not None:
        parts.append(f"alpha{float(alpha):g}")
    for k, v in sorted((env_options or {}).items()):
        parts.append(f"{k}={v}")
    return "_".join("".join(ch if ch.isalnum() or ch in "=.-" else "-" for ch in p) for p in parts)

