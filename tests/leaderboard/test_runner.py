"""RouteRunner through the real CLI: agent failures, rejection, set-up, privileged.

One runner keeps the world and the town's road map between routes (the criteria's
lane index and light geometry are cached per road map object): nothing of one
route may leak into the next one's record.
"""

import json

import numpy as np

from leaderboard.episode import actor_names, check_control
from leaderboard.jobs import plan_jobs
from leaderboard.runner import RouteRunner
from leaderboard.types import RunConfig
from tests._support.lb_cli import (
    lb,
    load,
    records,
    run_smoke,
    strip_wall,
    write_agent,
)

FAILING = """
ROUTES = [0]


class Failing(AutonomousAgent):
    def setup(self, path):
        self.k = ROUTES[0]
        ROUTES[0] += 1
        self.n = 0

    def sensors(self):
        return [{"type": "sensor.speedometer", "id": "speed"}]

    def run_step(self, input_data, timestamp):
        self.n += 1
        assert input_data["speed"][0] == self.n - 1  # CARLA's (frame, data)
        if self.n < 5:
            return Control(throttle=0.5)
        if self.k == 0:
            raise RuntimeError("boom")
        if self.k == 1:
            return Control(steer=float("nan"), throttle=0.5)
        time.sleep(5.0)  # over the 0.3 s budget
        return Control()
"""


def test_raise_nan_and_sleep_each_crash_the_route_and_the_run_goes_on(tmp_path):
    agent = write_agent(tmp_path / "failing.py", FAILING)
    ckpt = tmp_path / "r.json"
    p = run_smoke(ckpt, "--agent-budget", "0.3", agent=f"{agent}:Failing")
    assert p.returncode == 0, p.stderr
    recs = records(ckpt)
    assert [r["index"] for r in recs] == [0, 1, 2]
    assert [r["status"] for r in recs] == ["Failed - Agent crashed"] * 3
    msgs = [r["message"] for r in recs]
    assert "RuntimeError: boom" in msgs[0]
    assert "finite" in msgs[1]
    assert "budget" in msgs[2]
    # Scored with what was reached: 4 steps driven (the crash is on the 5th call).
    assert [r["steps"] for r in recs] == [4, 4, 4]
    for r in recs:
        assert 0.0 <= r["scores"]["score_route"] < 5.0
        assert r["scores"]["score_penalty"] == 1.0
    d = load(ckpt)
    assert d["entry_status"] == "Finished with agent errors"
    assert d["eligible"] is True


def test_invalid_sensors_reject_the_entry_and_stop(tmp_path):
    cfg = tmp_path / "agent.json"
    cams = [{"type": "sensor.camera.rgb", "id": f"cam{i}"} for i in range(5)]
    cfg.write_text(json.dumps({"sensors": cams}))
    ckpt = tmp_path / "r.json"
    p = run_smoke(ckpt, "--agent-config", str(cfg))
    assert p.returncode == 1
    d = load(ckpt)
    assert d["entry_status"] == "Rejected"
    assert d["eligible"] is False
    recs = d["_checkpoint"]["records"]
    assert len(recs) == 1  # the run stopped at the first route
    assert recs[0]["status"] == "Failed - Agent's sensors were invalid"
    assert "at most 4" in recs[0]["message"]


def test_depth_camera_rejected_on_sensors_track_accepted_on_rgbd(tmp_path):
    cfg = tmp_path / "agent.json"
    sens = [{"type": "sensor.camera.depth", "id": "depth", "width": 32, "height": 24}]
    cfg.write_text(json.dumps({"sensors": sens, "throttle": 0.0, "brake": 1.0}))
    p = run_smoke(tmp_path / "a.json", "--agent-config", str(cfg))
    assert p.returncode == 1
    assert load(tmp_path / "a.json")["entry_status"] == "Rejected"
    p = run_smoke(
        tmp_path / "b.json",
        "--agent-config",
        str(cfg),
        "--track",
        "rgbd",
        "--routes-subset",
        "0",
        "--agent-budget",
        "5",
    )
    assert p.returncode == 0, p.stderr
    d = load(tmp_path / "b.json")
    assert d["track"] == "rgbd"
    assert d["sensors"] == ["carla_camera"]
    assert d["_checkpoint"]["records"][0]["status"] == "Failed - Agent timed out"


SETUP_FAILS = """
class SetupFails(AutonomousAgent):
    def setup(self, path):
        raise OSError("no weights at " + repr(path))
"""


def test_agent_setup_failure_is_recorded_and_next_route_runs(tmp_path):
    agent = write_agent(tmp_path / "setup_fails.py", SETUP_FAILS)
    ckpt = tmp_path / "r.json"
    p = run_smoke(ckpt, agent=f"{agent}:SetupFails")
    assert p.returncode == 0, p.stderr
    recs = records(ckpt)
    assert len(recs) == 3
    assert {r["status"] for r in recs} == {"Failed - Agent couldn't be set up"}
    assert "no weights" in recs[0]["message"]
    assert load(ckpt)["entry_status"] == "Finished with agent errors"


PRIVILEGED = """
import numpy as np


class Follower(AutonomousAgent):
    track = "privileged"

    def sensors(self):
        return []

    def run_step(self, input_data, timestamp):
        # Pure pursuit on the dense route, from ground truth.
        st = self.world.ego.state()
        pts = self.route.points
        d = np.linalg.norm(pts[:, :2] - st.position[:2], axis=1)
        k = min(int(np.argmin(d)) + 6, len(pts) - 1)
        dx, dy = pts[k, :2] - st.position[:2]
        ang = math.atan2(dy, dx) - st.yaw
        ang = (ang + math.pi) % (2 * math.pi) - math.pi
        steer = max(-1.0, min(1.0, -1.5 * ang))  # CARLA: + steers right
        throttle = 0.5 if st.speed < 5.0 else 0.0
        return Control(steer=steer, throttle=throttle)
"""


def test_privileged_agent_gets_world_and_route_and_completes(tmp_path):
    agent = write_agent(tmp_path / "follower.py", PRIVILEGED)
    ckpt = tmp_path / "r.json"
    p = run_smoke(ckpt, "--no-traffic", agent=f"{agent}:Follower")
    assert p.returncode == 0, p.stderr
    d = load(ckpt)
    assert d["track"] == "privileged"
    recs = d["_checkpoint"]["records"]
    assert [r["status"] for r in recs] == ["Completed"] * 3
    assert [r["scores"]["score_route"] for r in recs] == [100.0] * 3


def test_check_control_rejects_nan_and_out_of_range():
    from sim.types import Control

    assert check_control(Control(0.1, 0.2, 0.0)) == Control(0.1, 0.2, 0.0)
    for bad in (
        Control(float("nan")),
        Control(1.5),
        Control(0, -0.1),
        Control(0, 0, 2),
    ):
        try:
            check_control(bad)
        except Exception as exc:
            assert type(exc).__name__ == "AgentError"
        else:
            raise AssertionError(f"accepted {bad}")


def test_runner_in_process_contacts_name_actors():
    # The smoke town: geoms of snapshot actors carry the actor's id, the rest
    # (the town's own geometry) is static.
    cfg = RunConfig(routes="smoke", agent="constant", routes_subset="2")
    runner = RouteRunner(cfg)
    job = plan_jobs(cfg, runner.suite)[0]
    res = runner.run_job(job)
    world = runner._world
    names = actor_names(world)
    assert len(names) == world.model.ngeom
    npc = [n for n in names if n.startswith("traffic/vehicle/")]
    assert len(set(npc)) == world.traffic.n_vehicles
    tab = world.actor_table
    for g in (int(tab.vehicle_rows.start), int(tab.vehicle_rows.stop) - 1):
        geoms = np.flatnonzero(tab.geom_row == g)
        assert len(geoms) and {names[k] for k in geoms} == {tab.ids[g]}
    assert all(n in tab.ids or n.startswith("static:") for n in names)
    assert "ego/0" in names
    assert res.record["index"] == 0 and res.steps > 0
    assert np.isfinite(res.record["scores"]["score_composed"])
    runner.close()


def test_a_reused_runner_gives_each_routes_fresh_record():
    cfg = RunConfig(routes="smoke", agent="constant", agent_process=False)
    runner = RouteRunner(cfg)
    try:
        jobs = plan_jobs(cfg, runner.suite)
        assert len(jobs) == 3
        reused = [runner.run_job(j) for j in jobs]
        rm = runner.road_map("Tiny")
        assert runner.road_map("Tiny") is rm  # one road map per town, loaded once
        assert runner._world.road_map is rm  # the World's too (the catalogue's)
    finally:
        runner.close()
    fresh = []
    for j in jobs:
        r = RouteRunner(cfg)
        try:
            fresh.append(r.run_job(j))
        finally:
            r.close()
    hashes = [r.state_hash for r in reused]
    assert hashes == [r.state_hash for r in fresh]
    assert len(set(hashes)) == 3 and all(len(h) == 64 for h in hashes)
    assert [r.steps for r in reused] == [r.steps for r in fresh]
    assert all(r.steps > 100 for r in reused)
    assert [strip_wall(r.record) for r in reused] == [
        strip_wall(r.record) for r in fresh
    ]


def test_expert_scores_the_smoke_suite(tmp_path):
    ckpt = tmp_path / "r.json"
    p = run_smoke(ckpt, agent="expert")
    assert p.returncode == 0, p.stderr
    d = load(ckpt)
    assert d["entry_status"] == "Finished" and d["track"] == "privileged"
    recs = d["_checkpoint"]["records"]
    # No infraction on any route: a clean expert in traffic (IP = 1).
    assert [r["scores"]["score_penalty"] for r in recs] == [1.0, 1.0, 1.0]
    assert [r["status"] for r in recs] == ["Completed"] * 3
    assert [r["scores"]["score_composed"] for r in recs] == [100.0] * 3
    assert d["_checkpoint"]["global_record"]["scores"]["score_composed"] == 100.0


ROUTES_XML = """<?xml version="1.0" encoding="utf-8"?>
<routes>
  <route id="7" town="Tiny">
    <waypoint x="-7.66" y="2.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-84.64" y="-6.87" z="0.00" pitch="0.0" roll="0.0" yaw="-120.2"/>
  </route>
  <route id="8" town="Tiny">
    <waypoint x="500.0" y="500.0" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="-84.64" y="-6.87" z="0.00" pitch="0.0" roll="0.0" yaw="-120.2"/>
  </route>
  <route id="9" town="Tiny">
    <waypoint x="-7.66" y="2.10" z="0.00" pitch="0.0" roll="0.0" yaw="-179.5"/>
    <waypoint x="-84.64" y="-6.87" z="0.00" pitch="0.0" roll="0.0" yaw="-120.2"/>
  </route>
</routes>
"""


def test_a_routes_file_with_an_off_road_route_is_refused_before_any_route(tmp_path):
    xml = tmp_path / "my_routes.xml"
    xml.write_text(ROUTES_XML)
    ckpt = tmp_path / "r.json"
    p = lb(
        "run",
        "--routes",
        str(xml),
        "--agent",
        "constant",
        "--checkpoint",
        str(ckpt),
        "-q",
    )
    assert p.returncode == 2  # bad input, not "Simulation crashed"
    (line,) = p.stderr.splitlines()
    assert line.startswith(f"leaderboard: error: {xml}:8: <waypoint> x, y:")
    assert "route 8" in line and "off the road in Tiny" in line
    assert not ckpt.exists()  # no route ran
