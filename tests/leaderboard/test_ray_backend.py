"""``--backend ray``: same results as ``--workers 1``, resume, a dead actor, no ray."""

import importlib.util
import json
import subprocess
import sys

import pytest

from tests._support.lb_cli import (
    REPO,
    env,
    load,
    records,
    run_smoke,
    strip_wall,
    write_agent,
)

# The runs below start a local Ray (~8 s each on 2 cores); skipped without ray.
NO_RAY = importlib.util.find_spec("ray") is None
WHY = "ray is an optional extra: pip install -e '.[ray]'"

RAY2 = ("--backend", "ray", "--workers", "2")


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The smoke suite run in-process (``--workers 1``, the process backend)."""
    ckpt = tmp_path_factory.mktemp("ref") / "r.json"
    p = run_smoke(ckpt)
    assert p.returncode == 0, p.stderr
    return load(ckpt)


@pytest.mark.skipif(NO_RAY, reason=WHY)
def test_ray_two_actors_give_the_workers_1_json(tmp_path, reference):
    ckpt = tmp_path / "r.json"
    p = run_smoke(ckpt, *RAY2)
    assert p.returncode == 0, p.stderr
    got = load(ckpt)
    assert got["_checkpoint"]["progress"] == [3, 3]
    assert [r["index"] for r in got["_checkpoint"]["records"]] == [0, 1, 2]
    assert strip_wall(got) == strip_wall(reference)
    hashes = [r["state_hash"] for r in got["_checkpoint"]["records"]]
    assert len(set(hashes)) == 3 and all(len(h) == 64 for h in hashes)


@pytest.mark.skipif(NO_RAY, reason=WHY)
def test_ray_resume_runs_only_the_missing_routes(tmp_path, reference):
    ckpt = tmp_path / "r.json"
    part = json.loads(json.dumps(reference))
    part["_checkpoint"]["records"] = part["_checkpoint"]["records"][:1]
    part["_checkpoint"]["progress"] = [1, 3]
    part["_checkpoint"]["global_record"] = {}
    part["entry_status"] = "Started"
    ckpt.write_text(json.dumps(part))
    p = run_smoke(ckpt, "--resume", "--backend", "ray", "--workers", "1")
    assert p.returncode == 0, p.stderr
    assert strip_wall(load(ckpt)) == strip_wall(reference)


MIXED = """
import ctypes
import threading


class Mixed(AutonomousAgent):
    def sensors(self):
        return [{"type": "sensor.speedometer", "id": "speed"}]

    def set_route_info(self, info):
        self.index = info["index"]

    def run_step(self, input_data, timestamp):
        if self.index == 0:
            main = threading.current_thread() is threading.main_thread()
            raise RuntimeError(f"main thread {main}")
        if self.index == 1 and timestamp > 0.5:
            ctypes.string_at(0)  # route 1 only: kill the actor's process
        return Control(throttle=0.5)
"""


@pytest.mark.skipif(NO_RAY, reason=WHY)
def test_a_dead_actor_costs_only_its_route(tmp_path, reference):
    agent = write_agent(tmp_path / "mixed.py", MIXED)
    ckpt = tmp_path / "r.json"
    # In process: the segfault takes the actor down (in its own process, only the
    # agent's; tests/leaderboard/test_agent_process.py).
    p = run_smoke(ckpt, *RAY2, "--agent-in-process", agent=f"{agent}:Mixed")
    assert p.returncode == 0, p.stderr
    recs = records(ckpt)
    assert [r["index"] for r in recs] == [0, 1, 2]
    # The actor runs routes on its main thread (the SIGALRM step budget works).
    assert recs[0]["status"] == "Failed - Agent crashed"
    assert "RuntimeError: main thread True" in recs[0]["message"]
    assert recs[1]["status"] == "Failed - Simulation crashed"
    assert "ray actor died" in recs[1]["message"]
    # Route 2 ran on a healthy (or fresh) actor: the reference's record.
    want = strip_wall(reference["_checkpoint"]["records"][2])
    assert strip_wall(recs[2]) == want
    assert load(ckpt)["_checkpoint"]["progress"] == [3, 3]


def _run_without_ray(ckpt, *extra):
    """The CLI with ``import ray`` failing (as where the extra is not installed)."""
    code = (
        "import sys; sys.modules['ray'] = None\n"
        "from leaderboard.cli import main\n"
        "sys.exit(main(sys.argv[1:]))"
    )
    args = ["run", "--routes", "smoke", "--agent", "dummy", "--checkpoint", str(ckpt)]
    return subprocess.run(
        [sys.executable, "-c", code, *args, "-q", *extra],
        cwd=REPO,
        env=env(),
        capture_output=True,
        text=True,
        timeout=120,
    )


@pytest.mark.parametrize(
    "extra, needle",
    [
        (("--backend", "ray"), "pip install -e '.[ray]'` or use the default --backend"),
        (("--backend", "ray", "--ray-address", "no-port"), "--ray-address"),
        (("--ray-address", "auto"), "expected --backend ray"),
    ],
)
def test_bad_ray_use_is_one_line_exit_2(tmp_path, extra, needle):
    ckpt = tmp_path / "r.json"
    p = _run_without_ray(ckpt, *extra)
    assert p.returncode == 2, (p.stdout, p.stderr)
    lines = [x for x in p.stderr.splitlines() if x.strip()]
    assert len(lines) == 1 and lines[0].startswith("leaderboard: error:")
    assert needle in lines[0]
    assert not ckpt.exists()
