"""Subprocess environments: N copies of a registered scenario, one per child process.

libsumo runs one simulation per process, so environments that use it are vectorised across
processes.  :class:`SubprocEnvs` starts ``n`` children (``multiprocessing`` with the ``spawn``
start method: nothing of the parent's state, libsumo included, is inherited), each building its
env by scenario name and options, and talks to them over pipes.  Each child is driven by a
:class:`RemoteEnv` view that the episode loops of :mod:`cps_lirl.experiments.run` use like the
env itself: ``possible_agents`` / ``agents`` / ``observation_space`` / ``action_space`` as the
child's env reports them, requests sent with :meth:`RemoteEnv.send` and answered by
:meth:`RemoteEnv.recv`, so that all children compute at once.

Shutdown is clean on every path: :meth:`SubprocEnvs.close` (also on ``with`` exit, on an error in
a child, and on ``KeyboardInterrupt`` in the parent) asks each child to close its env, waits,
terminates a child that does not exit and joins it, so no zombie is left.  Children ignore
``SIGINT``: a Ctrl-C reaches the parent, which shuts them down.  A child whose parent disappears
sees its pipe close and exits.
"""

from __future__ import annotations

import multiprocessing as mp
import signal
import traceback
from typing import Any

from cps_lirl.domains.base import is_multiagent
from cps_lirl.errors import UserError
from cps_lirl.registry import make_env


class SubprocEnvError(UserError):
    """An environment failed in its child process; the message carries the child's error."""


def _worker(conn: Any, scenario: str, alpha: float | None, options: dict[str, Any]) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C and closes us
    env = None
    try:
        env = make_env(scenario, alpha, **options)
        if is_multiagent(env):
            meta = {"multiagent": True, "possible_agents": list(env.possible_agents),
                    "observation_space": {a: env.observation_space(a) for a in env.possible_agents},
                    "action_space": {a: env.action_space(a) for a in env.possible_agents}}
        else:
            meta = {"multiagent": False, "observation_space": env.observation_space,
                    "action_space": env.action_space}
        conn.send(("ok", meta))
        while True:
            try:
                cmd, arg = conn.recv()
            except EOFError:  # the parent is gone
                break
            if cmd == "close":
                break
            try:
                if cmd == "reset":
                    out = env.reset(seed=arg)
                elif cmd == "step":
                    out = env.step(arg)
                else:
                    raise ValueError(f"unknown command {cmd!r}")
                conn.send(("ok", (out, list(getattr(env, "agents", [])))))
            except Exception as e:
                conn.send(("error", f"{type(e).__name__}: {e}\n{traceback.format_exc()}"))
    except Exception as e:
        try:
            conn.send(("error", f"{type(e).__name__}: {e}\n{traceback.format_exc()}"))
        except (BrokenPipeError, OSError):
            pass
    finally:
        if env is not None:
            try:
                env.close()
            except Exception:
                pass
        conn.close()


class RemoteEnv:
    """The parent's view of one child's env (spaces, agents) with asynchronous requests."""

    def __init__(self, index: int, conn: Any, meta: dict[str, Any]) -> None:
        self.index = index
        self._conn = conn
        self._meta = meta
        self.possible_agents = list(meta.get("possible_agents", []))
        self.agents: list[str] = []
        if not meta["multiagent"]:
            self.observation_space = meta["observation_space"]
            self.action_space = meta["action_space"]
        else:
            self.observation_space = meta["observation_space"].__getitem__  # type: ignore[assignment]
            self.action_space = meta["action_space"].__getitem__  # type: ignore[assignment]

    @property
    def multiagent(self) -> bool:
        return bool(self._meta["multiagent"])

    def send(self, request: tuple[str, Any]) -> None:
        """``("reset", seed)`` or ``("step", action)``; the answer comes with :meth:`recv`."""
        self._conn.send(request)

    def recv(self) -> Any:
        """The answer of the child's env (``reset`` / ``step`` return value); updates ``agents``."""
        try:
            status, payload = self._conn.recv()
        except EOFError:
            raise SubprocEnvError(f"environment process {self.index} exited unexpectedly") from None
        if status != "ok":
            raise SubprocEnvError(f"environment process {self.index} failed: {payload}")
        out, self.agents = payload
        return out


class SubprocEnvs:
    """``n`` copies of ``scenario`` (built with :func:`cps_lirl.registry.make_env`) in child processes.

    Args:
        scenario: registered scenario name.
        n: number of child processes (>= 1).
        alpha: the scenario's trade-off weight, where it has one.
        options: environment keyword options.
        start_method: ``"spawn"`` (default) or ``"forkserver"``.
        timeout_s: seconds to wait for a child to start.
        close_timeout_s: seconds to wait for a child to exit on close before terminating it.
    """

    def __init__(self, scenario: str, n: int, alpha: float | None = None, options: dict[str, Any] | None = None,
                 start_method: str = "spawn", timeout_s: float = 120.0, close_timeout_s: float = 10.0) -> None:
        if int(n) < 1:
            raise ValueError(f"SubprocEnvs: n is {n}, expected a positive integer")
        self.timeout_s = timeout_s
        self.close_timeout_s = close_timeout_s
        ctx = mp.get_context(start_method)
        self._procs: list[Any] = []
        self._conns: list[Any] = []
        self.envs: list[RemoteEnv] = []
        try:
            for _ in range(int(n)):
                parent, child = ctx.Pipe()
                p = ctx.Process(target=_worker, args=(child, scenario, alpha, dict(options or {})), daemon=True)
                p.start()
                child.close()
                self._procs.append(p)
                self._conns.append(parent)
            for k, conn in enumerate(self._conns):
                if not conn.poll(timeout_s):
                    raise SubprocEnvError(f"environment process {k} did not start within {timeout_s:.0f} s")
                try:
                    status, payload = conn.recv()
                except EOFError:
                    self._procs[k].join(5)
                    raise SubprocEnvError(f"environment process {k} exited while starting (exit code "
                                          f"{self._procs[k].exitcode}; with the spawn start method a script "
                                          "must create environments under if __name__ == '__main__')") from None
                if status != "ok":
                    raise SubprocEnvError(f"environment process {k} failed to build {scenario}: {payload}")
                self.envs.append(RemoteEnv(k, conn, payload))
        except BaseException:
            self.close()
            raise

    def __len__(self) -> int:
        return len(self.envs)

    def __enter__(self) -> "SubprocEnvs":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    @property
    def pids(self) -> list[int]:
        return [p.pid for p in self._procs]

    def close(self) -> None:
        """Close every child's env and join the child (terminate it if it does not exit)."""
        for conn in self._conns:
            try:
                conn.send(("close", None))
            except (BrokenPipeError, OSError):
                pass
        for p in self._procs:
            p.join(self.close_timeout_s)
            if p.is_alive():
                p.terminate()
                p.join(5)
            if p.is_alive():
                p.kill()
                p.join()
        for conn in self._conns:
            conn.close()
        self._procs, self._conns = [], []

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:
            pass


__all__ = ["RemoteEnv", "SubprocEnvError", "SubprocEnvs"]
