"""Jobs of the study: one collect / train / evaluate unit, resumable on its own.

A job has an id (``collect-1W-train``, ``train-x13-1W``, ``eval-x13-1W-1W-N-0``,
...), a JSON-able ``config`` (everything its output depends on, including the
config hashes of the jobs it reads) and a function that writes its folder
``DIR/jobs/<id>/``. When the function returns, ``done.json`` is written there
atomically with the config's sha256 and the job's result; a job whose
``done.json`` carries the same hash is never run again. A folder without it
(killed half way) is emptied and the job runs again (training resumes from its
``recent_model.pth`` instead). A ``done.json`` with another hash means the code
or preset changed under a finished study: ``JobError``.

Every start, skip and finish goes to ``DIR/jobs.log`` (JSON lines), which the
tests read to check that a rerun redoes only the missing jobs.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sim.fileio import atomic_write
from worlds.errors import MjtownError

DONE = "done.json"
STARTED = "started.json"
LOG = "jobs.log"


class JobError(MjtownError, RuntimeError):
    """A job cannot run or its finished output does not match its config."""


def config_hash(config: Mapping[str, Any]) -> str:
    """sha256 (16 hex digits) of a job config's canonical JSON."""
    text = json.dumps(config, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass
class Job:
    """One unit of the study.

    Attributes:
        id: unique name, also the folder name.
        stage: "collect", "train", "eval", "taskwise" or "specs".
        config: JSON-able inputs of the job.
        run: ``run(folder) -> result dict`` (JSON-able); writes under ``folder``.
        keep_partial: a half-done folder is kept (the job resumes in it).
        group: jobs with the same non-empty group run together, in lockstep
            lanes (``policy.study.run``); not part of the hash.
    """

    id: str
    stage: str
    config: dict[str, Any]
    run: Callable[[Path], dict[str, Any]]
    keep_partial: bool = False
    group: str = ""
    hash: str = field(init=False, default="")

    def __post_init__(self) -> None:
        self.hash = config_hash({"id": self.id, **self.config})


class JobRunner:
    """Runs jobs in order under ``root``, skipping finished ones (module docstring).

    Args:
        root: the study folder.
        echo: print one line per job.
    """

    def __init__(self, root: str | Path, echo: bool = True) -> None:
        self.root = Path(root)
        self.echo = echo
        (self.root / "jobs").mkdir(parents=True, exist_ok=True)
        self.ran: list[str] = []
        self.skipped: list[str] = []

    def folder(self, job_id: str) -> Path:
        """``DIR/jobs/<id>``."""
        return self.root / "jobs" / job_id

    def done(self, job: Job) -> dict[str, Any] | None:
        """The finished job's ``done.json`` (None if not finished)."""
        p = self.folder(job.id) / DONE
        if not p.is_file():
            return None
        try:
            d = json.loads(p.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None
        if d.get("hash") != job.hash:
            raise JobError(
                f"{p}: expected job hash {job.hash}: got {d.get('hash')} (its inputs "
                "changed since it finished); to fix, use a new --out or delete "
                f"{p.parent}"
            )
        return d

    def _log(self, event: str, job: Job, **kw) -> None:
        line = json.dumps({"t": round(time.time(), 3), "event": event, "job": job.id,
                           "stage": job.stage, **kw})  # fmt: skip
        with open(self.root / LOG, "a", encoding="utf-8") as f:
            f.write(line + "\n")

    def run(self, job: Job) -> dict[str, Any]:
        """Run ``job`` unless finished; its result."""
        d = self.done(job)
        if d is not None:
            self.skipped.append(job.id)
            self._log("skip", job)
            return d["result"]
        folder = self.folder(job.id)
        if folder.exists() and not (job.keep_partial and _started(folder) == job.hash):
            # a half-done folder is resumed only by the job that started it: one
            # of another config (changed code or preset) starts from scratch
            shutil.rmtree(folder)
        folder.mkdir(parents=True, exist_ok=True)
        atomic_write(folder / STARTED, json.dumps({"hash": job.hash}) + "\n")
        self._log("start", job)
        if self.echo:
            print(f"study: {job.id} ...", flush=True)
        t0 = time.perf_counter()
        result = job.run(folder)
        wall = time.perf_counter() - t0
        blob = {"id": job.id, "stage": job.stage, "hash": job.hash,
                "config": job.config, "result": result, "wall_s": wall}  # fmt: skip
        text = json.dumps(blob, indent=1, default=str)
        atomic_write(folder / DONE, text + "\n")
        self._log("done", job, wall_s=round(wall, 3))
        self.ran.append(job.id)
        return result


def read_log(root: str | Path) -> list[dict[str, Any]]:
    """The events of ``DIR/jobs.log``, oldest first."""
    p = Path(root) / LOG
    if not p.is_file():
        return []
    return [json.loads(x) for x in p.read_text(encoding="utf-8").splitlines() if x]


def _started(folder: Path) -> str | None:
    """The config hash of the job that started ``folder`` (None if unreadable)."""
    try:
        return json.loads((folder / STARTED).read_text())["hash"]
    except (OSError, ValueError, KeyError, TypeError):
        return None
