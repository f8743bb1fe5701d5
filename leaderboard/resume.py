"""When a checkpoint may be continued or replaced: a run's identity by content.

A results file (the checkpoint) carries ``inputs``: the sha256 of the routes
file(s), of the scenario file(s) the run uses, of the agent file (for a
``file.py:Class`` agent) and of the ``--agent-config`` file, plus the run's
path-free configuration (seed, weather, protocol, repetitions, track, scoring,
routes subset, traffic) and that configuration's sha256. ``--resume`` compares
these, not path strings: the same files copied to another directory resume; a
routes file edited in place (even with the same route count) does not.

Rules (``check_checkpoint``), each refused with one line (exit 2):

* ``--resume`` with ``--overwrite``;
* ``--resume`` on a checkpoint that does not exist, cannot be read, was written
  without ``inputs`` (an older mjtown, or CARLA), or whose inputs differ;
* a run without ``--resume`` onto an existing results file, unless
  ``--overwrite`` is given.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from leaderboard.results import Results
from leaderboard.types import RunConfig
from worlds.errors import MjtownError

INPUTS_FORMAT = 1
# The run options that change what a route does (paths are compared by content).
CONFIG_KEYS = (
    "seed",
    "weather",
    "protocol",
    "repetitions",
    "track",
    "scoring",
    "routes_subset",
    "traffic",
    "n_vehicles",
    "n_pedestrians",
)
_LABELS = {
    "routes": "routes file",
    "scenarios": "scenario file",
    "agent": "agent",
    "agent_config": "--agent-config file",
}


class ResumeError(MjtownError, ValueError):
    """A checkpoint that cannot be continued or must not be replaced (one line)."""


def sha256_file(path: str | os.PathLike) -> str:
    """Hex sha256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def sha256_files(paths: Iterable[str | os.PathLike]) -> str:
    """One hex sha256 over the contents of ``paths`` in order ("" for none).

    Only the bytes count: the same files from another directory hash the same.
    """
    digests = [sha256_file(p) for p in paths]
    if not digests:
        return ""
    if len(digests) == 1:
        return digests[0]
    return hashlib.sha256("\n".join(digests).encode()).hexdigest()


def agent_identity(spec: str) -> str:
    """What identifies an agent spec: its file's sha256 for ``file.py[:Class]``.

    Built-in names and ``package.module:Class`` specs identify themselves.
    """
    spec = str(spec)
    path, sep, cls = spec.rpartition(":") if ":" in spec else (spec, "", "")
    if path.endswith(".py") and Path(path).is_file():
        return f"sha256:{sha256_file(path)}" + (f":{cls}" if sep else "")
    return spec


def config_block(config: RunConfig) -> dict[str, Any]:
    """The run's path-free configuration (JSON values)."""
    out: dict[str, Any] = {k: getattr(config, k) for k in CONFIG_KEYS}
    scen = config.scenario_set
    out["scenarios"] = scen if scen in ("none", "all") else "file"
    return out


def inputs_block(
    config: RunConfig,
    routes_files: Sequence[str | os.PathLike],
    scenario_files: Sequence[str | os.PathLike],
) -> dict[str, Any]:
    """The ``inputs`` a checkpoint stores (see the module docstring)."""
    cfg = config_block(config)
    text = json.dumps(cfg, sort_keys=True, separators=(",", ":"))
    return {
        "format": INPUTS_FORMAT,
        "routes": sha256_files(routes_files),
        "scenarios": sha256_files(scenario_files),
        "agent": agent_identity(config.agent),
        "agent_config": sha256_file(config.agent_config) if config.agent_config else "",
        "config": cfg,
        "config_sha256": hashlib.sha256(text.encode()).hexdigest(),
    }


def _short(v: object) -> str:
    s = str(v)
    if s.startswith("sha256:"):
        return "sha256 " + s[7:19] + s[7 + 64 :]
    return f"sha256 {s[:12]}" if len(s) == 64 else (s or "none")


def differences(saved: Mapping[str, Any], want: Mapping[str, Any]) -> list[str]:
    """What differs between two ``inputs`` blocks, one phrase per difference."""
    out = []
    for key, label in _LABELS.items():
        a, b = saved.get(key, ""), want.get(key, "")
        if a != b:
            out.append(f"another {label} ({_short(a)}, now {_short(b)})")
    got = dict(saved.get("config") or {})
    for k, v in dict(want.get("config") or {}).items():
        if k not in got or got[k] != v:
            out.append(f"{k}={got.get(k)!r} (now {v!r})")
    return out


def check_checkpoint(
    config: RunConfig, inputs: Mapping[str, Any], total: int
) -> Results | None:
    """Apply the resume / overwrite rules before any route runs.

    Args:
        config: the run (``checkpoint``, ``resume``, ``overwrite``).
        inputs: this run's ``inputs_block``.
        total: this run's number of route jobs.

    Returns:
        The checkpoint to continue (``--resume``), or None for a fresh run.

    Raises:
        ResumeError: see the module docstring.
    """
    path = Path(config.checkpoint)
    if config.resume and config.overwrite:
        raise ResumeError(
            "--overwrite: expected either --resume (continue the checkpoint) or "
            "--overwrite (replace it): got both; to fix, drop one"
        )
    if not config.resume:
        if path.exists() and not config.overwrite:
            raise ResumeError(
                f"--checkpoint {path}: expected a new results file: it exists; to "
                "fix, pass --resume to continue that run, --overwrite to replace it, "
                "or another --checkpoint"
            )
        return None
    if not path.is_file():
        raise ResumeError(
            f"--resume: expected an existing checkpoint: got {str(path)!r} (no such "
            "file); to fix, check --checkpoint or drop --resume to start a new run"
        )
    try:
        res = Results.load(path)
    except (OSError, ValueError) as exc:
        raise ResumeError(
            f"--resume {path}: expected a readable results file: "
            f"{' '.join(str(exc).split())}; to fix, start over with --overwrite"
        ) from exc
    saved = res.extra.get("inputs")
    if not isinstance(saved, Mapping) or saved.get("format") != INPUTS_FORMAT:
        raise ResumeError(
            f"--resume {path}: expected a checkpoint with the hashes of its input "
            "files: got one without (written by another tool or an older mjtown); "
            "to fix, start over with --overwrite"
        )
    diff = differences(saved, inputs)
    if res.progress[1] != total:
        diff.append(f"{res.progress[1]} routes (now {total})")
    if diff:
        raise ResumeError(
            f"--resume {path}: expected a checkpoint of the same run: got "
            f"{'; '.join(diff)}; to fix, pass the same options and files, or start "
            "over with --overwrite"
        )
    return res
