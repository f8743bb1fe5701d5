"""``policy study``: collect, train, evaluate and report the paper's study.

::

    policy study --preset tiny --out runs/study-tiny           # CI, minutes
    policy study --preset cpu --out runs/study-cpu --workers 2 # this machine, ~a day
    policy study --preset paper --out runs/study --workers 8 --backend ray

Kill it anywhere and run the same command again: finished jobs are skipped
(``DIR/jobs/<id>/done.json``), the missing ones run. Another preset in the same
folder is refused (exit 2). ``--workers`` / ``--backend`` only change the speed.
"""

from __future__ import annotations

import argparse
import sys
import time


def register(subparsers) -> argparse.ArgumentParser:
    """Add the ``study`` sub-command."""
    p = subparsers.add_parser(
        "study",
        help="run the seed paper's study (collect, train, evaluate, report)",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--preset", required=True, choices=("tiny", "cpu", "paper"))
    p.add_argument("--out", required=True, help="study folder")
    p.add_argument("--workers", type=int, default=1, help="route processes per run")
    p.add_argument("--backend", choices=("process", "ray"), default="process")
    p.add_argument("--lanes", type=int, default=4,
                   help="lockstep lanes per process: the evaluations of one "
                   "checkpoint share the network's batch (1: off)")  # fmt: skip
    p.add_argument("--threads", type=int, default=None, help="torch CPU threads")
    p.set_defaults(func=_main)
    return p


def _main(args: argparse.Namespace) -> int:
    import logging

    from policy.study.jobs import JobError
    from policy.study.presets import get_preset
    from policy.study.run import StudyError, run_study

    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    logging.getLogger("leaderboard").setLevel(logging.ERROR)
    if args.threads:
        import torch

        torch.set_num_threads(args.threads)
    t0 = time.perf_counter()
    try:
        preset = get_preset(args.preset)
        res = run_study(
            preset,
            args.out,
            {"workers": args.workers, "backend": args.backend, "lanes": args.lanes},
        )
    except (StudyError, JobError, ValueError) as err:
        print(f"policy study: {err}", file=sys.stderr)
        return 2
    print(
        f"policy study: {args.preset}: {len(res['ran'])} jobs run, "
        f"{len(res['skipped'])} already done, {time.perf_counter() - t0:.1f} s; "
        f"report in {args.out} (study.json, findings.md)"
    )
    return 0
