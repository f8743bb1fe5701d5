"""Command line: ``python -m worlds build|list|check``.

Usage::

    python -m worlds build [TOWN ...|all] [--seed S] [--out DIR] [--force]
    python -m worlds list
    python -m worlds check [TOWN ...|all] [--seed S]

``build`` prints, per town: geoms, merged meshes, triangles, collision prims and
build seconds. ``check`` rebuilds into a temporary directory and compares the
file hashes with the cached world (exit 1 on a mismatch).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

from worlds import gl

gl.default_egl()  # an entry point: before the builder imports dm_control
gl.exit_if_no_egl("worlds")

from worlds import catalog, towns  # noqa: E402
from worlds.errors import SimError  # noqa: E402


def _names(args: list[str]) -> list[str]:
    available = [t for t in towns.TOWN_NAMES if _exists(t)]
    if not args or args == ["all"]:
        return available
    return [catalog.canonical(a) for a in args]


def _exists(town: str) -> bool:
    try:
        catalog.canonical(town)
        return True
    except SimError:
        return False


def _row(town: str, counts: dict, seconds: float) -> str:
    return (
        f"{town:8s} geoms={counts['geoms']:5d} "
        f"merged_meshes={counts['merged_meshes']:4d} "
        f"triangles={counts['triangles']:7d} "
        f"collision_prims={counts['collision_prims']:5d} "
        f"build_s={seconds:6.2f}"
    )


def _build(ns: argparse.Namespace) -> int:
    for town in _names(ns.towns):
        t0 = time.perf_counter()
        if ns.out:
            out = Path(ns.out) / catalog.world_dir(town, ns.seed).name
            if out.exists() and not ns.force and catalog.is_current(out, ns.seed):
                xml = out / f"{town.lower()}.xml"
            else:
                xml, _ = catalog.build(town, ns.seed, out)
        else:
            xml = catalog.ensure_built(town, ns.seed, force=ns.force)
        man = catalog.read_manifest(xml.parent) or {"counts": {}}
        print(_row(town, man["counts"], time.perf_counter() - t0))
    return 0


def _list(ns: argparse.Namespace) -> int:
    for town in towns.TOWN_NAMES:
        if not _exists(town):
            print(f"{town:8s} (not generated yet)")
            continue
        d = catalog.world_dir(town)
        state = "built" if catalog.is_current(d, 0) else "not built"
        print(f"{town:8s} {state:9s} {d}")
    return 0


def _check(ns: argparse.Namespace) -> int:
    bad = 0
    for town in _names(ns.towns):
        xml = catalog.ensure_built(town, ns.seed)
        want = catalog.read_manifest(xml.parent)["files"]
        with tempfile.TemporaryDirectory() as tmp:
            catalog.build(town, ns.seed, Path(tmp))
            got = catalog.read_manifest(Path(tmp))["files"]
        diff = sorted(set(want.items()) ^ set(got.items()))
        if diff:
            bad += 1
            names = sorted({k for k, _ in diff})
            print(f"{town:8s} MISMATCH in {len(names)} files, e.g. {names[0]}")
        else:
            print(f"{town:8s} ok ({len(got)} files identical)")
    return 1 if bad else 0


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit status."""
    p = argparse.ArgumentParser(
        prog="python -m worlds", description=__doc__.split("\n")[0]
    )
    sub = p.add_subparsers(dest="cmd", required=True)
    b = sub.add_parser("build", help="build worlds (cached)")
    b.add_argument("towns", nargs="*", help="town names or 'all' (default all)")
    b.add_argument("--seed", type=int, default=0)
    b.add_argument(
        "--out", type=str, default=None, help="output root instead of the cache"
    )
    b.add_argument("--force", action="store_true", help="rebuild even if current")
    sub.add_parser("list", help="list towns and their build state")
    c = sub.add_parser("check", help="rebuild to a temp dir and compare hashes")
    c.add_argument("towns", nargs="*")
    c.add_argument("--seed", type=int, default=0)
    ns = p.parse_args(argv)
    try:
        return {"build": _build, "list": _list, "check": _check}[ns.cmd](ns)
    except (SimError, OSError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
