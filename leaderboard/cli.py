"""``leaderboard``: run, list, compare and report (the benchmark's front door).

Commands::

    leaderboard run --routes town05_long [--scenarios none|all|FILE.json|FILE.xml|DIR]
        [--weather NAME|all] [--agent expert|SPEC] [--agent-config FILE]
        [--track sensors|rgbd|privileged] [--repetitions N] [--seed S]
        [--checkpoint results.json] [--resume | --overwrite] [--workers N]
        [--record DIR]
        [--backend process|ray] [--ray-address auto|HOST:PORT]
        [--scoring paper|lb1] [--per-km lb1-0.9.10|lb1-2021|lb1-final]
        [--protocol 1W-N|1W-A|AW-N|AW-A]
    leaderboard list
    leaderboard compare NEW.json BASELINE.json [--max-ds-drop X]
        [--format text|markdown|json|junit] [--output FILE]
    leaderboard report results.json [--out DIR]

Exit codes: 0 success; 1 a regression (``compare``) or a run whose entry ended
Rejected or Crashed; 2 bad input (one line on stderr naming the file or field and
the fix). ``run`` checks everything before its first route
(``leaderboard.preflight``): bad input never becomes a route failure, and a results
file is never replaced without ``--overwrite`` nor continued (``--resume``) unless
its input files and options hash the same (``leaderboard.resume``).

Every command sets ``MUJOCO_GL=egl`` and ``PYOPENGL_PLATFORM=egl`` where unset
(``worlds.gl``), for itself and the worker processes it starts.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path

from leaderboard.types import PROTOCOLS, SCORINGS, RunConfig
from worlds.errors import MjtownError

log = logging.getLogger("leaderboard")

EXIT_OK, EXIT_FAIL, EXIT_USAGE = 0, 1, 2


class UsageError(MjtownError, ValueError):
    """Bad command-line input; printed as one line, exit code 2."""


def _add_run(sub) -> None:
    p = sub.add_parser("run", help="evaluate an agent on a route suite")
    p.add_argument(
        "--routes", default="town05_long", help="suite name (see `list`) or FILE.xml"
    )
    p.add_argument("--routes-subset", default=None, help="route positions, e.g. 0,3-5")
    p.add_argument(
        "--scenarios",
        default="none",
        help="none | all | FILE.json | authored FILE.xml | DIR of .xml",
    )
    p.add_argument("--weather", default=None, help="preset name or 'all' (cycle)")
    p.add_argument("--agent", default="expert", help="expert|dummy|constant|SPEC")
    p.add_argument("--agent-config", default="", help="file given to agent.setup")
    p.add_argument("--track", default=None, choices=["sensors", "rgbd", "privileged"])
    p.add_argument("--repetitions", type=int, default=1)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--checkpoint", default="results.json", help="results JSON path")
    p.add_argument("--resume", action="store_true", help="continue the checkpoint")
    p.add_argument(
        "--overwrite",
        action="store_true",
        help="replace an existing --checkpoint (without it a run refuses to)",
    )
    p.add_argument("--workers", type=int, default=1, help="route processes")
    p.add_argument(
        "--backend",
        default="process",
        help="process | ray (--workers N Ray actors; pip install -e '.[ray]')",
    )
    p.add_argument(
        "--ray-address",
        default=None,
        help="ray only: 'auto' or HOST:PORT of a running cluster (default: local)",
    )
    p.add_argument("--record", default=None, help="save logs and videos here")
    p.add_argument("--scoring", default="paper", choices=list(SCORINGS))
    p.add_argument(
        "--per-km",
        default="lb1-0.9.10",
        choices=["lb1-0.9.10", "lb1-2021", "lb1-final"],
        help="infractions-per-km rule (default: the paper's code's, CARLA 0.9.10 era)",
    )
    p.add_argument("--protocol", default=None, choices=list(PROTOCOLS))
    p.add_argument(
        "--agent-budget",
        type=float,
        default=20.0,
        help="wall-clock seconds one run_step may take",
    )
    p.add_argument(
        "--agent-in-process",
        action="store_true",
        help="run the agent in the evaluator's process (debugging); by default it "
        "runs in its own process, except on the privileged track (needs the world)",
    )
    p.add_argument(
        "--agent-memory",
        type=float,
        default=8192.0,
        help="memory limit of the agent process [MiB] (RLIMIT_DATA; 0: none)",
    )
    p.add_argument("--no-traffic", action="store_true", help="no background traffic")
    p.add_argument("--vehicles", type=int, default=None, help="NPC vehicle count")
    p.add_argument("--pedestrians", type=int, default=None, help="pedestrian count")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="leaderboard", description="mjtown's CARLA-1.0-style leaderboard"
    )
    ap.add_argument("-v", "--verbose", action="store_true")
    sub = ap.add_subparsers(dest="command", required=True)
    _add_run(sub)
    sub.add_parser("list", help="list the route suites")
    from leaderboard.compare_cli import add_arguments as add_compare

    add_compare(sub.add_parser("compare", help="paired DS diff of two results files"))
    r = sub.add_parser("report", help="static HTML report of a results file")
    r.add_argument("results")
    r.add_argument("--out", default=None, help="output directory")
    r.add_argument("--logs", default=None, help="directory of recorded .npz logs")
    return ap


def _config(a) -> RunConfig:
    from leaderboard.jobs import load_suite

    load_suite(a.routes)  # ValueError listing the suites, or naming the file
    if a.workers < 1:
        raise UsageError(f"--workers: expected >= 1: got {a.workers}")
    if a.agent_config and not Path(a.agent_config).is_file():
        raise UsageError(
            f"--agent-config: expected an existing file: got {a.agent_config!r}; to "
            "fix, check the path"
        )
    p = Path(a.scenarios)
    if a.scenarios not in ("none", "all") and not (p.is_file() or p.is_dir()):
        raise UsageError(
            f"--scenarios: expected none, all, an existing file or a directory: got "
            f"{a.scenarios!r}; to fix, check the path"
        )
    return RunConfig(
        routes=a.routes,
        scenarios=a.scenarios,
        weather=a.weather,
        agent=a.agent,
        agent_config=a.agent_config,
        track=a.track,
        repetitions=a.repetitions,
        seed=a.seed,
        checkpoint=a.checkpoint,
        resume=a.resume,
        overwrite=a.overwrite,
        record=a.record,
        scoring=a.scoring,
        per_km=a.per_km,
        protocol=a.protocol,
        step_budget=a.agent_budget,
        traffic=not a.no_traffic,
        n_vehicles=a.vehicles,
        n_pedestrians=a.pedestrians,
        routes_subset=a.routes_subset,
        workers=a.workers,
        agent_process=not a.agent_in_process,
        agent_memory=a.agent_memory,
    )


def _cmd_run(a) -> int:
    from leaderboard import backends, evaluate, summary

    if a.ray_address is not None:
        if a.backend != "ray":
            raise UsageError(
                f"--ray-address: expected --backend ray: got --backend {a.backend}; "
                "to fix, add --backend ray or drop --ray-address"
            )
        from leaderboard.ray_backend import check_address

        check_address(a.ray_address)
    backends.check_backend(a.backend)
    config = _config(a)
    res = evaluate.run(
        config,
        show_progress=not a.quiet,
        backend=a.backend,
        ray_address=a.ray_address,
    )
    summary.print_summary(res.results, config)
    return EXIT_FAIL if res.fatal else EXIT_OK


def _cmd_list(a) -> int:
    from scenarios.routes import suites

    for name in suites.names():
        s = suites.spec(name)
        suite = suites.load(name)
        towns = sorted({r.town for r in suite.routes})
        print(
            f"{name:16s} {len(suite.routes):4d} routes {suite.keypoint_km:7.2f} km  "
            f"{','.join(towns):40s} {s.description}"
        )
    return EXIT_OK


def _cmd_compare(a) -> int:
    from leaderboard import compare_cli

    return compare_cli.run(a)


def _cmd_report(a) -> int:
    from leaderboard import report

    out = report.write_report(a.results, a.out, a.logs)
    print(out)
    return EXIT_OK


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return text or type(exc).__name__


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``leaderboard`` console script; returns the exit code."""
    from worlds import gl

    gl.default_egl()  # before anything imports mujoco or dm_control
    a = _parser().parse_args(argv)
    logging.basicConfig(
        level=logging.INFO if a.verbose else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
        stream=sys.stderr,
    )
    if a.command == "run" and not a.quiet:
        logging.getLogger("leaderboard.evaluate").setLevel(logging.INFO)
    cmds = {
        "run": _cmd_run,
        "list": _cmd_list,
        "compare": _cmd_compare,
        "report": _cmd_report,
    }
    try:
        return cmds[a.command](a)
    except KeyboardInterrupt:
        print(
            "leaderboard: interrupted (the checkpoint holds the finished routes; "
            "continue with --resume)",
            file=sys.stderr,
        )
        return 130
    except (ValueError, OSError, RuntimeError, json.JSONDecodeError) as exc:
        if a.verbose:
            log.exception("failed")
        print(f"leaderboard: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
