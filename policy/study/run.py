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

from policy.study import stages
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
    return [*collect, *train, *evals, *drives, *task, stages.specs_job(out, by)]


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
        runtime: {"workers": n, "backend": "process" | "ray"} (speed only).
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
    for job in jobs:
        results[job.id] = runner.run(job)
        if stop_after is not None and job.id == stop_after:
            return {"ran": runner.ran, "skipped": runner.skipped, "results": results}
    hashes = {j.id: j.hash for j in jobs}
    paths = report.write_all(preset, out, results, hashes)
    return {"ran": runner.ran, "skipped": runner.skipped, "results": results,
            "report": paths}  # fmt: skip
