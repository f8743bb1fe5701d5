"""Resume after SIGKILL, determinism across runs and workers, worker crashes.

(``--backend ray``, and its error without ray installed: test_ray_backend.py.)
"""

import random
import signal
import subprocess
import time

import pytest

from tests._support.lb_cli import (
    REPO,
    cmd,
    env,
    lb,
    load,
    records,
    run_smoke,
    strip_wall,
    write_agent,
)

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
    from scenarios.routes import suites

    x1 = float(suites.load("smoke").routes[1].waypoints[0][0])  # route 1's start
    agent = write_agent(tmp_path / "segv.py", f"ROUTE1_X = {x1!r}\n" + SEGFAULT)
    ckpt = tmp_path / "r.json"
    # In the worker's process (--agent-in-process) the agent's segfault kills the
    # worker: a simulator-side crash (in its own process it is "Agent crashed").
    p = run_smoke(
        ckpt, "--workers", "2", "--agent-in-process", agent=f"{agent}:Segfault"
    )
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


# ---------------------------------------------------------------- same run, by content
def _portable_args(d, *extra: str) -> list[str]:
    """A run whose every input file lives in folder ``d`` (two smoke routes)."""
    return ["run", "--routes", str(d / "routes.xml"), "--agent", "constant",
            "--agent-config", str(d / "agent.json"), "--scenarios",
            str(d / "scen.json"), "--routes-subset", "0-1", "--checkpoint",
            str(d / "r.json"), "-q", *extra]  # fmt: skip


@pytest.fixture(scope="module")
def portable(tmp_path_factory):
    """Folder ``a`` with the input files and the finished two-route checkpoint."""
    import shutil

    from scenarios import scenario_file
    from scenarios.routes.route_sets import DATA_DIR

    a = tmp_path_factory.mktemp("a")
    shutil.copy(DATA_DIR / "smoke.xml", a / "routes.xml")
    shutil.copy(scenario_file.all_file("Tiny"), a / "scen.json")
    (a / "agent.json").write_text('{"throttle": 0.4}\n')
    p = lb(*_portable_args(a))
    assert p.returncode == 0, p.stderr
    assert [r["index"] for r in records(a / "r.json")] == [0, 1]
    return a


def _interrupted_copy(a, b):
    """Copy folder ``a`` to ``b`` with the checkpoint cut back to its first route."""
    import json
    import shutil

    shutil.copytree(a, b)
    d = load(b / "r.json")
    d["_checkpoint"]["records"] = d["_checkpoint"]["records"][:1]
    d["_checkpoint"]["progress"] = [1, 2]
    d["_checkpoint"]["global_record"] = {}
    d["entry_status"] = "Started"
    (b / "r.json").write_text(json.dumps(d))
    return (b / "r.json").read_text()


def _without_paths(d: dict) -> dict:
    """A results dict without wall-clock fields and the paths of its input files."""
    d = strip_wall(d)
    d.pop("run", None)
    d.pop("scenarios", None)
    for r in d["_checkpoint"]["records"]:
        r.pop("scenarios", None)
    return d


def test_the_checkpoint_stores_the_input_hashes(portable):
    import hashlib

    inputs = load(portable / "r.json")["inputs"]

    def sha(name):
        return hashlib.sha256((portable / name).read_bytes()).hexdigest()

    assert inputs["routes"] == sha("routes.xml")
    assert inputs["scenarios"] == sha("scen.json")
    assert inputs["agent_config"] == sha("agent.json")
    assert inputs["agent"] == "constant"
    assert inputs["config"]["seed"] == 0 and inputs["config"]["scenarios"] == "file"
    assert len(inputs["config_sha256"]) == 64


def test_resume_accepts_the_same_files_from_another_directory(portable, tmp_path):
    b = tmp_path / "elsewhere"
    _interrupted_copy(portable, b)
    p = lb(*_portable_args(b, "--resume"))
    assert p.returncode == 0, p.stderr
    got, want = load(b / "r.json"), load(portable / "r.json")
    assert got["_checkpoint"]["progress"] == [2, 2]
    # Records name the scenario file they read (by path); all else is identical.
    assert _without_paths(got) == _without_paths(want)
    assert got["_checkpoint"]["records"][1]["scenarios"] == str(b / "scen.json")


def test_resume_refuses_an_edited_routes_file_with_the_same_route_count(
    portable, tmp_path
):
    b = tmp_path / "edited"
    before = _interrupted_copy(portable, b)
    xml = (b / "routes.xml").read_text()
    assert xml.count('x="-15.48"') == 1
    (b / "routes.xml").write_text(xml.replace('x="-15.48"', 'x="-14.98"'))  # 0.5 m
    p = lb(*_portable_args(b, "--resume"))
    assert p.returncode == 2, p.stderr
    (line,) = p.stderr.splitlines()
    assert line.startswith(f"leaderboard: error: --resume {b / 'r.json'}: expected a ")
    assert "checkpoint of the same run: got another routes file (sha256 " in line
    assert line.endswith("to fix, pass the same options and files, or start over "
                         "with --overwrite")  # fmt: skip
    assert (b / "r.json").read_text() == before


def test_resume_on_a_missing_checkpoint_is_an_error(portable, tmp_path):
    ckpt = tmp_path / "typo.json"
    p = lb(*_portable_args(portable, "--resume", "--checkpoint", str(ckpt)))
    assert p.returncode == 2
    assert p.stderr.splitlines() == [
        f"leaderboard: error: --resume: expected an existing checkpoint: got "
        f"'{ckpt}' (no such file); to fix, check --checkpoint or drop --resume to "
        "start a new run"
    ]
    assert not ckpt.exists()


def test_a_run_refuses_to_overwrite_results_without_overwrite(portable, tmp_path):
    b = tmp_path / "again"
    before = _interrupted_copy(portable, b)
    p = lb(*_portable_args(b))
    assert p.returncode == 2
    (line,) = p.stderr.splitlines()
    assert f"--checkpoint {b / 'r.json'}: expected a new results file" in line
    assert "--resume to continue that run, --overwrite to replace it" in line
    assert (b / "r.json").read_text() == before
    p = lb(*_portable_args(b, "--overwrite"))
    assert p.returncode == 0, p.stderr
    got, want = load(b / "r.json"), load(portable / "r.json")
    assert got["_checkpoint"]["progress"] == [2, 2]
    assert _without_paths(got) == _without_paths(want)


def test_resume_refuses_a_checkpoint_without_input_hashes(portable, tmp_path):
    import json

    b = tmp_path / "old"
    _interrupted_copy(portable, b)
    d = load(b / "r.json")
    del d["inputs"]
    (b / "r.json").write_text(json.dumps(d))
    p = lb(*_portable_args(b, "--resume"))
    assert p.returncode == 2
    assert "expected a checkpoint with the hashes of its input files" in p.stderr
    assert load(b / "r.json") == d
