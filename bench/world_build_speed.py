"""Time to build a ``World`` (town, ego, full traffic), with and without the split town.

Prints, per mode, the median of ``--repeats`` builds (alternating) in seconds:
"split" parses only the town's skeleton into PyMJCF (``sim.town_xml``, the
default) with the road map read once per process; "full" parses the whole town
and reads the road map each time (the World build before the split). Other
processes on the machine skew the times; the load average is printed.

    python bench/world_build_speed.py [--town Town05] [--repeats 3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import sim.world as sw  # noqa: E402
from sim.traffic import TrafficConfig  # noqa: E402


def build_seconds(town: str, split: bool) -> float:
    """Wall seconds of one ``World(town, traffic=TrafficConfig())``."""
    sw.SPLIT_TOWN = split
    if not split:
        sw._ROAD_MAPS.clear()
    t0 = time.perf_counter()
    world = sw.World(town, traffic=TrafficConfig())
    dt = time.perf_counter() - t0
    world.close()
    return dt


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--town", default="Town05")
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args(argv)
    load0 = os.getloadavg()
    build_seconds(args.town, True)  # imports, the built town, the page cache
    times: dict[bool, list[float]] = {True: [], False: []}
    for _ in range(args.repeats):
        for split in (False, True):
            times[split].append(build_seconds(args.town, split))
    full, split = statistics.median(times[False]), statistics.median(times[True])
    print(
        f"{args.town} World build (ego + default traffic), median of {args.repeats}: "
        f"full {full:.2f} s, split {split:.2f} s ({100.0 * (1 - split / full):.0f} % "
        "less)"
    )
    print(f"load average before {load0[0]:.2f}, after {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
