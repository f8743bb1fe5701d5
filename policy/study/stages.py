"""The study's jobs, stage by stage (``plan`` lists them in run order).

1. collect: the expert's 1W (ClearNoon) and AW (``--weather all``: 14 presets,
   changing within routes) data sets on the preset's train and validation
   suites (``policy.collect.run.collect``, in process);
2. train: x13, s13, CILRS, AIM, LF, GF, TF on each data set
   (``policy.train.trainer.train``; a killed job resumes its recent_model.pth);
3. eval: closed loop through ``leaderboard.evaluate.run`` in process, one job per
   run of ``leaderboard run --protocol`` semantics: 1W models under 1W-N / 1W-A
   (ClearNoon, seeds S, S+1, ...), AW models under AW-N / AW-A (one run per
   weather, seed S), "-N" without and "-A" with the scenario events; the expert
   on the same runs (the ceiling); the control-policy ablation (mlp_only,
   pid_only, both_must) of the 1W x13 under 1W-N / 1W-A (one_of and No SDC are
   the x13 and s13 cells);
4. taskwise: the expert's drives of the evaluation routes in every run of the
   four scenarios (collected like the data), then ``policy.evaluate``'s
   per-frame metrics of each model trained on the matching data set;
5. specs: parameters, checkpoint size and CPU latency of every model.

Job configs name the hashes of the jobs they read, so a retrained checkpoint
makes every evaluation of it a new job.
"""

from __future__ import annotations

import json
import statistics
import time
from pathlib import Path
from typing import Any

from policy.study.jobs import Job, config_hash
from policy.study.presets import (
    ABLATION_POLICIES,
    MODELS,
    SCENARIOS,
    TINY_ROUTE_XML,
    StudyPreset,
)
from sim.fileio import atomic_write

BEST = "best_model.pth"
# x13 / s13's ReLU output units trained through their pre-activations where the
# ReLU is dead (``policy.train.brake``); part of every training job's config, so
# checkpoints trained before this fix are never taken for new ones.
MLP_LOSS = "preact"
# Statuses that say the agent or the simulator never drove: a bug, not a score.
_NOT_A_SCORE = (
    "Failed - Agent couldn't be set up",
    "Failed - Agent's sensors were invalid",
    "Failed - Simulation crashed",
)


def jdir(root: Path, job: Job | str) -> Path:
    """A job's folder ``DIR/jobs/<id>`` (``JobRunner.folder``)."""
    return Path(root) / "jobs" / (job if isinstance(job, str) else job.id)


def ckpt_of(root: Path, train_job: Job) -> str:
    """The ``best_model.pth`` a training job writes."""
    return str((jdir(root, train_job) / "run" / BEST).resolve())


def dataset_of(scenario: str) -> str:
    """The data set a scenario's models are trained on ("1W" or "AW")."""
    return scenario[:2]


def eval_routes(preset: StudyPreset, root: Path) -> str:
    """The closed-loop routes: a suite name, or the tiny preset's own XML file."""
    if preset.eval_routes != "tiny":
        return preset.eval_routes
    path = root / "routes" / "tiny_eval.xml"
    if not path.is_file() or path.read_text() != TINY_ROUTE_XML:
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(path, TINY_ROUTE_XML)
    return str(path.resolve())


# ---------------------------------------------------------------------- collect
def _collect(opts: dict[str, Any]):
    def run(folder: Path) -> dict[str, Any]:
        from policy.collect.run import CollectOptions, collect

        out = folder / "data"
        s = collect(CollectOptions(out=str(out), progress=False, **opts))
        if s.fatal:
            raise RuntimeError(f"collect {out}: the run stopped: {s.fatal}")
        return {"data": str(out), "frames": s.frames_total, "routes_run": s.routes_run,
                "frames_per_s": round(s.fps, 3)}  # fmt: skip

    return run


def collect_jobs(preset: StudyPreset) -> list[Job]:
    """The four data sets: {1W, AW} x {train, val}."""
    jobs = []
    for ds, weather in (("1W", "clear"), ("AW", "all")):
        for split in ("train", "val"):
            opts = {
                "suite": getattr(preset, f"{split}_suite"),
                "routes_subset": getattr(preset, f"{split}_subset"),
                "max_frames": getattr(preset, f"{split}_frames"),
                "weather": weather,
                "seed": preset.seed + (0 if split == "train" else 1000),
                "traffic": True,
            }
            route_frames = getattr(preset, f"{split}_route_frames")
            if route_frames is not None:  # absent when unset: unchanged job hashes
                opts["route_frames"] = route_frames
            jobs.append(
                Job(f"collect-{ds}-{split}", "collect", opts, _collect(opts), True)
            )
    return jobs


# ---------------------------------------------------------------------- train
def _train(model: str, preset: StudyPreset, train_dir: str, val_dir: str):
    def run(folder: Path) -> dict[str, Any]:
        import torch

        from policy.data.dataset import DrivingDataset
        from policy.models import build_model
        from policy.train.config import train_config
        from policy.train.trainer import RECENT, train

        over: dict[str, Any] = {}
        if preset.image_size is not None:
            over["image_size"] = preset.image_size
            if model == "x13":
                over["sdc_cells"] = preset.image_size
        torch.manual_seed(preset.seed)
        net = build_model(model, preset.model_preset, **over)
        tc = {"seed": preset.seed, "epochs": preset.epochs, "tensorboard": False,
              "progress": False, "max_batches": preset.max_batches,
              "stationary_keep": preset.stationary_keep,
              "brake_loss": preset.brake_loss, "mlp_loss": MLP_LOSS}  # fmt: skip
        if preset.batch_size is not None:
            tc["batch_size"] = preset.batch_size
        cfg = train_config(preset.model_preset, **tc)
        kw = {"with_lidar": "lidar" in tuple(getattr(net, "INPUTS", ()))}
        tr = DrivingDataset(train_dir, net.config, stationary_keep=cfg.stationary_keep,
                            **kw)  # fmt: skip
        va = DrivingDataset(val_dir, net.config, **kw)
        out = folder / "run"
        res = train(net, tr, va, cfg, out, resume=(out / RECENT).is_file())
        last = res.history[-1]
        return {
            "checkpoint": str(out / BEST),
            "best_epoch": res.best_epoch,
            "best_val": res.best_val,
            "epochs": res.epoch,
            "train_samples": len(tr),
            "dropped_stationary": tr.dropped,
            "val_samples": len(va),
            "last_row": {k: v for k, v in last.items() if v is not None},
        }

    return run


def train_jobs(preset: StudyPreset, root: Path, collected: dict[str, Job]) -> list[Job]:
    """x13 ... tf on each data set."""
    keys = ("model_preset", "image_size", "epochs", "max_batches", "batch_size",
            "stationary_keep", "brake_loss", "seed")  # fmt: skip
    base = {k: getattr(preset, k) for k in keys}
    jobs = []
    for ds in ("1W", "AW"):
        tj, vj = collected[f"collect-{ds}-train"], collected[f"collect-{ds}-val"]
        train_dir = str(jdir(root, tj) / "data")
        val_dir = str(jdir(root, vj) / "data")
        for m in MODELS:
            cfg = {**base, "model": m, "dataset": ds, "data": [tj.hash, vj.hash],
                   "mlp_loss": MLP_LOSS}  # fmt: skip
            jobs.append(
                Job(
                    f"train-{m}-{ds}",
                    "train",
                    cfg,
                    _train(m, preset, train_dir, val_dir),
                    True,
                )  # fmt: skip
            )
    return jobs


# ---------------------------------------------------------------------- eval
def _eval(agent: str, ckpt: str | None, opts: dict[str, Any], runtime: dict):
    def run(folder: Path) -> dict[str, Any]:
        from leaderboard import evaluate
        from leaderboard.types import RunConfig

        agent_config = ""
        if ckpt is not None:
            ac = {"checkpoint": ckpt, "model_every": opts["model_every"], "threads": 1}
            if opts.get("control_policy"):
                ac["control_policy"] = opts["control_policy"]
            agent_config = str(
                atomic_write(folder / "agent_config.json", json.dumps(ac, indent=1))
            )
        from policy.agents.lockstep import current_lane, in_lane

        cfg = RunConfig(
            routes=opts["routes"],
            routes_subset=opts["subset"],
            scenarios=opts["scenarios"],
            weather=opts["weather"],
            seed=opts["seed"],
            agent=agent,
            agent_config=agent_config,
            checkpoint=str(folder / "results.json"),
            overwrite=True,
            traffic=opts["traffic"],
            agent_process=False,
            workers=int(runtime.get("workers", 1)),
        )
        backend = runtime.get("backend", "process")
        if current_lane() is not None:  # a lockstep lane: here, one worker
            cfg, backend = in_lane(cfg), "process"
        out = evaluate.run(cfg, show_progress=False, backend=backend)
        bad = [r.status.value for r in out.results.records
               if r.status.value in _NOT_A_SCORE]  # fmt: skip
        if out.fatal or bad:
            msgs = [r.extra.get("message", "") for r in out.results.records]
            raise RuntimeError(
                f"{folder.name}: expected a scored run: got {out.fatal or bad[0]} "
                f"({'; '.join(m for m in msgs if m)[:300]}); the job stays undone"
            )
        g = out.results.global_record
        return {
            "results": str(folder / "results.json"),
            "checkpoint": ckpt,
            "ds": g.score_composed,
            "rc": g.score_route,
            "ip": g.score_penalty,
            "per_km": dict(g.infractions),
            "routes": len(out.results.records),
            "statuses": [r.status.value for r in out.results.records],
            "duration_game": g.duration_game,
        }

    return run


def eval_jobs(
    preset: StudyPreset, root: Path, trained: dict[str, Job], runtime: dict
) -> list[Job]:
    """Learned models, the expert and the ablation, one job per run."""
    routes = eval_routes(preset, root)
    rhash = (
        config_hash({"xml": Path(routes).read_text()}) if routes.endswith(".xml")
        else routes
    )  # fmt: skip
    jobs = []

    def add(jid, agent, ckpt_job, scenario, k, weather, seed, policy=None):
        opts = {"routes": routes, "routes_id": rhash, "subset": preset.eval_subset,
                "scenarios": "all" if scenario.endswith("-A") else "none",
                "weather": weather, "seed": seed, "traffic": preset.traffic,
                "model_every": preset.model_every, "control_policy": policy,
                "scenario": scenario, "run": k}  # fmt: skip
        ckpt = None
        if ckpt_job is not None:
            opts["checkpoint_job"] = ckpt_job.hash
            ckpt = ckpt_of(root, ckpt_job)
        cfg = {k2: v for k2, v in opts.items() if k2 != "routes"}
        # the runs of one checkpoint share the network's batch (lockstep lanes)
        group = f"lockstep-{ckpt_job.hash}" if ckpt_job is not None else ""
        jobs.append(
            Job(jid, "eval", cfg, _eval(agent, ckpt, opts, runtime), group=group)
        )

    for scenario in SCENARIOS:
        ds = dataset_of(scenario)
        for k, (weather, seed) in enumerate(preset.conditions(scenario)):
            for m in MODELS:
                t = trained[f"train-{m}-{ds}"]
                add(f"eval-{m}-{ds}-{scenario}-{k}", m, t, scenario, k, weather, seed)
            add(f"eval-expert-{scenario}-{k}", "expert", None, scenario, k, weather,
                seed)  # fmt: skip
            if ds == "1W":
                t = trained["train-x13-1W"]
                for pol in ABLATION_POLICIES:
                    add(f"ablation-x13-{pol}-{scenario}-{k}", "x13", t, scenario, k,
                        weather, seed, pol)  # fmt: skip
    return jobs


# ---------------------------------------------------------------------- taskwise
def drive_jobs(preset: StudyPreset, root: Path) -> list[Job]:
    """The expert's recorded drives of the evaluation routes, one per run."""
    routes = eval_routes(preset, root)
    jobs = []
    for scenario in SCENARIOS:
        for k, (weather, seed) in enumerate(preset.conditions(scenario)):
            scen = "all" if scenario.endswith("-A") else "none"
            opts = {"suite": routes, "routes_subset": preset.eval_subset,
                    "max_frames": preset.taskwise_frames, "weather": weather,
                    "seed": seed, "traffic": preset.traffic, "weather_every": 0,
                    "scenarios": scen}  # fmt: skip
            cfg = dict(opts)
            if routes.endswith(".xml"):
                cfg["suite"] = config_hash({"xml": Path(routes).read_text()})
            jobs.append(
                Job(f"drive-{scenario}-{k}", "collect", cfg, _collect(opts), True)
            )
    return jobs


def _taskwise(model: str, ckpt: str, drives: list[str]):
    def run(folder: Path) -> dict[str, Any]:
        from policy.evaluate import evaluate_drives
        from policy.train.checkpoint import load_checkpoint

        net, _ = load_checkpoint(ckpt)
        return evaluate_drives(net, ckpt, drives, folder, model)

    return run


def taskwise_jobs(
    preset: StudyPreset, root: Path, trained: dict[str, Job], drives: dict[str, Job]
) -> list[Job]:
    """Every model on the drives of each scenario (its data set's checkpoint)."""
    jobs = []
    for scenario in SCENARIOS:
        ds = dataset_of(scenario)
        dj = [drives[f"drive-{scenario}-{k}"]
              for k in range(len(preset.conditions(scenario)))]  # fmt: skip
        dirs = [str(jdir(root, j) / "data") for j in dj]
        for m in MODELS:
            t = trained[f"train-{m}-{ds}"]
            ckpt = ckpt_of(root, t)
            cfg = {"model": m, "scenario": scenario, "checkpoint_job": t.hash,
                   "drives": [j.hash for j in dj]}  # fmt: skip
            jobs.append(
                Job(
                    f"taskwise-{m}-{scenario}",
                    "taskwise",
                    cfg,
                    _taskwise(m, ckpt, dirs),
                )  # fmt: skip
            )
    return jobs


# ---------------------------------------------------------------------- specs
def _specs(ckpts: dict[str, str]):
    def run(folder: Path) -> dict[str, Any]:
        import torch

        from policy.models import count_parameters
        from policy.train.checkpoint import load_checkpoint

        out = {}
        for m, ck in ckpts.items():
            net, _ = load_checkpoint(ck)
            batch = _example(net.config)
            times = []
            with torch.inference_mode():
                net(batch)
                for _ in range(3):
                    t0 = time.perf_counter()
                    net(batch)
                    times.append(time.perf_counter() - t0)
            out[m] = {
                "params": int(count_parameters(net)),
                "size_mb": Path(ck).stat().st_size / 1e6,
                "latency_ms": 1000.0 * statistics.median(times),
                "image_size": int(getattr(net.config, "image_size", 256)),
                "memory_mb": None,
                "checkpoint": ck,
            }
        return {"models": out, "memory": "not measured in process (GPU memory in "
                "the paper); bench/model_speed.py measures peak RSS"}  # fmt: skip

    return run


def _example(config) -> dict:
    import torch

    s = int(getattr(config, "image_size", 256))
    n = int(getattr(config, "lidar_size", 256))
    g = torch.Generator().manual_seed(0)
    return {
        "rgb": torch.rand(1, 3, s, s, generator=g) * 255.0,
        "depth": torch.rand(1, 1, s, s, generator=g) * 60.0 + 1.0,
        "lidar": torch.rand(1, 2, n, n, generator=g),
        "speed": torch.full((1, 1), 4.0),
        "target_point": torch.tensor([[2.0, 20.0]]),
        "command": torch.full((1,), 3, dtype=torch.long),
    }


def specs_job(root: Path, trained: dict[str, Job]) -> Job:
    """The model-specification table from the 1W checkpoints."""
    ckpts = {m: ckpt_of(root, trained[f"train-{m}-1W"]) for m in MODELS}
    cfg = {"checkpoints": [trained[f"train-{m}-1W"].hash for m in MODELS]}
    return Job("specs", "specs", cfg, _specs(ckpts))
