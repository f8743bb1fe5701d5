"""What the checks of `leaderboard run` before its first route cost (preflight).

Usage::

    python bench/preflight_speed.py [--routes town05_long] [--scenarios none|all]

Prints the seconds of ``preflight.check`` in a fresh process (the per-town route
planners are built here: the runner reuses them in a one-process run) and again
with the planners cached (what the checks themselves add), and the routes per
second planned and linted.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from worlds import gl  # noqa: E402

gl.default_egl()

from leaderboard import preflight  # noqa: E402
from leaderboard.types import RunConfig  # noqa: E402


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--routes", default="town05_long")
    p.add_argument("--scenarios", default="none")
    args = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        cfg = RunConfig(
            routes=args.routes,
            scenarios=args.scenarios,
            agent="expert",
            checkpoint=str(Path(tmp) / "r.json"),
        )
        t0, c0 = time.perf_counter(), time.process_time()
        plan = preflight.check(cfg)
        cold, cold_cpu = time.perf_counter() - t0, time.process_time() - c0
        t0, c0 = time.perf_counter(), time.process_time()
        preflight.check(cfg)
        warm, warm_cpu = time.perf_counter() - t0, time.process_time() - c0
    n = len({j.route_pos for j in plan.jobs})
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    print(
        f"preflight {args.routes} (scenarios {args.scenarios}): {n} routes, "
        f"{len(plan.scenario_files)} scenario files; {cold:.2f} s wall "
        f"({cold_cpu:.2f} s CPU) in a fresh process (planners built), {warm:.2f} s "
        f"({warm_cpu:.2f} s CPU) with the planners cached ({n / warm_cpu:.0f} routes "
        f"per CPU second linted and planned); load average {load}"
    )


if __name__ == "__main__":
    main()
