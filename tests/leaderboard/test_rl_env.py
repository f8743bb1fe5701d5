"""mjtown/Route-v0: the leaderboard's criteria as reward terms, on scripted drives."""

import json
import subprocess
import sys

import numpy as np
import pytest

from leaderboard import criteria
from leaderboard.criteria.base import InfractionType
from leaderboard.rl.route_env import RouteEnv
from leaderboard.rl.task import RewardConfig
from tests._support import lb_cli

EVENTS = ("red_light", "collision_static", "collision_vehicle", "stop_sign")


def pursuit(env, speed=6.0, look=5):
    """Pure pursuit on the dense route at ``speed`` [m/s] (steer positive right)."""
    st, d = env.world.ego_state(0), env.task.dense
    k = min(max(env.task.monitor.index, 0) + look, len(d.points) - 1)
    dx, dy = d.points[k, :2] - st.position[:2]
    c, s = np.cos(st.yaw), np.sin(st.yaw)
    lat, fwd = -dx * s + dy * c, dx * c + dy * s
    steer = float(np.clip(-2.0 * np.arctan2(5.8 * lat, fwd**2 + lat**2), -1, 1))
    e = speed - st.speed
    return np.array([steer, np.clip(0.3 * e, 0, 0.8), np.clip(-0.3 * e, 0, 1)])


def drive(env, pos, policy, seed=0, red=False, reward=None):
    if reward is not None:
        env.reward_config = reward
    env.reset(seed=seed, options={"route": pos})
    if red:  # every light red from the start
        sig = env.world.traffic.signals
        for i in range(sig.n_lights):
            sig.override(i, 0)
    steps, controls = [], []
    while True:
        a = np.asarray(policy(env), np.float32)
        controls.append([float(v) for v in a])
        _, r, term, trunc, info = env.step(a)
        steps.append((r, info))
        if term or trunc:
            return steps, controls


def event_rows(steps):
    return {
        k: [i for i, (_, inf) in enumerate(steps) if inf["terms"][k]]
        for k in EVENTS
        if any(inf["terms"][k] for _, inf in steps)
    }


@pytest.fixture(scope="module")
def env():
    """No NPCs (signals still cycle), every route driven to its leaderboard end."""
    e = RouteEnv(
        routes="town05_tiny", obs="measurements", n_vehicles=0, n_pedestrians=0,
        terminate_on=(),
    )  # fmt: skip
    yield e
    e.close()


def test_red_light_crossing_gives_the_red_light_term(env):
    steps, _ = drive(env, 10, pursuit, red=True, reward=RewardConfig(terminate_on=()))
    j = criteria.judge(env.task.log, env.task.road_map)
    red = [e.step for e in j.infractions if e.type.name == "TRAFFIC_LIGHT_INFRACTION"]
    assert event_rows(steps) == {"red_light": red} and len(red) == 1
    k = red[0]
    assert steps[k - 1][1]["terms"]["ip"] == 1.0
    assert steps[k][1]["terms"]["ip"] == pytest.approx(0.7)
    # CaRL reward: progress scaled by the penalty so far.
    for r, inf in steps[k : k + 50]:
        assert r == pytest.approx(inf["terms"]["progress"] * 0.7)
    last = steps[-1][1]
    assert last["ended_by"] == "completed" and last["terms"]["completed"] == 1.0
    sc = last["route_score"]["scores"]
    assert sc["score_penalty"] == pytest.approx(0.7)
    assert sc["score_route"] == pytest.approx(100.0)
    assert sc["score_composed"] == pytest.approx(70.0)
    # The progress terms sum to the scored RC / 100.
    total = sum(inf["terms"]["progress"] for _, inf in steps)
    assert total == pytest.approx(sc["score_route"] / 100.0)


def test_collision_gives_the_term_and_ends_the_episode(env):
    hard_right = lambda e: np.array([1.0, 0.7, 0.0])  # noqa: E731
    steps, _ = drive(env, 10, hard_right, reward=RewardConfig())  # collision ends
    j = criteria.judge(env.task.log, env.task.road_map)
    hit = [e.step for e in j.infractions if e.type == InfractionType.COLLISION_STATIC]
    assert (
        event_rows(steps)
        == {"collision_static": hit}
        == {"collision_static": [len(steps) - 1]}
    )
    last = steps[-1][1]
    assert last["ended_by"] == "collision_static"
    assert last["terms"]["ip"] == pytest.approx(0.65)
    rec = last["route_score"]
    assert rec["scores"]["score_penalty"] == pytest.approx(0.65)
    assert len(rec["infractions"]["collisions_layout"]) == 1
    # Without termination the route goes on to its leaderboard end, one collision.
    steps2, _ = drive(env, 10, hard_right, reward=RewardConfig(terminate_on=()))
    assert len(steps2) > len(steps)
    assert event_rows(steps2)["collision_static"] == [len(steps) - 1]


def test_30_m_off_route_ends_by_route_deviation(env):
    straight = lambda e: np.array([0.0, 0.5, 0.0])  # noqa: E731
    steps, _ = drive(env, 2, straight, reward=RewardConfig(kind="ds"))
    pts = env.task.dense.points[:, :2]
    pos = env.task.log.pos[:, :2]
    gap = np.linalg.norm(pos[:, None] - pts[None], axis=2).min(1)
    assert gap[-2] < 30.0 <= gap[-1]  # the step it passed 30 m is the last
    last = steps[-1][1]
    assert last["ended_by"] == "route_deviation"
    assert last["terms"]["route_deviation"] == 1.0
    rec = last["route_score"]
    assert rec["status"] == "Failed - Agent deviated from the route"
    assert len(rec["infractions"]["route_dev"]) == 1
    # The "ds" reward sums to the driving score / 100.
    total = sum(r for r, _ in steps)
    assert total == pytest.approx(rec["scores"]["score_composed"] / 100.0)
    assert 0.3 < total < 0.7


def test_final_score_equals_leaderboard_run(tmp_path):
    env = RouteEnv(routes="town05_tiny", obs="measurements", terminate_on=())
    try:
        steps, controls = drive(env, 10, pursuit, seed=0)
    finally:
        env.close()
    rec = steps[-1][1]["route_score"]
    ctrl = tmp_path / "controls.json"
    ctrl.write_text(json.dumps(controls))
    out = tmp_path / "results.json"
    agent = (
        str(lb_cli.REPO / "tests/leaderboard/fixtures/rl_replay_agent.py")
        + ":ReplayAgent"
    )
    p = lb_cli.lb(
        "run", "--routes", "town05_tiny", "--routes-subset", "10", "--seed", "0",
        "--agent", agent, "--agent-config", str(ctrl), "--agent-in-process",
        "--checkpoint", str(out), "-q",
    )  # fmt: skip
    assert p.returncode == 0, p.stderr[-2000:]
    lb_rec = lb_cli.records(out)[0]
    assert lb_rec["state_hash"] == rec["state_hash"]
    assert lb_rec["scores"] == rec["scores"]
    assert lb_rec["infractions"] == rec["infractions"]
    assert lb_rec["status"] == rec["status"]
    assert lb_rec["scores"]["score_route"] > 50.0  # it drove most of the route


def test_make_without_prior_import_passes_check_env():
    code = (
        "import sys, gymnasium\n"
        "assert 'sim' not in sys.modules and 'leaderboard.rl.route_env' not in "
        "sys.modules\n"
        "from gymnasium.utils.env_checker import check_env\n"
        "env = gymnasium.make('mjtown/Route-v0', routes='town05_tiny', obs='bev', "
        "n_vehicles=6, n_pedestrians=4)\n"
        "check_env(env.unwrapped, skip_render_check=True)\n"
        "o, _ = env.reset(seed=3)\n"
        "print(o['bev'].shape, o['bev'].dtype, o['measurements'].shape)\n"
    )
    p = subprocess.run(
        [sys.executable, "-W", "ignore", "-c", code], cwd="/tmp", env=lb_cli.env(),
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert p.returncode == 0, p.stderr[-2000:]
    assert p.stdout.strip().splitlines()[-1] == "(7, 192, 192) uint8 (15,)"


def test_routes_are_drawn_over_the_whole_suite():
    from leaderboard.rl.route_env import RouteSet

    rs = RouteSet("town05_tiny")
    picks = [rs.pick(np.random.default_rng(s)) for s in range(3000)]
    assert len(rs.positions) == 332 and min(picks) == 0 and max(picks) == 331
    assert len(set(picks)) > 320
    sub = RouteSet("town05_tiny", "20-29")
    assert {sub.pick(np.random.default_rng(s)) for s in range(200)} == set(
        range(20, 30)
    )


def test_bad_reward_settings_name_the_field():
    with pytest.raises(ValueError, match="reward: expected one of"):
        RewardConfig(kind="dense")
    with pytest.raises(ValueError, match="terminate_on: expected names"):
        RewardConfig(terminate_on=("crash",))
    with pytest.raises(ValueError, match="reward weights: expected terms"):
        RewardConfig.make({"speed": 1.0})
    assert RewardConfig.make({"progress": 1.0, "red_light": -1.0}).kind == "linear"
