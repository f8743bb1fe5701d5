"""Resume after SIGKILL, determinism across runs and workers, worker crashes.

(``--backend ray``, and its error without ray installed: test_ray_backend.py.)
"""

import random
import signal
import subprocess
import time

import pytest
from lb_cli import REPO, cmd, env, load, records, run_smoke, strip_wall, write_agent

# The dummy agent stands still: every smoke route runs to its timeout (~60 s of
# simulated time, about 1200 steps), long enough to be killed mid-route.
DUMMY = ("--agent-budget", "30")


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    ckpt = tmp_path_factory.mktemp("full") / "r.json"
    p = run_smoke(ckpt, *DUMMY, agent="dummy")
    assert p.returncode == 0, p.stderr
    return load(ckpt)


def _kill_at_random_moment(ckpt, seed: int) -> int:
    """Start a run, SIGKILL it at a seeded random moment; records it had then."""
    rng = random.Random(seed)
    args = cmd("run", "--routes", "smoke", "--agent", "dummy", "--checkpoint",
               str(ckpt), "-q", *DUMMY)  # fmt: skip
    proc = subprocess.Popen(args, cwd=REPO, env=env(), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)  # fmt: skip
    t0 = time.monotonic()
    while not ckpt.exists() and time.monotonic() - t0 < 120:
        time.sleep(0.02)  # the fresh checkpoint is written before the first route
    time.sleep(rng.uniform(0.2, 3.5))
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    return len(records(ckpt))


@pytest.mark.parametrize("seed", [0, 1])
def test_sigkill_then_resume_gives_the_uninterrupted_records(
    tmp_path, uninterrupted, seed
):
    ckpt = tmp_path / "r.json"
    n_before = _kill_at_random_moment(ckpt, seed)
    assert 0 <= n_before <= 3
    d = load(ckpt)  # never a corrupted file: the kill leaves a valid checkpoint
    assert d["_checkpoint"]["progress"] == [n_before, 3]
    p = run_smoke(ckpt, "--resume", *DUMMY, agent="dummy")
    assert p.returncode == 0, p.stderr
    got = load(ckpt)
    assert got["_checkpoint"]["progress"] == [3, 3]
    assert [r["index"] for r in got["_checkpoint"]["records"]] == [0, 1, 2]
    assert strip_wall(got["_checkpoint"]["records"]) == strip_wall(
        uninterrupted["_checkpoint"]["records"]
    )
    assert strip_wall(got) == strip_wall(uninterrupted)


def test_resume_refuses_a_checkpoint_of_another_run(tmp_path, uninterrupted):
    ckpt = tmp_path / "r.json"
    import json

    ckpt.write_text(json.dumps(uninterrupted))
    p = run_smoke(ckpt, "--resume", "--seed", "5", agent="dummy")
    assert p.returncode == 2
    assert "same run" in p.stderr and "seed=0" in p.stderr
    assert load(ckpt) == uninterrupted
    # A finished checkpoint resumes to itself without running a route.
    p = run_smoke(ckpt, "--resume", *DUMMY, agent="dummy")
    assert p.returncode == 0
    assert strip_wall(load(ckpt)) == strip_wall(uninterrupted)


def test_same_seed_same_json_across_runs_and_workers(tmp_path):
    a, b, c = (tmp_path / f"{k}.json" for k in "abc")
    assert run_smoke(a).returncode == 0
    assert run_smoke(b).returncode == 0
    p = run_smoke(c, "--workers", "2")
    assert p.returncode == 0, p.stderr
    ja, jb, jc = (strip_wall(load(x)) for x in (a, b, c))
    assert ja == jb
    assert ja == jc
    hashes = [r["state_hash"] for r in ja["_checkpoint"]["records"]]
    assert len(set(hashes)) == 3  # three different routes, three trajectories
    d = (
        strip_wall(load(tmp_path / "d.json"))
        if run_smoke(tmp_path / "d.json", "--seed", "1").returncode == 0
        else None
    )
    assert d is not None
    assert [r["seed"] for r in d["_checkpoint"]["records"]] != [
        r["seed"] for r in ja["_checkpoint"]["records"]
    ]


SEGFAULT = """
import ctypes


class Segfault(AutonomousAgent):
    def sensors(self):
        return [{"type": "sensor.speedometer", "id": "speed"}]

    def run_step(self, input_data, timestamp):
        if abs(self._global_plan_world_coord[0][0][0] - ROUTE1_X) < 1.0 and \\
                timestamp > 0.5:
            ctypes.string_at(0)  # route 1 only: kill the worker process
        return Control(throttle=0.5)
"""


def test_a_crashed_worker_costs_only_its_route(tmp_path):
    from scenarios import suites

    x1 = float(suites.load("smoke").routes[1].waypoints[0][0])  # route 1's start
    agent = write_agent(tmp_path / "segv.py", f"ROUTE1_X = {x1!r}\n" + SEGFAULT)
    ckpt = tmp_path / "r.json"
    p = run_smoke(ckpt, "--workers", "2", agent=f"{agent}:Segfault")
    assert p.returncode == 0, p.stderr
    recs = records(ckpt)
    assert [r["index"] for r in recs] == [0, 1, 2]
    assert recs[1]["status"] == "Failed - Simulation crashed"
    assert "worker process died" in recs[1]["message"]
    assert recs[0]["status"] != "Failed - Simulation crashed"
    assert recs[2]["status"] != "Failed - Simulation crashed"
    # The other routes equal those of an in-process run of the plain agent.
    ref = tmp_path / "ref.json"
    assert run_smoke(ref).returncode == 0
    want = strip_wall(records(ref))
    got = strip_wall(recs)
    assert got[0] == want[0] and got[2] == want[2]
