"""``policy collect``: expert data collection (``policy.collect.run.collect``).

::

    policy collect --suite training --weather clear --out data/clear --max-frames 3200
    policy collect --suite validation --weather all --out data/val --workers 2
"""

from __future__ import annotations

import argparse
import logging


def register(subparsers) -> argparse.ArgumentParser:
    """Add the ``collect`` sub-command (sets ``func``)."""
    p = subparsers.add_parser(
        "collect",
        help="record expert driving data (TF layout) through the leaderboard runner",
        description=(
            "Drive the privileged expert over a suite's routes and write one frame "
            "every 10 ticks (RGB, depth, segmentation, LiDAR, measurements) under "
            "OUT/<Town>_<set>/<route folder>/. Re-running continues: finished "
            "routes (done.json) are skipped, half-written ones redone."
        ),
    )
    p.add_argument("--suite", required=True, help="suite name or routes .xml")
    p.add_argument("--weather", choices=("clear", "all"), default="clear",
                   help="clear: ClearNoon; all: a preset per route")  # fmt: skip
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--workers", type=int, default=1, help="route processes")
    p.add_argument("--seed", type=int, default=0, help="base seed")
    p.add_argument("--routes-subset", default=None, help="route positions, e.g. 0,3-5")
    p.add_argument("--max-frames", type=int, default=None,
                   help="stop once OUT holds this many finished frames")  # fmt: skip
    p.add_argument("--route-frames", type=int, default=None,
                   help="frames of one route at most; routes then run round-robin "
                        "over the towns")  # fmt: skip
    p.add_argument("--repetitions", type=int, default=1)
    p.add_argument("--no-traffic", action="store_true", help="no background traffic")
    p.add_argument("--no-lidar", action="store_true", help="do not record the LiDAR")
    p.add_argument("--steer-noise", type=float, default=0.0,
                   help="expert execution noise std (TF: 0.01)")  # fmt: skip
    p.add_argument("--weather-every", type=int, default=None,
                   help="ticks per weather change (all: 10, clear: 0)")  # fmt: skip
    p.add_argument("--no-progress", action="store_true", help="log lines, no bar")
    p.set_defaults(func=_main)
    return p


def _main(args: argparse.Namespace) -> int:
    from policy.collect.run import CollectOptions, collect

    logging.basicConfig(level=logging.INFO, format="%(message)s")
    logging.getLogger("leaderboard").setLevel(logging.ERROR)
    opts = CollectOptions(
        suite=args.suite,
        out=args.out,
        weather=args.weather,
        workers=args.workers,
        seed=args.seed,
        routes_subset=args.routes_subset,
        max_frames=args.max_frames,
        route_frames=args.route_frames,
        repetitions=args.repetitions,
        traffic=not args.no_traffic,
        lidar=not args.no_lidar,
        steer_noise=args.steer_noise,
        progress=not args.no_progress,
        weather_every=args.weather_every,
    )
    s = collect(opts)
    print(
        f"collect: {s.frames} frames from {s.routes_run} routes in {s.wall:.1f} s "
        f"({s.fps:.2f} frames/s); {s.routes_skipped} routes already done; "
        f"{s.frames_total} frames under {args.out}"
    )
    return 1 if s.fatal else 0
