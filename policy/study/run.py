"""``run_study(preset, out)``: every job of the study in order, then the report.

``DIR/study_preset.json`` records the preset a study folder was started with; a
rerun with another preset (or an edited one) is refused (``StudyError``), so a
folder never mixes two protocols. Jobs are ``policy.study.jobs`` units: a rerun
skips the finished ones and redoes only what is missing, so the study can be
killed anywhere and continued with the same command.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from policy.study import comparator_jobs, stages
from policy.study.jobs import Job, JobRunner
from policy.study.presets import StudyPreset
from sim.fileio import atomic_write
from worlds.errors import MjtownError

PRESET_FILE = "study_preset.json"


class StudyError(MjtownError, ValueError):
    """A study folder that cannot be continued with this preset."""


def check_folder(preset: StudyPreset, out: Path) -> None:
    """Record the preset in a new folder; refuse another preset in an old one."""
    path = out / PRESET_FILE
    if path.is_file():
        try:
            have = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            have = {}
        if have.get("digest") != preset.digest():
            raise StudyError(
                f"{path}: expected preset {preset.name!r} ({preset.digest()}): the "
                f"folder holds preset {have.get('name')!r} ({have.get('digest')}); "
                "to fix, pass the same --preset or another --out"
            )
        return
    out.mkdir(parents=True, exist_ok=True)
    blob = {"name": preset.name, "digest": preset.digest(), "preset": preset.to_dict()}
    atomic_write(path, json.dumps(blob, indent=1) + "\n")


def plan(preset: StudyPreset, out: Path, runtime: dict | None = None) -> list[Job]:
    """Every job in run order (``policy.study.stages``)."""
    runtime = dict(runtime or {})
    collect = stages.collect_jobs(preset)
    by = {j.id: j for j in collect}
    train = stages.train_jobs(preset, out, by)
    by.update({j.id: j for j in train})
    drives = stages.drive_jobs(preset, out)
    dby = {j.id: j for j in drives}
    evals = stages.eval_jobs(preset, out, by, runtime)
    task = stages.taskwise_jobs(preset, out, by, dby)
    comp = comparator_jobs.train_jobs(preset, out, by)
    comp_task = comparator_jobs.taskwise_jobs(preset, out, {j.id: j for j in comp}, dby)
    return [*collect, *train, *evals, *drives, *task, *comp, *comp_task,
            stages.specs_job(out, by)]  # fmt: skip


def run_study(
    preset: StudyPreset,
    out: str | Path,
    runtime: dict[str, Any] | None = None,
    stop_after: str | None = None,
) -> dict[str, Any]:
    """Run (or continue) the study in ``out`` and write its report.

    Args:
        preset: the preset.
        out: the study folder.
        runtime: {"workers": n, "backend": "process" | "ray", "lanes": k}
            (speed only; ``lanes`` > 1 with the process backend runs the
            evaluations of each checkpoint in lockstep, ``run_group``).
        stop_after: stop after the job with this id (tests: a kill between jobs).

    Returns:
        {"ran": [...], "skipped": [...], "results": {job id: result}, "report":
        paths written} ("report" absent when stopped early).

    Raises:
        StudyError: the folder holds another preset.
    """
    from policy.study import report

    out = Path(out)
    check_folder(preset, out)
    runner = JobRunner(out)
    results: dict[str, dict] = {}
    jobs = plan(preset, out, runtime)
    grouped: set[str] = set()
    for job in jobs:
        if job.group and job.group not in grouped and lanes_of(runtime) > 1:
            grouped.add(job.group)
            run_group(preset, out, runtime, runner,
                      [j for j in jobs if j.group == job.group])  # fmt: skip
        results[job.id] = runner.run(job)
        if stop_after is not None and job.id == stop_after:
            return {"ran": runner.ran, "skipped": runner.skipped, "results": results}
    hashes = {j.id: j.hash for j in jobs}
    paths = report.write_all(preset, out, results, hashes)
    return {"ran": runner.ran, "skipped": runner.skipped, "results": results,
            "report": paths}  # fmt: skip


def lanes_of(runtime: dict | None) -> int:
    """Lockstep lanes per process (1: none; the Ray backend never uses them)."""
    rt = runtime or {}
    if rt.get("backend", "process") != "process":
        return 1
    return max(1, int(rt.get("lanes", 1)))


def _group_child(preset: StudyPreset, out: str, runtime: dict, ids: list[str]) -> None:
    from policy.agents.lockstep import Lockstep

    by = {j.id: j for j in plan(preset, Path(out), runtime)}
    runner = JobRunner(out)
    Lockstep(lanes_of(runtime)).run([lambda j=by[i]: runner.run(j) for i in ids])


def run_group(
    preset: StudyPreset,
    out: Path,
    runtime: dict,
    runner: JobRunner,
    group: list[Job],
) -> None:
    """Run the unfinished jobs of a lockstep group (``Job.group``) together.

    The evaluations of one checkpoint go to ``runtime["workers"]`` spawned
    processes (round robin), each running its share in ``lanes`` lockstep lanes
    (``policy.agents.lockstep``): the agents of every lane share one network
    call per tick. Each job still writes its own ``done.json`` when it finishes
    (a kill loses only the running ones); a job that failed in a lane is left
    undone, and the caller's ordinary ``runner.run`` runs it again alone (and
    raises what it raises). Job ids, configs and hashes are the ungrouped ones.
    """
    import multiprocessing as mp

    from policy.agents.lockstep import Lockstep

    todo = [j for j in group if runner.done(j) is None]
    if len(todo) < 2:
        return
    procs = max(1, min(int(runtime.get("workers", 1)), len(todo)))
    if procs == 1:
        Lockstep(lanes_of(runtime)).run([lambda j=j: runner.run(j) for j in todo])
        return
    shares = [[j.id for j in todo[i::procs]] for i in range(procs)]
    ctx = mp.get_context("spawn")
    args = [(preset, str(out), dict(runtime), ids) for ids in shares]
    with ctx.Pool(procs) as pool:
        pool.starmap(_group_child, args)
