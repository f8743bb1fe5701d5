"""PettingZoo and Gymnasium contracts of the driving environments."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test, parallel_seed_test

import sim.gym_env  # noqa: F401 - registers mjtown/<Town>-v0 (the .pth does too)
from sim.env import DrivingParallelEnv
from sim.gym_env import DrivingEnv
from sim.traffic import TrafficConfig

SMALL_TRAFFIC = TrafficConfig(n_vehicles=4, n_pedestrians=3)


def _env(**kw):
    kw.setdefault("town", "Tiny")
    kw.setdefault("max_steps", 40)
    kw.setdefault("traffic", SMALL_TRAFFIC)
    return DrivingParallelEnv(**kw)


def test_parallel_api_with_two_egos_and_traffic():
    env = _env(n_egos=2)
    assert env.possible_agents[:2] == ["ego_0", "ego_1"]
    assert sum(a.startswith("npc_") for a in env.possible_agents) == 4
    assert sum(a.startswith("ped_") for a in env.possible_agents) == 3
    parallel_api_test(env, num_cycles=50)
    env.close()


def test_parallel_seed_determinism():
    parallel_seed_test(lambda: _env(n_egos=2), num_cycles=30)


def test_spaces_are_the_same_object_every_call():
    env = _env()
    for a in env.possible_agents:
        assert env.observation_space(a) is env.observation_space(a)
        assert env.action_space(a) is env.action_space(a)
    assert env.observation_space("ego_0") is not env.observation_space("npc_0")
    env.close()


def test_scripted_npcs_move_unless_driven():
    env = _env(max_steps=200)
    obs, _ = env.reset(seed=1)
    x0 = {a: obs[a][:2].copy() for a in env.npc_ids}
    for _ in range(60):  # 3 s; npc_0 is held at zero acceleration from rest
        obs, *_ = env.step(
            {
                "ego_0": np.array([0, 0, 1], np.float32),
                "npc_0": np.array([-8.0], np.float32),
            }
        )
    moved = [np.linalg.norm(obs[a][:2] - x0[a]) for a in env.npc_ids]
    assert moved[0] < 0.5  # braked hard the whole time
    assert max(moved[1:]) > 3.0  # scripted ones drive
    env.close()


def test_state_has_every_agent():
    env = _env(n_egos=2)
    env.reset(seed=0)
    assert env.state().shape == env.state_space.shape == (2 * 9 + 4 * 6 + 3 * 6,)
    env.close()


def test_ego_reward_is_metres_driven_forward():
    env = _env(traffic=None, max_steps=100)
    env.reset(seed=0, options={"spawn": 3})
    total = 0.0
    x0 = env.world.ego.state().position.copy()
    for _ in range(80):  # 4 s at full throttle: 0 -> 7 m/s takes about 3 s
        _, r, *_ = env.step({"ego_0": np.array([0.0, 1.0, 0.0], np.float32)})
        total += r["ego_0"]
    x1 = env.world.ego.state().position
    assert total == pytest.approx(np.linalg.norm(x1[:2] - x0[:2]), rel=0.05)
    assert total > 8.0
    env.close()


def test_gymnasium_env_checker_with_cameras():
    env = DrivingEnv(town="Tiny", sensors="paper", traffic=SMALL_TRAFFIC, max_steps=20)
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    assert obs["rgb"].shape == (300, 400, 3) and obs["rgb"].dtype == np.uint8
    assert obs["depth"].shape == (300, 400) and obs["seg"].dtype == np.int32
    env.close()


def test_registered_ids_make_the_env():
    env = gymnasium.make("mjtown/Tiny-v0", traffic=SMALL_TRAFFIC, max_steps=10)
    obs, _ = env.reset(seed=0)
    assert obs["state"].shape == (9,)
    obs, r, term, trunc, info = env.step(env.action_space.sample())
    assert np.isfinite(r) and not term
    env.close()


def test_parallel_env_defaults_match_the_gym_env():
    import inspect

    par = inspect.signature(DrivingParallelEnv).parameters
    gym_ = inspect.signature(DrivingEnv).parameters
    for k in ("town", "traffic", "sensors", "max_steps"):
        assert par[k].default == gym_[k].default, k
    assert par["traffic"].default == "default" and par["town"].default == "Town05"


def test_spawn_is_drawn_over_every_spawn_point():
    env = _env(traffic=None)
    pts = env.world.road_map.spawn_points
    for seed in (0, 1, 7):
        env.reset(seed=seed)
        k = int(np.random.default_rng(seed).integers(len(pts)))
        p = env.world.ego.state().position
        assert np.hypot(p[0] - pts[k].x, p[1] - pts[k].y) < 0.05
    env.close()
    # Town05's 454 points: the draw reaches them all (seed % 97 reached 97).
    draws = {int(np.random.default_rng(s).integers(454)) for s in range(5000)}
    assert len(draws) == 454


def test_render_is_configurable():
    env = _env(
        n_egos=2, traffic=None, render_mode="rgb_array", render_ego="ego_1",
        render_size=(60, 80),
    )  # fmt: skip
    env.reset(seed=0, options={"spawn": [0, 5]})
    img1 = env.render()
    assert img1.shape == (60, 80, 3) and img1.dtype == np.uint8
    env.render_ego = "ego_0"
    assert np.abs(env.render().astype(int) - img1).mean() > 5.0  # another view
    env.close()
    with pytest.raises(ValueError, match="render_ego"):
        _env(traffic=None, render_ego="ego_3")


ASYNC = """
import sys, numpy as np, gymnasium
from gymnasium.vector import AsyncVectorEnv
import sim.gym_env
def mk():
    return gymnasium.make("mjtown/Tiny-v0", sensors="cameras", traffic=None)
if sys.argv[1] == "parent-gl":  # this process holds EGL contexts before forking
    e = mk(); e.reset(seed=0); e.close()
venv = AsyncVectorEnv([mk, mk])  # fork on Linux
try:
    obs, _ = venv.reset(seed=0)
    for _ in range(3):
        obs, *_ = venv.step(np.tile([0.0, 0.5, 0.0], (2, 1)).astype(np.float32))
    print(obs["rgb"].shape, round(float(obs["rgb"].std()), 1))
except RuntimeError as exc:
    print("RuntimeError", exc)
finally:
    venv.close(terminate=True)
"""


def _async(mode: str) -> str:
    import os
    import subprocess
    import sys

    env = dict(os.environ, MUJOCO_GL="egl")
    p = subprocess.run(
        [sys.executable, "-W", "ignore", "-c", ASYNC, mode], env=env,
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert p.returncode == 0, p.stderr[-2000:]
    return p.stdout.strip().splitlines()[-1]


def test_async_vector_env_with_cameras_and_the_default_context():
    out = _async("clean")  # the parent built one env for the spaces: no GL yet
    shape, std = out.rsplit(" ", 1)
    assert shape == "(2, 300, 400, 3)" and float(std) > 10.0  # real pictures


def test_forked_gl_contexts_fail_with_the_fix_in_the_message():
    out = _async("parent-gl")
    assert out.startswith("RuntimeError expected a process that did not inherit GL")
    assert "context='spawn'" in out
