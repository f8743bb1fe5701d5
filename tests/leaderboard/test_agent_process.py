"""Agents in their own process, through the real CLI: faults, isolation, identity."""

import json
import os
import signal
from pathlib import Path

import numpy as np
import pytest

from leaderboard.agent_process import (
    AgentError,
    AgentProcess,
    RemoteAgent,
    runs_in_process,
)
from leaderboard.agents import DummyAgent, load_agent
from leaderboard.types import RunConfig
from sim.sensors.specs import SensorSpec
from tests._support.lb_cli import REPO, lb, load, records, strip_wall, write_agent

CARLA_AGENT = REPO / "tests" / "leaderboard" / "fixtures" / "carla_agent.py"

# Route k starts at x = 21 - 2k on Tiny's first straight and ends at x = -2.
STARTS = [21.0 - 2.0 * k for k in range(7)]
FAULTS = ["exit0", "os_exit1", "segfault", "keyboard_interrupt", "sleep10", "alloc4g"]
MESSAGES = {
    "exit0": "run_step raised SystemExit: 0",
    "os_exit1": "the agent process exited with code 1 in run_step",
    "segfault": "the agent process was killed by signal SIGSEGV in run_step",
    "keyboard_interrupt": "run_step raised KeyboardInterrupt",
    "sleep10": "run_step took more than its 1 s budget",
    "alloc4g": "run_step raised MemoryError",
}


def _default_sigint() -> None:
    """Ctrl-C reaches the evaluator even when the tests run with SIGINT ignored."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def short_routes(path: Path, starts=STARTS) -> Path:
    rows = ['<?xml version="1.0" encoding="utf-8"?>', "<routes>"]
    for k, x0 in enumerate(starts):
        rows += [
            f'  <route id="{k}" town="Tiny">',
            f'    <waypoint x="{x0:.2f}" y="2.30" z="0.00" yaw="-179.5"/>',
            '    <waypoint x="-2.00" y="2.10" z="0.00" yaw="-179.5"/>',
            "  </route>",
        ]
    path.write_text("\n".join([*rows, "</routes>"]))
    return path


@pytest.mark.parametrize("workers", [1, 2])
def test_every_agent_fault_crashes_only_its_route(tmp_path, workers):
    # Routes 0-5 each fault in run_step at step 5; route 6 is clean.
    routes = short_routes(tmp_path / "faults.xml")
    cfg = tmp_path / "agent.json"
    cfg.write_text(
        json.dumps({"faults": [[x, f] for x, f in zip(STARTS, FAULTS, strict=False)]})
    )
    ckpt = tmp_path / "r.json"
    p = lb(
        "run", "--routes", str(routes), "--agent", str(CARLA_AGENT),
        "--agent-config", str(cfg), "--checkpoint", str(ckpt), "--no-traffic",
        "--agent-budget", "1", "--agent-memory", "2048", "--workers", str(workers),
        "-q",
    )  # fmt: skip
    assert p.returncode == 0, p.stderr
    d = load(ckpt)
    recs = sorted(d["_checkpoint"]["records"], key=lambda r: r["index"])
    assert d["_checkpoint"]["progress"] == [7, 7]
    assert [r["index"] for r in recs] == list(range(7))
    for r, fault in zip(recs, FAULTS, strict=False):
        assert r["status"] == "Failed - Agent crashed", (fault, r)
        assert r["message"].startswith(MESSAGES[fault]), (fault, r["message"])
        assert r["steps"] == 4  # the 5th call faulted
    assert "2048 MiB limit" in recs[5]["message"]
    assert recs[4]["meta"]["duration_system"] < 6.0  # killed after 1 s, not 10
    assert recs[6]["status"] == "Completed"  # a fresh agent process drove it
    assert recs[6]["scores"]["score_route"] == 100.0
    assert d["entry_status"] == "Finished with agent errors"


IN_PROCESS_FAULTS = ["exit0", "keyboard_interrupt", "sleep10"]


def test_in_process_exits_and_an_agents_own_interrupt_are_agent_crashes(tmp_path):
    starts = STARTS[:3] + [STARTS[6]]
    routes = short_routes(tmp_path / "faults.xml", starts)
    cfg = tmp_path / "agent.json"
    faults = [[x, f] for x, f in zip(starts, IN_PROCESS_FAULTS, strict=False)]
    cfg.write_text(json.dumps({"faults": faults}))
    ckpt = tmp_path / "r.json"
    p = lb(
        "run", "--routes", str(routes), "--agent", str(CARLA_AGENT),
        "--agent-config", str(cfg), "--checkpoint", str(ckpt), "--no-traffic",
        "--agent-budget", "1", "--agent-in-process", "-q",
    )  # fmt: skip
    assert p.returncode == 0, p.stderr  # not 130: no Ctrl-C was pressed
    recs = records(ckpt)
    assert [r["status"] for r in recs] == ["Failed - Agent crashed"] * 3 + ["Completed"]
    for r, fault in zip(recs, IN_PROCESS_FAULTS, strict=False):
        assert r["message"].startswith(MESSAGES[fault]), r["message"]


SNOOP = """
import json, os


class Snoop(AutonomousAgent):
    def setup(self, path):
        self.out = json.loads(open(path).read())["out"]
        self.info = None
        open("results.json", "w").write("not json")  # its own cwd, not the run's

    def set_route_info(self, info):
        self.info = info

    def sensors(self):
        return [{"type": "sensor.speedometer", "id": "speed"},
                {"type": "sensor.other.gnss", "id": "gps"}]

    def run_step(self, input_data, timestamp):
        with open(self.out, "w") as f:
            json.dump({"cwd": os.getcwd(), "pid": os.getpid(),
                       "keys": sorted(input_data), "world": self.world is None,
                       "info": self.info, "speed": input_data["speed"][1]}, f)
        return Control(brake=1.0)
"""


def test_the_agent_runs_apart_sees_only_its_sensors_and_cannot_touch_results(
    tmp_path,
):
    agent = write_agent(tmp_path / "snoop.py", SNOOP)
    out = tmp_path / "seen.json"
    cfg = tmp_path / "snoop.json"
    cfg.write_text(json.dumps({"out": str(out)}))
    routes = short_routes(tmp_path / "one.xml", STARTS[6:])
    p = lb(
        "run", "--routes", str(routes), "--agent", f"{agent.name}:Snoop",
        "--agent-config", cfg.name, "--checkpoint", "results.json",
        "--no-traffic", "--agent-budget", "5", "-q", cwd=tmp_path,
    )  # fmt: skip
    assert p.returncode == 0, p.stderr
    seen = json.loads(out.read_text())
    assert Path(seen["cwd"]) != tmp_path and Path(seen["cwd"]).name.startswith(
        "mjtown-agent-"
    )
    assert not Path(seen["cwd"]).exists()  # removed with the agent process
    assert seen["pid"] != os.getpid() and seen["keys"] == ["gps", "speed"]
    assert seen["world"] is True and seen["info"] is None
    assert list(seen["speed"]) == ["speed"] and abs(seen["speed"]["speed"]) < 1e-3
    d = load(tmp_path / "results.json")  # the run's checkpoint, intact
    assert d["_checkpoint"]["progress"] == [1, 1]


def test_well_behaved_agent_gives_identical_results_in_and_out_of_process(tmp_path):
    routes = short_routes(tmp_path / "r.xml", STARTS[::6])
    out = {}
    for mode in ("process", "in-process"):
        ckpt = tmp_path / f"{mode}.json"
        extra = ["--agent-in-process"] if mode == "in-process" else []
        p = lb(
            "run", "--routes", str(routes), "--agent", str(CARLA_AGENT),
            "--checkpoint", str(ckpt), "-q", *extra,
        )  # fmt: skip
        assert p.returncode == 0, p.stderr
        out[mode] = load(ckpt)
    a, b = out["process"], out["in-process"]
    hashes = [r["state_hash"] for r in a["_checkpoint"]["records"]]
    assert len(set(hashes)) == 2 and all(len(h) == 64 for h in hashes)
    assert strip_wall(a) == strip_wall(b)


def test_privileged_agents_stay_in_process_others_go_out():
    expert = load_agent("expert")
    assert runs_in_process(expert, RunConfig())
    assert not runs_in_process(DummyAgent, RunConfig())
    assert runs_in_process(DummyAgent, RunConfig(agent_process=False))
    assert runs_in_process(DummyAgent, RunConfig(track="privileged"))
    assert not runs_in_process(expert, RunConfig(track="sensors"))


ECHO = """
class Echo(AutonomousAgent):
    def sensors(self):
        return [{"type": "sensor.camera.rgb", "id": "cam", "width": 8, "height": 4},
                {"type": "sensor.lidar.ray_cast", "id": "lidar"},
                {"type": "sensor.speedometer", "id": "speed"}]

    def run_step(self, input_data, timestamp):
        cam = input_data["cam"][1]
        lidar = input_data["lidar"][1]
        return Control(steer=float(cam[3, 7, 2]) / 255.0,
                       throttle=min(1.0, len(lidar) / 1000.0),
                       brake=input_data["speed"][1]["speed"] / 10.0)
"""


def test_sensor_buffers_are_reused_and_a_dead_child_is_replaced(tmp_path):
    f = write_agent(tmp_path / "echo.py", ECHO)
    proc = AgentProcess(f"{f}:Echo", memory_mb=2048)
    specs = [
        SensorSpec(type="sensor.camera.rgb", id="cam", width=8, height=4),
        SensorSpec(type="sensor.lidar.ray_cast", id="lidar"),
        SensorSpec(type="sensor.speedometer", id="speed"),
    ]
    try:
        agent = RemoteAgent(proc, "", budget=5.0)
        assert [s["id"] for s in agent.sensors()] == ["cam", "lidar", "speed"]
        agent.begin(specs)
        cam = np.zeros((4, 8, 3), np.uint8)
        names = []
        for k, n_points in enumerate((100, 400, 300, 300)):
            cam = cam.copy()
            cam[3, 7, 2] = 51 * k
            lidar = np.ones((n_points, 4), np.float32)
            c = agent.step({"cam": cam, "lidar": lidar,
                            "speed": np.array([2.5 * k])}, k, 0.05 * k)  # fmt: skip
            assert (c.steer, c.throttle, c.brake) == (k / 5, n_points / 1000, k / 4)
            names.append({s: b.name for s, b in proc.buffers.items()})
        assert len({n["cam"] for n in names}) == 1  # one block, reused
        # LiDAR, a reading plus a page of offset room, 25 % spare: 100 points
        # (1600 B) get 7120 B; 400 points (6400 B) a new block, 300 fit it.
        assert names[0]["lidar"] != names[1]["lidar"] == names[3]["lidar"]
        assert proc.buffers["lidar"].size == (6400 + 4096) * 5 // 4
        agent.destroy()
        # A child killed under the runner's feet: an AgentError, then a new child.
        agent = RemoteAgent(proc, "", budget=5.0)
        agent.begin(specs)
        os.kill(proc._proc.pid, 9)
        with pytest.raises(AgentError, match="killed by signal SIGKILL in run_step"):
            agent.step({"cam": cam}, 0, 0.0)
        assert not proc.alive and proc.starts == 1
        agent = RemoteAgent(proc, "", budget=5.0)
        assert proc.alive and proc.starts == 2
        agent.begin(specs)
        c = agent.step({"cam": cam, "lidar": lidar, "speed": np.array([5.0])}, 0, 0)
        assert c.brake == 0.5
    finally:
        proc.close()
    assert not proc.alive and proc.buffers == {}


SLOW = """
import os


class Slow(AutonomousAgent):
    def setup(self, path):
        with open(path) as f:
            self.out = f.read().strip()

    def sensors(self):
        return [{"type": "sensor.speedometer", "id": "speed"}]

    def run_step(self, input_data, timestamp):
        if not os.path.exists(self.out):
            with open(self.out, "w") as f:
                f.write(str(os.getpid()))
        time.sleep(0.05)
        return Control(brake=1.0)
"""


def _gone(pid: int, within: float) -> bool:
    import time

    t0 = time.monotonic()
    while time.monotonic() - t0 < within:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.05)
    return False


@pytest.mark.parametrize("how", ["ctrl-c", "kill -9"])
def test_the_user_stops_the_run_and_the_agent_process_goes_with_it(tmp_path, how):
    import signal
    import subprocess
    import time

    from tests._support.lb_cli import cmd, env

    agent = write_agent(tmp_path / "slow.py", SLOW)
    pid_file = tmp_path / "agent.pid"
    cfg = tmp_path / "slow.txt"
    cfg.write_text(str(pid_file))
    routes = short_routes(tmp_path / "one.xml", STARTS[:1])
    p = subprocess.Popen(
        cmd("run", "--routes", str(routes), "--agent", f"{agent}:Slow",
            "--agent-config", str(cfg), "--checkpoint", str(tmp_path / "r.json"),
            "--no-traffic", "-q"),
        cwd=tmp_path, env=env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        text=True, preexec_fn=_default_sigint,
    )  # fmt: skip
    try:
        t0 = time.monotonic()
        while not pid_file.exists() or not pid_file.read_text():
            assert p.poll() is None, p.communicate()
            assert time.monotonic() - t0 < 120
            time.sleep(0.05)
        child = int(pid_file.read_text())
        p.send_signal(signal.SIGINT if how == "ctrl-c" else signal.SIGKILL)
        out, err = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
    if how == "ctrl-c":  # the user's interrupt, not an agent crash
        assert p.returncode == 130, err
        assert "interrupted" in err
    else:
        assert p.returncode == -9
    assert _gone(child, within=5.0)  # killed by the evaluator, or saw it die


PARENT_ONLY = """
import os

if os.path.basename(os.getcwd()).startswith("mjtown-agent-"):
    raise ImportError("weights.bin not found next to " + os.getcwd())


class ParentOnly(AutonomousAgent):
    pass
"""


def test_an_agent_that_cannot_load_in_its_process_fails_set_up(tmp_path):
    from leaderboard.agent_process import AgentSetupError

    f = write_agent(tmp_path / "parent_only.py", PARENT_ONLY)
    assert load_agent(f"{f}:ParentOnly").__name__ == "ParentOnly"  # here it loads
    proc = AgentProcess(f"{f}:ParentOnly")
    try:
        with pytest.raises(AgentSetupError, match="raised ImportError: weights.bin"):
            RemoteAgent(proc, "", budget=5.0)
        assert not proc.alive and proc.starts == 1
    finally:
        proc.close()


def test_readings_are_refilled_in_place_only_when_the_agent_kept_nothing():
    from multiprocessing.shared_memory import SharedMemory

    from leaderboard.agent_child import _Child

    child = _Child()
    child.kinds = {"cam": "sensor.camera.rgb"}
    shm = SharedMemory(create=True, size=4096)
    src = np.ndarray((4, 8, 3), np.uint8, buffer=shm.buf)
    kept, ids = [], []
    try:
        for k, keep in enumerate([None, None, "array", "view", "input", None, None]):
            src[...] = k
            child._read("cam", shm.name if k == 0 else None, ((4, 8, 3), "|u1", 0))
            arr = child.values["cam"]
            assert int(arr.sum()) == 96 * k and arr.flags.writeable
            assert (arr.ctypes.data - src.ctypes.data) % 4096 == 2048  # no aliasing
            ids.append(id(arr))
            if keep == "array":
                kept.append((k, arr))
            elif keep == "view":
                kept.append((k, arr[:, :, :1]))
            elif keep == "input":  # the whole input_data, as a dict
                kept.append((k, {"cam": (k, arr)}))
            del arr
        # Refilled while nothing held it; a new array after each step that kept.
        assert ids[0] == ids[1] == ids[2] and ids[5] == ids[6]
        assert len({ids[2], ids[3], ids[4], ids[5]}) == 4
        for k, a in kept:  # what the agent kept never changed
            a = a["cam"][1] if isinstance(a, dict) else a
            assert int(a.min()) == int(a.max()) == k
    finally:
        child.values.clear()
        child.own.clear()
        for b in child.blocks.values():
            b.close()
        del src
        shm.close()
        shm.unlink()
