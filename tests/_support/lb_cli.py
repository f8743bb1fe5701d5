"""Helpers for the leaderboard CLI tests: run `python -m leaderboard`, read results."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
# Wall-clock fields: the only ones allowed to differ between identical runs.
WALL_KEYS = ("duration_system",)


def env() -> dict:
    e = dict(os.environ)
    e.setdefault("MUJOCO_GL", "egl")
    e["PYTHONPATH"] = str(REPO) + os.pathsep + e.get("PYTHONPATH", "")
    return e


def cmd(*args: str) -> list[str]:
    return [sys.executable, "-m", "leaderboard", *args]


def lb(*args: str, cwd=None, timeout: float = 240) -> subprocess.CompletedProcess:
    """Run the real CLI; returns the completed process (text output)."""
    return subprocess.run(
        cmd(*args),
        cwd=cwd or REPO,
        env=env(),
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def run_smoke(ckpt: Path, *extra: str, agent: str = "constant", **kw):
    """`leaderboard run --routes smoke` with a fast default agent, quiet."""
    return lb(
        "run",
        "--routes",
        "smoke",
        "--agent",
        agent,
        "--checkpoint",
        str(ckpt),
        "-q",
        *extra,
        **kw,
    )


def load(path: Path) -> dict:
    return json.loads(Path(path).read_text())


def records(path: Path) -> list[dict]:
    return load(path)["_checkpoint"]["records"]


def strip_wall(d):
    """A copy of a results dict without wall-clock fields."""
    if isinstance(d, dict):
        return {k: strip_wall(v) for k, v in d.items() if k not in WALL_KEYS}
    if isinstance(d, list):
        return [strip_wall(v) for v in d]
    return d


def write_agent(path: Path, body: str) -> Path:
    """Write an agent file (the body follows the standard imports)."""
    head = (
        "import time, math\n"
        "from leaderboard.agents import AutonomousAgent\n"
        "from sim.types import Control\n\n"
    )
    path.write_text(head + body)
    return path
