"""``--backend ray`` on a two-node Ray cluster equals ``--workers 2`` (processes).

The test starts the cluster itself on this machine: ``ray start --head`` and a
second ``ray start --address 127.0.0.1:PORT`` node, each with one CPU, its own
ports and its own temp dir, both ``--block`` children of the test (stopped by
SIGTERM to those two processes only, never ``ray stop``, which would stop every
Ray on the machine). With one CPU a node, the two route actors (one CPU each)
must run on different nodes. Skipped without ray.
"""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from tests._support.lb_cli import env, load, run_smoke, strip_wall

NO_RAY = importlib.util.find_spec("ray") is None
pytestmark = pytest.mark.skipif(NO_RAY, reason="ray is an optional extra")

RAY = [sys.executable, "-m", "ray.scripts.scripts"]
START_S = 120.0  # a node's start-up on a loaded 2-core machine [s]


def _free_ports(n: int) -> list[int]:
    socks = []
    for _ in range(n):
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        socks.append(s)
    ports = [s.getsockname()[1] for s in socks]
    for s in socks:
        s.close()
    return ports


def _node_ports(p: list[int]) -> list[str]:
    """Explicit ports for a node's services (two nodes on one machine must differ)."""
    names = (
        "--node-manager-port",
        "--object-manager-port",
        "--dashboard-agent-listen-port",
        "--dashboard-agent-grpc-port",
        "--metrics-export-port",
        "--runtime-env-agent-port",
    )
    return [a for name, port in zip(names, p, strict=True) for a in (name, str(port))]


def _stop(procs: list[subprocess.Popen]) -> None:
    """SIGTERM each ``ray start --block`` (it stops its own node), then SIGKILL."""
    for p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGTERM)
    for p in procs:
        try:
            p.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()


def _alive_nodes(address: str) -> list[dict]:
    code = (
        "import json, ray\n"
        f"ray.init(address={address!r}, logging_level='ERROR', log_to_driver=False)\n"
        "print(json.dumps([n['Resources'] for n in ray.nodes() if n['Alive']]))\n"
        "ray.shutdown()\n"
    )
    p = subprocess.run(
        [sys.executable, "-c", code],
        env=env(),
        capture_output=True,
        text=True,
        timeout=START_S,
    )
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def cluster():
    """``(address, head temp dir, second node's temp dir)`` of a running 2-node Ray."""
    ports = _free_ports(15)
    tmp = [Path(tempfile.mkdtemp(prefix="rt", dir="/tmp")) for _ in range(2)]
    e = dict(env(), RAY_USAGE_STATS_ENABLED="0")
    common = [
        "--num-cpus",
        "1",
        "--object-store-memory",
        str(100 * 1024 * 1024),
        "--disable-usage-stats",
        "--block",
    ]
    address = f"127.0.0.1:{ports[0]}"
    head_cmd = [
        *RAY,
        "start",
        "--head",
        "--port",
        str(ports[0]),
        "--include-dashboard",
        "false",
        "--dashboard-port",
        str(ports[1]),
        "--ray-client-server-port",
        str(ports[2]),
        "--temp-dir",
        str(tmp[0]),
        *_node_ports(ports[3:9]),
        *common,
    ]
    node_cmd = [
        *RAY,
        "start",
        "--address",
        address,
        "--resources",
        json.dumps({"second_node": 1}),
        "--temp-dir",
        str(tmp[1]),
        *_node_ports(ports[9:15]),
        *common,
    ]
    procs: list[subprocess.Popen] = []
    logs = [open(t / "start.log", "w") for t in tmp]  # noqa: SIM115
    try:
        procs.append(
            subprocess.Popen(
                head_cmd,
                stdout=logs[0],
                stderr=subprocess.STDOUT,
                env=e,
                start_new_session=True,
            )  # fmt: skip
        )
        t0 = time.monotonic()
        while True:
            try:
                socket.create_connection(("127.0.0.1", ports[0]), 0.5).close()
                break
            except OSError:
                assert procs[0].poll() is None, (tmp[0] / "start.log").read_text()
                assert time.monotonic() - t0 < START_S, "ray head did not start"
                time.sleep(0.5)
        procs.append(
            subprocess.Popen(
                node_cmd,
                stdout=logs[1],
                stderr=subprocess.STDOUT,
                env=e,
                start_new_session=True,
            )  # fmt: skip
        )
        t0 = time.monotonic()
        while len(nodes := _alive_nodes(address)) < 2:
            assert procs[1].poll() is None, (tmp[1] / "start.log").read_text()
            assert time.monotonic() - t0 < START_S, f"second node missing: {nodes}"
            time.sleep(1.0)
        yield address, tmp[0], tmp[1], nodes
    finally:
        _stop(procs)
        for f in logs:
            f.close()
        for t in tmp:
            shutil.rmtree(t, ignore_errors=True)


def _actor_logs(temp_dir: Path) -> list[Path]:
    """The node's worker logs that name the route actor."""
    out = []
    for f in temp_dir.glob("session_*/logs/worker-*.out"):
        if "_RouteActor" in f.read_text(errors="replace"):
            out.append(f)
    return out


def test_two_node_ray_cluster_gives_the_workers_2_json(tmp_path, cluster):
    address, head_tmp, node_tmp, nodes = cluster
    assert len(nodes) == 2 and sum(n.get("CPU", 0) for n in nodes) == 2.0
    assert sum("second_node" in n for n in nodes) == 1
    ref_ckpt = tmp_path / "w2.json"
    p = run_smoke(ref_ckpt, "--workers", "2")
    assert p.returncode == 0, p.stderr
    ckpt = tmp_path / "ray.json"
    p = run_smoke(ckpt, "--backend", "ray", "--ray-address", address, "--workers", "2")
    assert p.returncode == 0, p.stderr
    ref, got = load(ref_ckpt), load(ckpt)
    assert got["_checkpoint"]["progress"] == [3, 3]
    hashes = [r["state_hash"] for r in got["_checkpoint"]["records"]]
    assert hashes == [r["state_hash"] for r in ref["_checkpoint"]["records"]]
    assert len(set(hashes)) == 3 and all(len(h) == 64 for h in hashes)
    scores = [r["scores"] for r in got["_checkpoint"]["records"]]
    assert scores == [r["scores"] for r in ref["_checkpoint"]["records"]]
    assert strip_wall(got) == strip_wall(ref)
    # One actor a node (one CPU each): both nodes ran routes.
    assert len(_actor_logs(head_tmp)) >= 1
    assert len(_actor_logs(node_tmp)) >= 1
