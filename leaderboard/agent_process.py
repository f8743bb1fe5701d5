"""Where the agent runs: in its own process (the default) or in the evaluator's.

``open_agent`` gives the runner one agent per route behind one interface
(``sensors``, ``track``, ``set_global_plan``, ``begin``, ``step``, ``end``,
``destroy``):

* ``RemoteAgent`` (the default): the agent lives in a child process
  (``leaderboard.agent_child``) started with ``subprocess`` in its own session and
  its own temporary working directory, and kept between routes. It receives only
  its agent spec, its ``--agent-config`` path, the GNSS/world plan and, every
  step, its sensor readings: these cross by shared memory (one
  ``multiprocessing.shared_memory`` block per sensor id, reused from step to step
  and route to route; a reading that did not refresh is not copied again), the
  rest as small pickled messages over a socket. Any fault of the child — an
  exception or ``BaseException`` (``SystemExit``, ``KeyboardInterrupt``), an exit
  (``sys.exit``, ``os._exit``), a signal (SIGSEGV), running past the per-step
  budget (the child is killed) or past its memory limit — is an ``AgentError``
  (the route is "Failed - Agent crashed"); the child is replaced for the next
  route unless the fault was an ``Exception`` other than ``MemoryError``
  (module state then carries over, as it does in process). The memory limit is
  ``RLIMIT_DATA`` (private writable memory: heap and anonymous maps), not
  ``RLIMIT_AS``: PyTorch, OpenMP and CUDA reserve far more address space than they
  use, and the shared sensor buffers are not the agent's to pay for.
* ``LocalAgent``: the agent in this process (``--agent-in-process``, and always on
  the privileged track, whose agents read the live ``World``). The per-step
  budget is a SIGALRM timer; ``SystemExit`` and an agent's own
  ``KeyboardInterrupt`` are agent faults, a Ctrl-C from the user is not.

The parent alone writes checkpoints and records; the child never learns their
paths. It is not a sandbox: an agent can still write files by absolute path.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
from multiprocessing.connection import Connection
from multiprocessing.shared_memory import SharedMemory
from pathlib import Path

import numpy as np

from leaderboard import agents as ag
from worlds.errors import MjtownError

SETUP_TIMEOUT = 300.0  # [s] to start the child, build an agent, give it its plan
CLOSE_TIMEOUT = 5.0  # [s] for destroy() and a polite exit
MIN_BUFFER = 4096  # [bytes] smallest shared block
PAGE = 4096  # [bytes] the page size of copies' alignment rule (``aliases``)


def aliases(dst: int, src: int) -> bool:
    """True if copying ``src`` to ``dst`` (addresses) would run several times slower.

    On some CPUs (measured: AMD EPYC) a copy whose destination lies a few bytes
    *after* its source modulo 4096 runs ~15x slower (1 ms instead of 60 us for
    480 kB); copies stay clear of that band.
    """
    return 0 < (dst - src) % PAGE < 128


_PKG_ROOT = str(Path(__file__).resolve().parents[1])


class AgentError(MjtownError):
    """The agent failed at run time (raised, timed out, died or bad control)."""


class AgentSetupError(MjtownError):
    """The agent failed while being built (``__init__``/``setup``/``sensors``)."""


class _BudgetExceeded(BaseException):  # noqa: N818 - not an Exception on purpose
    """Raised by SIGALRM inside ``run_step``; BaseException so agents cannot eat it."""


@contextlib.contextmanager
def budget_alarm():
    """Install the SIGALRM handler once; yield ``arm(seconds)`` (0 disarms).

    ``arm(s)`` makes ``_BudgetExceeded`` raise in the main thread after ``s`` wall
    seconds; a no-op where SIGALRM cannot be used (threads, Windows).
    """
    usable = (
        hasattr(signal, "setitimer")
        and threading.current_thread() is threading.main_thread()
    )
    if not usable:
        yield lambda seconds: None
        return

    def _alarm(signum, frame):
        raise _BudgetExceeded()

    setitimer, real = signal.setitimer, signal.ITIMER_REAL

    def arm(seconds: float) -> None:
        setitimer(real, float(seconds))

    old = signal.signal(signal.SIGALRM, _alarm)
    try:
        yield arm
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, old)


class _SigintWatch:
    """Tells a user's Ctrl-C (SIGINT) from an agent raising ``KeyboardInterrupt``."""

    def __init__(self) -> None:
        self.watching = False
        self.user = False
        self.ignored = False

    def __enter__(self):
        # SIGINT ignored (e.g. a job started in the background by a shell): no
        # Ctrl-C can reach the evaluator, so a KeyboardInterrupt is the agent's.
        self.ignored = signal.getsignal(signal.SIGINT) is signal.SIG_IGN
        if (
            threading.current_thread() is threading.main_thread()
            and signal.getsignal(signal.SIGINT) is signal.default_int_handler
        ):
            signal.signal(signal.SIGINT, self._on_sigint)
            self.watching = True
        return self

    def _on_sigint(self, signum, frame):
        self.user = True
        raise KeyboardInterrupt

    def __exit__(self, *exc) -> None:
        if self.watching:
            signal.signal(signal.SIGINT, signal.default_int_handler)
            self.watching = False

    def agents_own(self) -> bool:
        """True if a ``KeyboardInterrupt`` just caught came from the agent."""
        return self.ignored or (self.watching and not self.user)


def fault_message(what: str, exc: BaseException) -> str:
    """``"run_step raised ValueError: bad"`` (the type alone if the text is empty)."""
    try:
        text = str(exc)
    except Exception:  # noqa: BLE001 - an exception whose str() fails
        text = ""
    name = type(exc).__name__
    return f"{what} raised {name}: {text}" if text else f"{what} raised {name}"


def _norm_track(track) -> str:
    track = getattr(track, "value", track)
    return track.lower() if isinstance(track, str) else str(track)


def runs_in_process(cls: type, config) -> bool:
    """Whether the agent of ``config`` runs here: asked for, or privileged."""
    if not getattr(config, "agent_process", True):
        return True
    track = config.track or getattr(cls, "track", ag.Track.SENSORS)
    return _norm_track(track) == ag.Track.PRIVILEGED


# ------------------------------------------------------------------ in process
class LocalAgent:
    """The agent instance in this process (see the module docstring).

    Attribute reads it does not define (``set_world``, ``set_route``,
    ``set_route_info``, ...) go to the agent.
    """

    in_process = True

    def __init__(self, cls: type, path_to_conf_file: str, budget: float) -> None:
        try:
            self.agent = ag.construct_agent(cls, path_to_conf_file)
            self._raw = self.agent.sensors()
        except (Exception, SystemExit) as exc:
            raise AgentSetupError(f"{type(exc).__name__}: {exc}") from exc
        self.budget = float(budget)
        self._kinds: dict[str, str] = {}
        self._alarm = None
        self._arm = None
        self._watch = _SigintWatch()

    def __getattr__(self, name: str):
        if name == "agent":  # not built (failed __init__)
            raise AttributeError(name)
        return getattr(self.agent, name)

    @property
    def track(self):
        """The agent's track attribute (default "sensors")."""
        return getattr(self.agent, "track", ag.Track.SENSORS)

    def sensors(self) -> list:
        """What the agent's ``sensors()`` returned."""
        return self._raw

    def set_global_plan(self, gps, world) -> None:
        """The agent's ``set_global_plan``."""
        self.agent.set_global_plan(gps, world)

    def begin(self, specs) -> None:
        """Arm the step budget and the Ctrl-C watch for the route's loop."""
        self._kinds = {s.id: s.type for s in specs}
        self._alarm = budget_alarm()
        self._arm = self._alarm.__enter__()
        self._watch.__enter__()

    def step(self, sensors: dict, frame: int, timestamp: float):
        """One ``run_step`` on ``{id: reading}``; its raw output, or ``AgentError``."""
        kinds = self._kinds
        input_data = {
            k: (frame, ag.carla_reading(kinds[k], v))
            for k, v in sensors.items()
            if k in kinds
        }
        arm = self._arm
        try:
            try:
                arm(self.budget)
                return self.agent.run_step(input_data, timestamp)
            finally:
                arm(0.0)
        except _BudgetExceeded:
            raise AgentError(
                f"run_step took more than its {self.budget:g} s budget"
            ) from None
        except KeyboardInterrupt:
            if not self._watch.agents_own():
                raise
            raise AgentError("run_step raised KeyboardInterrupt") from None
        except BaseException as exc:
            raise AgentError(fault_message("run_step", exc)) from exc

    def end(self) -> None:
        """Disarm what ``begin`` armed."""
        self._watch.__exit__(None, None, None)
        if self._alarm is not None:
            self._alarm.__exit__(None, None, None)
            self._alarm = None

    def destroy(self) -> None:
        """The agent's ``destroy`` (errors ignored)."""
        self.end()
        with contextlib.suppress(Exception, SystemExit):
            self.agent.destroy()


# ------------------------------------------------------------------ the child
def _attach_quietly(name: str) -> SharedMemory:
    """Attach a block without registering it (the creator alone unlinks it)."""
    from multiprocessing import resource_tracker

    register = resource_tracker.register
    resource_tracker.register = lambda *a, **k: None
    try:
        return SharedMemory(name=name)
    finally:
        resource_tracker.register = register


def _death(code: int | None) -> str:
    if code is None:
        return "stopped answering"
    if code < 0:
        try:
            return f"was killed by signal {signal.Signals(-code).name}"
        except ValueError:
            return f"was killed by signal {-code}"
    return f"exited with code {code}"


class AgentProcess:
    """The child process that hosts the agents of a run, and its sensor buffers.

    Started on first use and again after a fault; stopped by ``close``.

    Args:
        spec: the agent spec (``load_agent``); a file path is made absolute.
        memory_mb: the child's ``RLIMIT_DATA`` [MiB]; 0 for none.
    """

    def __init__(self, spec: str, memory_mb: float = 0.0) -> None:
        self.spec = _absolute_spec(spec)
        self.memory_mb = float(memory_mb or 0.0)
        self._proc: subprocess.Popen | None = None
        self._conn: Connection | None = None
        self._cwd: str | None = None
        self.buffers: dict[str, SharedMemory] = {}
        self.known: dict[str, str] = {}  # sensor id -> block name the child holds
        self.starts = 0  # children started (a replaced child adds one)

    @property
    def alive(self) -> bool:
        """True while a child is running."""
        return self._proc is not None and self._proc.poll() is None

    def start(self) -> None:
        """Start a child and load the agent class in it (``AgentSetupError``)."""
        self.kill()
        parent, child = socket.socketpair()
        self._cwd = tempfile.mkdtemp(prefix="mjtown-agent-")
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join(
            p for p in (_PKG_ROOT, env.get("PYTHONPATH", "")) if p
        )
        try:
            self._proc = subprocess.Popen(
                [sys.executable, "-m", "leaderboard.agent_child", str(child.fileno())],
                pass_fds=(child.fileno(),),
                cwd=self._cwd,
                env=env,
                stdin=subprocess.DEVNULL,
                start_new_session=True,  # a terminal's Ctrl-C is the parent's
            )
        finally:
            child.close()
        self._conn = Connection(parent.detach())
        self.starts += 1
        cwd = os.getcwd()
        init = {
            "spec": self.spec,
            "memory_mb": self.memory_mb,
            "sys_path": [p or cwd for p in sys.path],
        }
        msg = ("init", init)
        try:
            self.request(msg, SETUP_TIMEOUT, "loading the agent", AgentSetupError)
        except AgentSetupError:
            self.kill()  # a child without its agent class is of no use
            raise

    def request(self, msg: tuple, timeout: float, what: str, error: type):
        """Send ``msg`` and wait for the reply's payload.

        Raises:
            error: the agent raised (its one-line message), the child died, or no
                reply came within ``timeout`` [s] (the child is then killed).
        """
        if not self.alive or self._conn is None:
            raise error(f"the agent process {_death(self._exit_code())} before {what}")
        try:
            self._conn.send(msg)
            ready = self._conn.poll(timeout)
            reply = self._conn.recv() if ready else None
        except (EOFError, OSError):
            code = self._exit_code(wait=True)
            self.kill()
            raise error(f"the agent process {_death(code)} in {what}") from None
        if reply is None:
            self.kill()
            raise error(f"{what} took more than its {timeout:g} s budget")
        if reply[0] == "ok":
            return reply[1]
        _, message, fatal = reply
        if fatal:
            self.kill()
        raise error(message)

    def _exit_code(self, wait: bool = False) -> int | None:
        if self._proc is None:
            return None
        if wait:
            with contextlib.suppress(subprocess.TimeoutExpired):
                self._proc.wait(timeout=CLOSE_TIMEOUT)
        return self._proc.poll()

    def buffer(self, sid: str, nbytes: int) -> SharedMemory:
        """Sensor ``sid``'s shared block: ``nbytes`` fit from any offset < PAGE."""
        nbytes += PAGE
        shm = self.buffers.get(sid)
        if shm is None or shm.size < nbytes:
            if shm is not None:
                self._free(shm)
            shm = SharedMemory(create=True, size=max(MIN_BUFFER, nbytes + nbytes // 4))
            self.buffers[sid] = shm
        return shm

    @staticmethod
    def _free(shm: SharedMemory) -> None:
        with contextlib.suppress(Exception):
            shm.close()
        with contextlib.suppress(Exception):
            shm.unlink()

    def kill(self) -> None:
        """Kill the child (if any) and forget what it held."""
        if self._proc is not None:
            if self._proc.poll() is None:
                with contextlib.suppress(OSError):
                    self._proc.kill()
            with contextlib.suppress(Exception):
                self._proc.wait(timeout=CLOSE_TIMEOUT)
        if self._conn is not None:
            with contextlib.suppress(Exception):
                self._conn.close()
        if self._cwd is not None:
            shutil.rmtree(self._cwd, ignore_errors=True)
        self._proc = self._conn = self._cwd = None
        self.known.clear()

    def close(self) -> None:
        """Ask the child to exit (kill it if it does not), free the buffers."""
        if self.alive and self._conn is not None:
            with contextlib.suppress(Exception):
                self._conn.send(None)
                self._proc.wait(timeout=CLOSE_TIMEOUT)
        self.kill()
        for shm in self.buffers.values():
            self._free(shm)
        self.buffers.clear()


def _absolute_spec(spec: str) -> str:
    """``spec`` with a file path made absolute (the child has another cwd)."""
    spec = str(spec)
    if spec in ag.builtin_agents():
        return spec
    path, sep, cls = spec.rpartition(":")
    if not sep:
        path, cls = spec, ""
    if path.endswith(".py") or ("/" in path and not sep):
        path = str(Path(path).resolve())
        return f"{path}:{cls}" if cls else path
    return spec


class RemoteAgent:
    """One route's agent in the child process (see the module docstring)."""

    in_process = False

    def __init__(self, proc: AgentProcess, path_to_conf_file: str, budget: float):
        if not proc.alive:
            proc.start()
        conf = str(Path(path_to_conf_file).resolve()) if path_to_conf_file else ""
        out = proc.request(("new", conf), SETUP_TIMEOUT, "setup", AgentSetupError)
        self.proc = proc
        self.budget = float(budget)
        self._raw = out["sensors"]
        self.track = out["track"]
        self._kinds: dict[str, str] = {}
        self._kinds_sent = False
        self._last: dict[str, object] = {}
        self._done = False

    def sensors(self) -> list:
        """What the agent's ``sensors()`` returned (as pickled by the child)."""
        return self._raw

    def set_global_plan(self, gps, world) -> None:
        """The agent's ``set_global_plan`` in the child (``AgentSetupError``)."""
        msg = ("plan", gps, world)
        self.proc.request(msg, SETUP_TIMEOUT, "set_global_plan", AgentSetupError)

    def begin(self, specs) -> None:
        """Note the sensor types (sent with the first step)."""
        self._kinds = {s.id: s.type for s in specs}
        self._kinds_sent = False

    def step(self, sensors: dict, frame: int, timestamp: float):
        """One ``run_step`` in the child; its control, or ``AgentError``."""
        proc, kinds, last = self.proc, self._kinds, self._last
        changes = []
        for sid, arr in sensors.items():
            if sid not in kinds or last.get(sid) is arr:
                continue
            last[sid] = arr
            if not isinstance(arr, np.ndarray) or arr.dtype.hasobject:
                changes.append((sid, "obj", arr))
                continue
            shm = proc.buffer(sid, arr.nbytes)
            # The block is page-aligned: at its start unless that aliases the source.
            off = PAGE // 2 if aliases(0, arr.ctypes.data) else 0
            dst = np.ndarray(arr.shape, arr.dtype, buffer=shm.buf, offset=off)
            np.copyto(dst, arr)
            del dst
            name = None if proc.known.get(sid) == shm.name else shm.name
            proc.known[sid] = shm.name
            changes.append((sid, name, (arr.shape, arr.dtype.str, off)))
        gone = [sid for sid in last if sid not in sensors]
        for sid in gone:
            del last[sid]
            changes.append((sid, "del", None))
        extra = None if self._kinds_sent else kinds
        self._kinds_sent = True
        msg = ("step", frame, timestamp, changes, extra)
        try:
            out = proc.request(msg, self.budget, "run_step", AgentError)
        except AgentError:
            self._done = not proc.alive
            raise
        if isinstance(out, str):  # not a control: the child names its type
            raise AgentError(f"expected run_step to return a Control: got {out}")
        return out

    def end(self) -> None:
        """Nothing to disarm (the parent's wait is the budget)."""

    def destroy(self) -> None:
        """The agent's ``destroy`` in the child (errors ignored)."""
        if self._done or not self.proc.alive:
            return
        self._done = True
        with contextlib.suppress(AgentError):
            self.proc.request(("destroy",), CLOSE_TIMEOUT, "destroy", AgentError)


def open_agent(cls: type, config, proc: AgentProcess | None):
    """Build this route's agent where it belongs (see the module docstring).

    Args:
        cls: the agent class (``load_agent``; its class-level ``track`` decides).
        config: the ``RunConfig`` (``agent_config``, ``track``, ``step_budget``,
            ``agent_process``).
        proc: the run's ``AgentProcess`` (None when ``runs_in_process``).

    Raises:
        AgentSetupError: building or starting the agent failed.
    """
    budget = config.step_budget
    if proc is None or runs_in_process(cls, config):
        return LocalAgent(cls, config.agent_config, budget)
    agent = RemoteAgent(proc, config.agent_config, budget)
    if not config.track and _norm_track(agent.track) == ag.Track.PRIVILEGED:
        agent.destroy()  # set up as privileged: it needs the world, build it here
        return LocalAgent(cls, config.agent_config, budget)
    return agent
