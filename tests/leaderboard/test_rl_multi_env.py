"""The multi-ego route env: PettingZoo's API and seed tests, per-ego judging."""

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test, parallel_seed_test

from leaderboard.rl.multi_env import MultiRouteEnv


def _env(**kw):
    kw.setdefault("routes", "town05_tiny")
    kw.setdefault("bev_size", 48)
    kw.setdefault("px_per_m", 2.0)
    kw.setdefault("n_vehicles", 6)
    kw.setdefault("n_pedestrians", 4)
    return MultiRouteEnv(**kw)


def test_parallel_api():
    env = _env(n_egos=2)
    assert env.possible_agents == ["ego_0", "ego_1"]
    parallel_api_test(env, num_cycles=40)
    env.close()


def test_parallel_seed_determinism():
    parallel_seed_test(lambda: _env(n_egos=2), num_cycles=20)


def test_each_ego_drives_its_own_route_and_gets_its_record():
    env = _env(n_egos=2, render_mode="rgb_array", render_scale=2)
    obs, infos = env.reset(seed=5)
    assert infos["ego_0"]["route"] != infos["ego_1"]["route"]
    starts = [env.world.ego_state(i).position[:2] for i in range(2)]
    assert np.linalg.norm(starts[0] - starts[1]) >= 15.0
    assert obs["ego_0"]["bev"].shape == (7, 48, 48)
    # ego_1 sees ego_0 when near; the render puts both BEVs side by side.
    assert env.render().shape == (96, 192, 3)
    # ego_0 brakes in place, ego_1 drives hard right into the kerb side.
    done = {}
    for _ in range(400):
        acts = {a: np.array([0, 0, 1], np.float32) for a in env.agents}
        if "ego_1" in acts:
            acts["ego_1"] = np.array([1.0, 0.7, 0.0], np.float32)
        if "ego_0" in acts:
            acts["ego_0"] = np.array([0.0, 0.0, 1.0], np.float32)
        _, rew, term, trunc, info = env.step(acts)
        for a in term:
            if term[a]:
                done[a] = info[a]
        if "ego_1" in done:
            break
    assert done["ego_1"]["ended_by"].startswith("collision")
    assert done["ego_1"]["route_score"]["scores"]["score_penalty"] < 1.0
    assert env.agents == ["ego_0"]  # ego_0 is still on its route
    assert env.tasks["ego_0"].rc == pytest.approx(0.0, abs=1.0)
    env.close()


def test_routes_of_several_towns_are_refused():
    with pytest.raises(ValueError, match="routes of one town"):
        MultiRouteEnv(routes="training")
