"""``policy rl-train``: PPO (stable-baselines3) on ``mjtown/Route-v0`` with the BEV.

Writes to ``--out``:

- ``rl_config.json``: the env settings (the ``rl`` agent rebuilds the observation
  from it);
- ``ckpt_<steps>.zip`` every ``--save-every`` steps and ``final.zip`` (SB3 PPO);
  ``--resume`` continues from the newest checkpoint;
- ``episodes.csv``: one row per finished episode (timesteps, route, return, RC, IP,
  DS of the leaderboard's route record, how it ended), appended on resume;
- ``tb/``: TensorBoard logs (SB3's).

``policy rl-plot --out DIR`` draws ``learning_curve.png`` from ``episodes.csv`` and
writes ``curve.csv`` (means per bin of env steps).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import re
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

ENV_DEFAULTS = dict(
    routes="town05_tiny",
    obs="bev",
    bev_size=64,
    px_per_m=2.0,
    action="accel",
    reward="carl",
    terminate_on=["collision"],
    traffic=True,
)
CSV_FIELDS = (
    "timesteps", "wall_s", "route", "steps", "return", "rc", "ip", "ds", "ended_by",
)  # fmt: skip


class StallTruncation(gym.Wrapper):
    """Truncate an episode whose scored RC has not grown for ``steps`` steps.

    A training aid (the leaderboard waits 180 s before "blocked"); the truncated
    step still carries the route record of the drive so far.
    """

    def __init__(self, env: gym.Env, steps: int = 400, scale: float = 100.0):
        super().__init__(env)
        self.stall_steps = int(steps)
        self.scale = float(scale)

    def reset(self, **kw):
        """See base class."""
        self._best, self._since = -1.0, 0
        return self.env.reset(**kw)

    def step(self, action):
        """See base class (the reward is multiplied by ``scale``)."""
        obs, r, term, trunc, info = self.env.step(action)
        rc = info.get("rc", 0.0)
        if rc > self._best + 1e-9:
            self._best, self._since = rc, 0
        else:
            self._since += 1
        if not (term or trunc) and self._since >= self.stall_steps:
            trunc = True
            info["ended_by"] = "stalled"
            info["route_score"] = self.env.unwrapped.task.finish()
        return obs, r * self.scale, term, trunc, info


def make_env(env_kwargs: dict, stall_steps: int, scale: float, rank: int):
    """A thunk building one training env (for SubprocVecEnv)."""

    def _thunk():
        import cv2

        cv2.setNumThreads(1)  # one core per env process (OpenCV pools thrash)
        from leaderboard.rl.route_env import RouteEnv

        env = RouteEnv(**env_kwargs)
        return StallTruncation(env, stall_steps, scale)

    return _thunk


def _latest(out: Path) -> tuple[Path | None, int]:
    best, steps = None, -1
    for p in out.glob("ckpt_*.zip"):
        m = re.fullmatch(r"ckpt_(\d+)\.zip", p.name)
        if m and int(m.group(1)) > steps:
            best, steps = p, int(m.group(1))
    return best, max(steps, 0)


def train(args: argparse.Namespace) -> int:
    """Run PPO (see the module docstring)."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    from policy.rl.features import BevExtractor

    torch.set_num_threads(int(args.threads))
    os.environ.setdefault("OMP_NUM_THREADS", "1")  # env processes: one thread each
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    env_kwargs = dict(ENV_DEFAULTS)
    env_kwargs.update(routes=args.routes, bev_size=args.bev_size)
    env_kwargs.update(px_per_m=args.px_per_m)
    if args.routes_subset:
        env_kwargs["routes_subset"] = args.routes_subset
    cfg_path = out / "rl_config.json"
    cfg = {"env": env_kwargs, "reward_scale": args.reward_scale}
    cfg_path.write_text(json.dumps(cfg, indent=2))
    thunks = [
        make_env(env_kwargs, args.stall_steps, args.reward_scale, i)
        for i in range(args.n_envs)
    ]
    venv = (
        SubprocVecEnv(thunks, start_method="spawn")
        if args.n_envs > 1
        else DummyVecEnv(thunks)
    )
    venv.seed(int(args.seed))
    ckpt, done_steps = _latest(out) if args.resume else (None, 0)
    if ckpt is not None:
        model = PPO.load(ckpt, env=venv, device="cpu")
        print(f"resumed from {ckpt} at {model.num_timesteps} steps", flush=True)
    else:
        model = PPO(
            "MultiInputPolicy",
            venv,
            learning_rate=args.lr,
            n_steps=args.n_steps,
            batch_size=args.batch_size,
            n_epochs=args.epochs,
            gamma=args.gamma,
            gae_lambda=0.95,
            clip_range=0.2,
            ent_coef=args.ent_coef,
            policy_kwargs=dict(
                features_extractor_class=BevExtractor,
                features_extractor_kwargs=dict(features_dim=256),
                net_arch=dict(pi=[128], vf=[128]),
                log_std_init=-1.0,
            ),
            tensorboard_log=str(out / "tb"),
            seed=int(args.seed),
            device="cpu",
            verbose=int(args.verbose),
        )
        # Start with the accelerator half pressed (a zero mean would stand still).
        with torch.no_grad():
            model.policy.action_net.bias[1] = float(args.init_accel)
    csv_path = out / "episodes.csv"
    new = not csv_path.exists() or ckpt is None
    fh = open(csv_path, "w" if new else "a", newline="")
    writer = csv.DictWriter(fh, fieldnames=CSV_FIELDS)
    if new:
        writer.writeheader()
    t0 = time.time()
    save_every = int(args.save_every)

    class _Log(BaseCallback):
        def _on_step(self) -> bool:
            infos, dones = self.locals["infos"], self.locals["dones"]
            for info, d in zip(infos, dones, strict=True):
                if not d or "route_score" not in info:
                    continue
                rec = info["route_score"]
                sc = rec.get("scores", {})
                ep = info.get("episode", {})
                writer.writerow(
                    {
                        "timesteps": self.num_timesteps,
                        "wall_s": round(time.time() - t0, 1),
                        "route": rec.get("route_id", ""),
                        "steps": ep.get("l", ""),
                        "return": round(float(ep.get("r", np.nan)), 4),
                        "rc": round(float(sc.get("score_route", 0.0)), 3),
                        "ip": round(float(sc.get("score_penalty", 0.0)), 4),
                        "ds": round(float(sc.get("score_composed", 0.0)), 3),
                        "ended_by": info.get("ended_by", ""),
                    }
                )
                fh.flush()
            if self.num_timesteps // save_every != (
                (self.num_timesteps - self.training_env.num_envs) // save_every
            ):
                self.model.save(out / f"ckpt_{self.num_timesteps}.zip")
            return True

    from stable_baselines3.common.vec_env import VecMonitor

    if not isinstance(model.get_env(), VecMonitor):
        model.set_env(VecMonitor(model.get_env()))
    try:
        model.learn(
            total_timesteps=max(int(args.steps) - model.num_timesteps, 1),
            callback=_Log(),
            reset_num_timesteps=ckpt is None,
            tb_log_name="ppo",
        )
        model.save(out / "final.zip")
    finally:
        fh.close()
        venv.close()
    print(f"done: {model.num_timesteps} steps in {time.time() - t0:.0f} s", flush=True)
    return 0


def plot(args: argparse.Namespace) -> int:
    """Draw ``learning_curve.png`` (RC, DS and return vs steps) from episodes.csv."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(args.out)
    rows = list(csv.DictReader(open(out / "episodes.csv")))
    if not rows:
        print(f"{out / 'episodes.csv'}: expected episodes: got none", file=sys.stderr)
        return 2
    x = np.array([float(r["timesteps"]) for r in rows])
    w = max(1, int(args.window))

    def smooth(v):
        v = np.asarray(v, dtype=np.float64)
        c = np.cumsum(np.r_[0.0, v])
        n = np.minimum(np.arange(1, len(v) + 1), w)
        return (c[1:] - c[np.arange(len(v)) + 1 - n]) / n

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    for key, label in (("rc", "route completion RC [%]"), ("ds", "driving score DS")):
        ax[0].plot(x, smooth([float(r[key]) for r in rows]), label=label)
    ax[0].set_xlabel("env steps")
    ax[0].set_ylabel(f"mean of the last {w} episodes")
    ax[0].legend()
    ax[0].grid(alpha=0.3)
    ax[1].plot(x, smooth([float(r["return"]) for r in rows]), color="C2")
    ax[1].set_xlabel("env steps")
    ax[1].set_ylabel("episode return (CaRL reward x 100)")
    ax[1].grid(alpha=0.3)
    fig.suptitle(f"PPO on {args.title}: {len(rows)} episodes")
    fig.tight_layout()
    tmp = out / "learning_curve.tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out / "learning_curve.png")
    # Binned means (the numbers behind the plot), one row per --bin env steps.
    b = np.floor(x / float(args.bin)).astype(int)
    lines = ["steps_from,steps_to,episodes,rc,ds,ip,return,completed"]
    for k in np.unique(b):
        sel = [r for r, bk in zip(rows, b, strict=True) if bk == k]
        mean = {
            key: np.mean([float(r[key]) for r in sel])
            for key in ("rc", "ds", "ip", "return")
        }
        done = np.mean([r["ended_by"] == "completed" for r in sel])
        lines.append(
            f"{k * args.bin},{(k + 1) * args.bin},{len(sel)},{mean['rc']:.2f},"
            f"{mean['ds']:.2f},{mean['ip']:.3f},{mean['return']:.2f},{done:.3f}"
        )
    tmp = out / "curve.tmp.csv"
    tmp.write_text("\n".join(lines) + "\n")
    os.replace(tmp, out / "curve.csv")
    print(out / "learning_curve.png", out / "curve.csv")
    return 0


def register(sub) -> None:
    """Add ``rl-train`` and ``rl-plot`` to the ``policy`` command."""
    import stable_baselines3  # noqa: F401 - a missing rl extra is one clear line

    p = sub.add_parser("rl-train", help="PPO on the leaderboard's routes (BEV)")
    p.add_argument("--routes", default="town05_tiny")
    p.add_argument("--routes-subset", default=None)
    p.add_argument("--out", required=True)
    p.add_argument("--steps", type=int, default=1_000_000)
    p.add_argument("--n-envs", type=int, default=2)
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    p.add_argument("--bev-size", type=int, default=64)
    p.add_argument("--px-per-m", type=float, default=2.0)
    p.add_argument("--n-steps", type=int, default=1024, help="rollout per env")
    p.add_argument("--batch-size", type=int, default=512)
    p.add_argument("--epochs", type=int, default=4)
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--ent-coef", type=float, default=0.0)
    p.add_argument("--reward-scale", type=float, default=100.0)
    p.add_argument("--stall-steps", type=int, default=400)
    p.add_argument(
        "--init-accel", type=float, default=0.5, help="initial mean accel action"
    )
    p.add_argument("--save-every", type=int, default=25_000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--resume", action="store_true")
    p.add_argument("--verbose", type=int, default=0)
    p.set_defaults(func=train)
    q = sub.add_parser("rl-plot", help="learning curve PNG of an rl-train run")
    q.add_argument("--out", required=True)
    q.add_argument("--window", type=int, default=50)
    q.add_argument("--title", default="town05_tiny")
    q.add_argument("--bin", type=int, default=10_000, help="curve.csv bin [steps]")
    q.set_defaults(func=plot)
