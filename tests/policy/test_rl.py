"""PPO on Route-v0: the leaderboard agent sees what the env showed in training."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("stable_baselines3")

REPO = Path(__file__).resolve().parents[2]
ENV = dict(
    routes="town05_tiny", obs="bev", bev_size=48, px_per_m=2.0, action="accel",
    terminate_on=[],
)  # fmt: skip


def _model(tmp_path: Path):
    import torch
    from stable_baselines3 import PPO

    from leaderboard.rl.route_env import RouteEnv
    from policy.rl.features import BevExtractor

    env = RouteEnv(**ENV)
    model = PPO(
        "MultiInputPolicy", env, n_steps=64, batch_size=32, seed=0, device="cpu",
        policy_kwargs=dict(features_extractor_class=BevExtractor),
    )  # fmt: skip
    with torch.no_grad():  # drive: steer straight, accelerator half down
        model.policy.action_net.bias[:] = torch.tensor([0.0, 0.5])
    model.save(tmp_path / "model.zip")
    (tmp_path / "rl_config.json").write_text(json.dumps({"env": ENV}))
    return model, env


def test_rl_agent_in_leaderboard_run_drives_as_the_env(tmp_path):
    model, env = _model(tmp_path)
    obs, _ = env.reset(seed=0, options={"route": 4})
    first = obs["bev"].copy()
    while True:
        a, _ = model.predict(obs, deterministic=True)
        obs, r, term, trunc, info = env.step(a)
        if term or trunc:
            break
    rec = info["route_score"]
    env.close()
    assert first[0].mean() > 20 and first[2].max() == 255  # road and route drawn
    out = tmp_path / "results.json"
    cmd = [
        sys.executable, "-m", "leaderboard", "run", "--routes", "town05_tiny",
        "--routes-subset", "4", "--seed", "0", "--agent", "rl",
        "--agent-config", str(tmp_path / "model.zip"), "--checkpoint", str(out), "-q",
    ]  # fmt: skip
    p = subprocess.run(
        cmd, cwd=REPO, capture_output=True, text=True, timeout=600,
        env={**__import__("os").environ, "MUJOCO_GL": "egl"},
    )  # fmt: skip
    assert p.returncode == 0, p.stderr[-2000:]
    lb = json.loads(out.read_text())["_checkpoint"]["records"][0]
    assert lb["state_hash"] == rec["state_hash"]  # the same drive, step for step
    assert lb["scores"] == rec["scores"]
    assert rec["steps"] > 50


def test_rl_agent_config_errors_name_the_fix(tmp_path):
    from policy.rl.agent import RLAgent

    with pytest.raises(FileNotFoundError, match="expected a PPO checkpoint"):
        RLAgent(str(tmp_path / "missing.zip"))
    (tmp_path / "x.zip").write_bytes(b"")
    with pytest.raises(FileNotFoundError, match="rl_config.json"):
        RLAgent(str(tmp_path / "x.zip"))


@pytest.mark.slow
def test_rl_train_writes_checkpoints_and_resumes(tmp_path):
    out = tmp_path / "run"
    base = [
        sys.executable, "-m", "policy", "rl-train", "--out", str(out), "--n-envs",
        "1", "--n-steps", "128", "--batch-size", "64", "--epochs", "1",
        "--save-every", "128", "--bev-size", "48",
    ]  # fmt: skip
    env = {**__import__("os").environ, "MUJOCO_GL": "egl"}
    p = subprocess.run(base + ["--steps", "256"], cwd=REPO, env=env,
                       capture_output=True, text=True, timeout=900)  # fmt: skip
    assert p.returncode == 0, p.stderr[-2000:]
    assert {f.name for f in out.glob("*.zip")} >= {"ckpt_128.zip", "ckpt_256.zip"}
    p = subprocess.run(base + ["--steps", "384", "--resume"], cwd=REPO, env=env,
                       capture_output=True, text=True, timeout=900)  # fmt: skip
    assert p.returncode == 0, p.stderr[-2000:]
    assert "resumed from" in p.stdout and (out / "ckpt_384.zip").exists()
    cfg = json.loads((out / "rl_config.json").read_text())["env"]
    assert cfg["bev_size"] == 48 and cfg["action"] == "accel"
    header = (out / "episodes.csv").read_text().splitlines()[0]
    assert header.split(",")[:3] == ["timesteps", "wall_s", "route"]
