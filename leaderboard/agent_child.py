"""The agent process: ``python -m leaderboard.agent_child FD`` (started by the runner).

It serves ``leaderboard.agent_process.AgentProcess`` over the socket ``FD``, one
request at a time, each answered ``("ok", payload)`` or ``("error", message,
fatal)``:

* ``("init", {"spec", "memory_mb", "sys_path"})``: take the evaluator's import
  path, set ``RLIMIT_DATA`` to ``memory_mb`` MiB (soft and hard), load the agent
  class (``load_agent``, which makes ``import carla`` work).
* ``("new", conf)``: build an agent (``construct_agent``); answer its ``sensors()``
  and ``track``.
* ``("plan", gps, world)``: ``set_global_plan``.
* ``("step", frame, timestamp, changes, kinds)``: read the changed sensors from
  their shared blocks (into last step's array when the agent kept no reference to
  it, else a new one: what an agent keeps never changes), call ``run_step`` and
  answer the control (a ``sim.types.Control``, or the type name of what was not
  one).
* ``("destroy",)``: ``destroy()``. ``None`` or a closed socket: exit.

``fatal`` is True for ``BaseException``s that are not ``Exception``s
(``SystemExit``, ``KeyboardInterrupt``) and for ``MemoryError``: the parent then
replaces this process. A thread exits the process when the parent dies.
"""

from __future__ import annotations

import os
import sys
import threading
import time
from multiprocessing.connection import Connection

_CONTROL_KEYS = ("steer", "throttle", "brake")
_PAGE = 4096


def _watch_parent(ppid: int) -> None:
    """Exit when the parent is gone (re-parented), checking once a second."""
    while True:
        time.sleep(1.0)
        if os.getppid() != ppid:
            os._exit(70)


def _limit_memory(memory_mb: float) -> None:
    if not memory_mb:
        return
    import resource

    limit = int(memory_mb * 2**20)
    soft, hard = resource.getrlimit(resource.RLIMIT_DATA)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_DATA, (limit, limit))


def _as_control(out):
    """``run_step``'s output as a ``Control`` (values unchanged), or its type name."""
    from sim.types import Control

    if type(out) is Control:
        return out
    try:
        vals = [float(getattr(out, k)) for k in _CONTROL_KEYS]
    except (AttributeError, TypeError, ValueError):
        return type(out).__name__
    return Control(
        *vals,
        bool(getattr(out, "hand_brake", False)),
        bool(getattr(out, "reverse", False)),
    )


class _Child:
    """The request handlers (see the module docstring)."""

    def __init__(self) -> None:
        self.cls = None
        self.agent = None
        self.kinds: dict[str, str] = {}
        self.values: dict[str, object] = {}
        self.blocks: dict = {}  # sensor id -> attached SharedMemory
        self.own: dict = {}  # sensor id -> (raw bytes, the array viewing them)
        self.memory_mb = 0.0

    def init(self, opts: dict):
        sys.path[:] = list(opts["sys_path"])
        self.memory_mb = float(opts.get("memory_mb") or 0.0)
        _limit_memory(self.memory_mb)
        from leaderboard import agents as ag

        self.cls = ag.load_agent(opts["spec"])
        return None

    def new(self, conf: str):
        from leaderboard import agents as ag

        self.destroy()
        self.kinds, self.values = {}, {}
        self.agent = ag.construct_agent(self.cls, conf)
        raw = self.agent.sensors()
        track = getattr(self.agent, "track", ag.Track.SENSORS)
        track = getattr(track, "value", track)
        return {
            "sensors": raw,
            "track": track if isinstance(track, str) else str(track),
        }

    def plan(self, gps, world):
        self.agent.set_global_plan(gps, world)

    def _read(self, sid: str, name, meta):
        import numpy as np

        from leaderboard import agents as ag
        from leaderboard.agent_process import _attach_quietly

        if name == "del":
            self.values.pop(sid, None)
            return
        if name == "obj":
            value = meta
        else:
            if name is not None:
                old = self.blocks.pop(sid, None)
                if old is not None:
                    old.close()
                self.blocks[sid] = _attach_quietly(name)
            shape, dtype, off = meta
            buf = self.blocks[sid].buf
            view = np.ndarray(shape, np.dtype(dtype), buffer=buf, offset=off)
            value = self._target(sid, view)
            np.copyto(value, view)
            del view
        self.values[sid] = ag.carla_reading(self.kinds.get(sid, ""), value)

    def _target(self, sid: str, view):
        """The array sensor ``sid``'s reading (``view``, in its block) is copied into.

        Last step's array when nothing but this process refers to it or to its
        memory (the agent kept neither it, a view of it, nor ``input_data``): no
        allocation and no page faults. Otherwise a new one, so what an agent keeps
        never changes. Arrays start half a page off the reading in its block,
        clear of the slow copies of ``agent_process.aliases``.
        """
        import numpy as np

        from leaderboard.agent_process import aliases

        shape, dtype = view.shape, view.dtype
        own = self.own.get(sid)
        if own is not None:
            raw, arr = own
            # References: the tuple, the local name, getrefcount's argument, and
            # self.values if it holds the array; raw: also arr's base.
            ours = 3 + (self.values.get(sid) is arr)
            if (
                arr.shape == shape
                and arr.dtype == dtype
                and sys.getrefcount(arr) == ours
                and sys.getrefcount(raw) == 4
                and not aliases(arr.ctypes.data, view.ctypes.data)
            ):
                return arr
            del raw, arr, own
        nbytes = int(np.prod(shape, dtype=np.int64)) * dtype.itemsize
        raw = np.empty(nbytes + _PAGE, np.uint8)
        off = (view.ctypes.data + _PAGE // 2 - raw.ctypes.data) % _PAGE
        arr = raw[off : off + nbytes].view(dtype).reshape(shape)
        self.own[sid] = (raw, arr)
        return arr

    def step(self, frame: int, timestamp: float, changes, kinds):
        if kinds is not None:
            self.kinds = dict(kinds)
        for sid, name, meta in changes:
            self._read(sid, name, meta)
        input_data = {k: (frame, v) for k, v in self.values.items()}
        return _as_control(self.agent.run_step(input_data, timestamp))

    def destroy(self):
        agent, self.agent = self.agent, None
        if agent is not None:
            agent.destroy()


def _message(what: str, exc: BaseException, memory_mb: float) -> str:
    from leaderboard.agent_process import fault_message

    msg = fault_message(what, exc)
    if isinstance(exc, MemoryError) and memory_mb:
        msg += f" (over the agent's {memory_mb:g} MiB limit, --agent-memory)"
    return msg


def serve(conn: Connection) -> None:
    """Answer requests until told to stop (see the module docstring)."""
    child = _Child()
    names = {"init": "loading the agent", "new": "setup", "plan": "set_global_plan",
             "step": "run_step", "destroy": "destroy"}  # fmt: skip
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            break
        if msg is None:
            break
        tag, args = msg[0], msg[1:]
        try:
            payload = getattr(child, tag)(*args)
            conn.send(("ok", payload))
        except BaseException as exc:  # every agent fault is reported, never raised
            fatal = not isinstance(exc, Exception) or isinstance(exc, MemoryError)
            try:
                conn.send(("error", _message(names[tag], exc, child.memory_mb), fatal))
            except (EOFError, OSError):
                break
    try:
        child.destroy()
    except BaseException:  # noqa: BLE001 - exiting anyway
        pass


def main(argv: list[str] | None = None) -> int:
    """Entry point: serve on the socket whose descriptor is ``argv[1]``."""
    argv = sys.argv if argv is None else argv
    conn = Connection(int(argv[1]))
    ppid = os.getppid()
    threading.Thread(target=_watch_parent, args=(ppid,), daemon=True).start()
    serve(conn)
    conn.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
