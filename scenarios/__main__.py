"""Command line: ``python -m scenarios <command>``.

Usage::

    python -m scenarios list [--keypoint]         # suites, route counts, total km
    python -m scenarios routes                    # per-file statistics (planned)
    python -m scenarios routes --regenerate [--town T ...]
    python -m scenarios routes --check [--town T ...]   # exit 1 if files differ
    python -m scenarios generate-scenarios [--town T ...] [--check]
    python -m scenarios check FILE [FILE ...]     # lint routes XML, scenario JSON, MJCF
    python -m scenarios weather-sheet [--town T --spawn N --out DIR]
    python -m scenarios event-sheet [--out DIR]

Commands are registered in ``COMMANDS`` (name -> (add_arguments, run)); add a new
one with ``command(name, help)``.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable

import numpy as np

from scenarios.routes import route_file, route_sets, suites
from scenarios.routes.planner import plan_route, planner_for

Adder = Callable[[argparse.ArgumentParser], None]
Runner = Callable[[argparse.Namespace], int]
COMMANDS: dict[str, tuple[str, Adder, Runner]] = {}


def command(name: str, help: str, add: Adder | None = None):
    """Decorator registering ``run(ns) -> exit code`` as sub-command ``name``."""

    def deco(run: Runner) -> Runner:
        if name in COMMANDS:
            raise ValueError(f"command {name!r} is already registered")
        COMMANDS[name] = (help, add or (lambda p: None), run)
        return run

    return deco


def _add_list(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--keypoint",
        action="store_true",
        help="total the keypoint polylines (fast), not the planned dense routes",
    )


@command("list", "list the suites with route counts and total km", _add_list)
def _list(ns: argparse.Namespace) -> int:
    kind = "keypoint" if ns.keypoint else "planned"
    print(f"{'suite':16s} {'routes':>6s} {kind + ' km':>12s}  tags")
    lengths: dict[tuple[str, int], float] = {}  # (file stem, id) -> length [m]
    for name in suites.names():
        s = suites.load(name)
        km = 0.0
        for r, origin in zip(s.routes, s.origins, strict=True):
            if ns.keypoint:
                km += r.keypoint_length / 1000.0
                continue
            if (origin, r.id) not in lengths:
                lengths[origin, r.id] = plan_route(r).length
            km += lengths[origin, r.id] / 1000.0
        tags = ",".join(sorted(s.tags))
        print(f"{name:16s} {len(s.routes):6d} {km:12.2f}  {tags}")
    return 0


def _add_routes(p: argparse.ArgumentParser) -> None:
    g = p.add_mutually_exclusive_group()
    g.add_argument("--regenerate", action="store_true", help="rewrite the files")
    g.add_argument(
        "--check", action="store_true", help="regenerate in memory and compare"
    )
    p.add_argument("--town", nargs="*", default=None, help="only these towns")


def _selected(ns: argparse.Namespace) -> list[tuple[str, str, str]]:
    files = route_sets.all_files()
    if ns.town:
        want = {t.lower() for t in ns.town}
        files = [f for f in files if f[0].lower() in want]
    return files


@command("routes", "regenerate, check or summarise the routes files", _add_routes)
def _routes(ns: argparse.Namespace) -> int:
    bad = 0
    for town, set_name, fname in _selected(ns):
        path = route_sets.DATA_DIR / fname
        if ns.regenerate or ns.check:
            t0 = time.perf_counter()
            got = route_sets.generate(town, set_name, planner_for(town))
            dt = time.perf_counter() - t0
            if ns.regenerate:
                route_file.write_routes(path, got)
                print(f"wrote {fname:20s} {len(got):4d} routes in {dt:5.1f} s")
                continue
            same = path.is_file() and path.read_text("utf-8") == route_file.dumps(got)
            bad += not same
            print(f"{fname:20s} {'ok' if same else 'DIFFERS'}")
            continue
        rs = route_file.read_routes(path)
        planner = planner_for(town)
        dense = [plan_route(r) for r in rs]
        lens = np.array([d.length for d in dense])
        junc = [route_sets._junctions(planner, d) for d in dense]
        kps = [len(r.waypoints) for r in rs]
        print(
            f"{fname:20s} routes={len(rs):4d} km={lens.sum() / 1000:6.2f} "
            f"len=[{lens.min():5.0f},{lens.mean():5.0f},{lens.max():5.0f}] m "
            f"junctions={np.mean(junc):4.1f} keypoints={np.mean(kps):4.1f}"
        )
    return 1 if bad else 0


def _add_check(p: argparse.ArgumentParser) -> None:
    p.add_argument("files", nargs="+", help="routes XML, scenario JSON or MJCF files")


@command(
    "check",
    "lint routes XML, scenario JSON and MJCF scenario files (exit 1 on problems)",
    _add_check,
)
def _check(ns: argparse.Namespace) -> int:
    from scenarios.authoring import lint

    return lint.run(ns.files)


def _add_generate(p: argparse.ArgumentParser) -> None:
    p.add_argument("--town", nargs="*", default=None, help="only these towns")
    p.add_argument(
        "--check", action="store_true", help="regenerate in memory and compare"
    )


@command(
    "generate-scenarios",
    "regenerate data/scenarios/<town>_all_scenarios.json (event triggers)",
    _add_generate,
)
def _generate_scenarios(ns: argparse.Namespace) -> int:
    from scenarios import scenario_file, scenario_gen

    towns = ns.town or scenario_gen.towns_with_routes()
    bad = 0
    for town, configs in scenario_gen.generate(towns, write=not ns.check).items():
        path = scenario_file.all_file(town)
        kinds = {}
        for c in configs:
            kinds[c.type] = kinds.get(c.type, 0) + 1
        if ns.check:
            same = path.is_file() and path.read_text("utf-8") == scenario_file.dumps(
                configs
            )
            bad += not same
            print(f"{path.name:28s} {'ok' if same else 'DIFFERS'}")
            continue
        print(f"wrote {path.name:28s} {len(configs):4d} configurations {kinds}")
    return 1 if bad else 0


def _add_weather_sheet(p: argparse.ArgumentParser) -> None:
    p.add_argument("--town", default="Town05")
    p.add_argument("--spawn", type=int, default=7)
    p.add_argument("--out", default="out/weather")
    p.add_argument("--presets", default="all", help="comma-separated names or all")


@command("weather-sheet", "contact sheet of the 14 CARLA weathers", _add_weather_sheet)
def _weather_sheet(ns: argparse.Namespace) -> int:
    from scenarios.weather import sheet as weather_sheet

    return weather_sheet.main(
        ["--town", ns.town, "--spawn", str(ns.spawn), "--out", ns.out,
         "--presets", ns.presets]
    )  # fmt: skip


def _add_event_sheet(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", default="out/events")


@command("event-sheet", "contact sheet of every event at its trigger", _add_event_sheet)
def _event_sheet(ns: argparse.Namespace) -> int:
    from scenarios import event_sheet

    return event_sheet.main(["--out", ns.out])


def main(argv: list[str] | None = None) -> int:
    """Parse ``argv`` and run the sub-command; returns the exit code."""
    from worlds import gl

    gl.default_egl()  # before any sub-command imports mujoco or dm_control
    parser = argparse.ArgumentParser(prog="python -m scenarios", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (help_, add, _) in COMMANDS.items():
        add(sub.add_parser(name, help=help_))
    ns = parser.parse_args(argv)
    return COMMANDS[ns.command][2](ns)


if __name__ == "__main__":
    sys.exit(main())
