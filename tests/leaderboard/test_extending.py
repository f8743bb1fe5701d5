"""The recipes of docs/extending.md, followed: a toy criterion and a toy built-in agent.

The criterion is registered in this process and judged by a real in-process run;
the agent is registered the way an installed package registers one (an
``mjtown.agents`` entry point in its metadata) and run by the real CLI.
"""

from __future__ import annotations

import enum
import json
import math
import os

import numpy as np
import pytest

from leaderboard import evaluate, scoring
from leaderboard.criteria import Infraction, Kind, register
from leaderboard.criteria.base import at
from leaderboard.criteria.registry import DEFAULT_IP_ORDER, unregister
from leaderboard.record import EpisodeLog
from leaderboard.types import RunConfig
from tests._support.lb_cli import lb, load, records

SPEED = 1.0  # [m/s] the toy criterion's limit
PENALTY = 0.9


class Toy(enum.Enum):
    """The toy criterion's infraction type (its own enum: no edit elsewhere)."""

    FAST = "TOY_FAST"
    ENDED = "TOY_ENDED"


class FirstTimeFast:
    """One event on the first row faster than ``SPEED``."""

    name = "toy_fast"
    kinds = (Kind(Toy.FAST, key="toy_fast", penalty=PENALTY),)
    terminating = False
    ip_order = DEFAULT_IP_ORDER

    def detect(self, ctx):
        """The first judged row above the limit, if any."""
        log = ctx.log
        speed = np.linalg.norm(log.vel[: ctx.end + 1, :2], axis=1)
        rows = np.flatnonzero(speed > SPEED)
        if not len(rows):
            return []
        i = int(rows[0])
        msg = f"Agent drove faster than {SPEED} m/s at {at(log.pos[i])}"
        return [Infraction.located(Toy.FAST, i, float(log.t[i]), log.pos[i], msg)]


@pytest.fixture
def toy_criterion():
    register(FirstTimeFast)
    try:
        yield
    finally:
        unregister("toy_fast")


def test_a_registered_criterion_is_judged_scored_and_written(toy_criterion, tmp_path):
    assert scoring.INFRACTION_KEYS["toy_fast"] is Toy.FAST
    assert scoring.PENALTIES[Toy.FAST] == PENALTY
    ckpt = tmp_path / "r.json"
    cfg = RunConfig(
        routes="smoke",
        routes_subset="0",
        agent="constant",
        agent_process=False,
        checkpoint=str(ckpt),
    )
    evaluate.run(cfg, show_progress=False)
    (rec,) = records(ckpt)
    (msg,) = rec["infractions"]["toy_fast"]
    assert msg.startswith(f"Agent drove faster than {SPEED} m/s at (x=")
    # IP: the toy's factor times the built-in criteria's, counted from the record.
    ip = PENALTY
    for key, kind in scoring.INFRACTION_KEYS.items():
        if kind in scoring.PENALTIES and key != "toy_fast":
            ip *= scoring.PENALTIES[kind] ** len(rec["infractions"][key])
    assert rec["scores"]["score_penalty"] == pytest.approx(ip, abs=1e-12)
    assert rec["scores"]["score_penalty"] <= PENALTY
    ds = rec["scores"]["score_route"] * rec["scores"]["score_penalty"]
    assert rec["scores"]["score_composed"] == pytest.approx(ds, abs=1e-9)
    per_km = load(ckpt)["_checkpoint"]["global_record"]["infractions"]["toy_fast"]
    assert per_km > 0.0 and math.isfinite(per_km)


class Reason(enum.Enum):
    """The toy route-ending criterion's stop reason."""

    TOO_FAST = "toy_too_fast"


class _Above:
    """Fires on the first row faster than ``limit`` [m/s]."""

    def __init__(self, limit: float) -> None:
        self.limit = limit

    def update(self, t, pos, vel) -> bool:
        return math.hypot(float(vel[0]), float(vel[1])) > self.limit


class EndWhenFast:
    """Ends the route on the first row above 2 m/s (a terminating criterion)."""

    name = "toy_end_fast"
    kinds = (Kind(Toy.ENDED, key="toy_end_fast"),)
    terminating = True
    ip_order = DEFAULT_IP_ORDER
    stop_reason = Reason.TOO_FAST

    def tracker(self, route, road_map):
        """A fresh per-route tracker for the online monitor."""
        return _Above(2.0)

    def detect(self, ctx):
        """One event on the last row, if this criterion ended the route."""
        if ctx.end < 0 or self.stop_reason not in ctx.monitor.fired:
            return []
        e, log = ctx.end, ctx.log
        msg = f"Agent exceeded 2 m/s at {at(log.pos[e])}"
        return [Infraction.located(Toy.ENDED, e, float(log.t[e]), log.pos[e], msg)]


def test_a_registered_terminating_criterion_ends_the_route(tmp_path):
    register(EndWhenFast)
    try:
        ckpt, rec_dir = tmp_path / "r.json", tmp_path / "rec"
        cfg = RunConfig(
            routes="smoke",
            routes_subset="0",
            agent="constant",
            agent_process=False,
            checkpoint=str(ckpt),
            record=str(rec_dir),
        )
        evaluate.run(cfg, show_progress=False)
    finally:
        unregister("toy_end_fast")
    (rec,) = records(ckpt)
    assert rec["status"] == "Failed"  # no CARLA status for the toy's reason
    (msg,) = rec["infractions"]["toy_end_fast"]
    assert msg.startswith("Agent exceeded 2 m/s at (x=")
    (npz,) = rec_dir.glob("*.npz")
    log = EpisodeLog.load(npz)
    speed = np.hypot(log.vel[:, 0], log.vel[:, 1])
    assert len(log) == rec["steps"] and speed[-1] > 2.0 >= speed[:-1].max()
    assert 0.0 < rec["scores"]["score_route"] < 100.0


def test_unregistering_restores_carlas_nine_keys(toy_criterion):
    assert len(scoring.INFRACTION_KEYS) == 10
    unregister("toy_fast")
    try:
        assert list(scoring.INFRACTION_KEYS) == [
            "collisions_pedestrian",
            "collisions_vehicle",
            "collisions_layout",
            "red_light",
            "stop_infraction",
            "outside_route_lanes",
            "route_dev",
            "route_timeout",
            "vehicle_blocked",
        ]
    finally:
        register(FirstTimeFast)


def test_a_duplicate_criterion_is_refused(toy_criterion):
    with pytest.raises(ValueError, match="'toy_fast' is already registered"):
        register(FirstTimeFast)


TOY_AGENT = '''
from leaderboard.agents import ConstantAgent


class ToyAgent(ConstantAgent):
    """The constant agent's throttle 0.5, under another name."""
'''


def _install_toy_agent(site) -> None:
    """What ``pip install`` of a package declaring the entry point leaves."""
    info = site / "toy_agents-0.1.dist-info"
    info.mkdir(parents=True)
    (site / "toy_agents.py").write_text(TOY_AGENT)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: toy-agents\n")
    (info / "entry_points.txt").write_text(
        "[mjtown.agents]\ntoy = toy_agents:ToyAgent\n"
    )


def test_a_built_in_agent_from_an_entry_point_runs_by_name(tmp_path, monkeypatch):
    site = tmp_path / "site"
    _install_toy_agent(site)
    monkeypatch.setenv(
        "PYTHONPATH", str(site) + os.pathsep + os.environ.get("PYTHONPATH", "")
    )
    args = ("run", "--routes", "smoke", "--routes-subset", "0", "-q")
    toy = lb(*args, "--agent", "toy", "--checkpoint", str(tmp_path / "toy.json"))
    assert toy.returncode == 0, toy.stderr
    ref = lb(*args, "--agent", "constant", "--checkpoint", str(tmp_path / "const.json"))
    assert ref.returncode == 0, ref.stderr
    (a,) = records(tmp_path / "toy.json")
    (b,) = records(tmp_path / "const.json")
    assert a["state_hash"] == b["state_hash"] and len(a["state_hash"]) == 64
    assert a["scores"] == b["scores"]
    assert load(tmp_path / "toy.json")["run"]["agent"] == "toy"


TOY_CRITERION = """
import enum

import numpy as np

from leaderboard.criteria import Infraction, Kind
from leaderboard.criteria.registry import DEFAULT_IP_ORDER


class Toy(enum.Enum):
    FAST = "TOY_FAST"


class FirstTimeFast:
    name = "toy_fast"
    kinds = (Kind(Toy.FAST, key="toy_fast", penalty=0.9),)
    terminating = False
    ip_order = DEFAULT_IP_ORDER

    def detect(self, ctx):
        speed = np.linalg.norm(ctx.log.vel[: ctx.end + 1, :2], axis=1)
        rows = np.flatnonzero(speed > 1.0)
        if not len(rows):
            return []
        i = int(rows[0])
        p = ctx.log.pos[i]
        return [Infraction.located(Toy.FAST, i, float(ctx.log.t[i]), p, "fast")]
"""


def test_a_criterion_from_an_entry_point_is_judged_in_every_worker(tmp_path):
    site = tmp_path / "site"
    info = site / "toy_criteria-0.1.dist-info"
    info.mkdir(parents=True)
    (site / "toy_criteria.py").write_text(TOY_CRITERION)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: toy-criteria\n")
    (info / "entry_points.txt").write_text(
        "[mjtown.criteria]\ntoy_fast = toy_criteria:FirstTimeFast\n"
    )
    env = os.environ.get("PYTHONPATH", "")
    os.environ["PYTHONPATH"] = str(site) + os.pathsep + env
    try:
        p = lb(
            "run", "--routes", "smoke", "--routes-subset", "0-1", "--agent",
            "constant", "--workers", "2", "--checkpoint", str(tmp_path / "r.json"),
            "-q",
        )  # fmt: skip
    finally:
        os.environ["PYTHONPATH"] = env
    assert p.returncode == 0, p.stderr
    recs = records(tmp_path / "r.json")
    assert len(recs) == 2
    for rec in recs:  # each judged in its own worker process
        assert rec["infractions"]["toy_fast"] == ["fast"]
        ip = PENALTY
        for key, kind in scoring.INFRACTION_KEYS.items():
            if kind in scoring.PENALTIES:
                ip *= scoring.PENALTIES[kind] ** len(rec["infractions"][key])
        assert rec["scores"]["score_penalty"] == pytest.approx(ip, abs=1e-12)


def test_an_unknown_agent_lists_the_built_ins(tmp_path):
    p = lb("run", "--routes", "smoke", "--agent", "nosuch", "--checkpoint",
           str(tmp_path / "r.json"))  # fmt: skip
    assert p.returncode == 2
    line = p.stderr.strip().splitlines()[-1]
    assert "'constant'" in line and "'dummy'" in line and "'expert'" in line
    assert not (tmp_path / "r.json").exists()
    json.dumps(line)  # one plain line
