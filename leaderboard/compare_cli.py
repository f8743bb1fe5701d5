"""``leaderboard compare NEW BASE``: the command (arguments, report, exit code).

Loads both results files, compares them (``leaderboard.compare.compare_results``),
renders the report (``leaderboard.compare_formats``) and exits 0 when every check
passed, 1 on a regression.
"""

from __future__ import annotations

import sys

from leaderboard.compare import (
    DEFAULT_CONFIDENCE,
    DEFAULT_RESAMPLES,
    DEFAULT_SEED,
    FORMATS,
    compare_results,
    load,
)
from leaderboard.compare_formats import render, verdict
from leaderboard.record import atomic_write_bytes


def compare(
    new: str,
    baseline: str,
    max_ds_drop: float = 0.0,
    max_route_ds_drop: float | None = None,
    fmt: str = "text",
    output: str | None = None,
    resamples: int = DEFAULT_RESAMPLES,
    seed: int = DEFAULT_SEED,
    confidence: float = DEFAULT_CONFIDENCE,
    file=None,
) -> int:
    """``leaderboard compare``: load, compare, print or write; the exit code.

    Args:
        new: the new results file.
        baseline: the baseline results file.
        max_ds_drop: allowed mean DS drop [points].
        max_route_ds_drop: None, or also fail when one route drops more [points].
        fmt: one of ``FORMATS``.
        output: write the report to this file instead of ``file`` / stdout (the
            one-line verdict still goes to stdout).
        resamples: bootstrap resamples.
        seed: the bootstrap's seed.
        confidence: the interval's level in (0, 1).
        file: the stream for the report (default stdout).

    Returns:
        0 when every check passed, 1 on a regression.
    """
    c = compare_results(
        load(new),
        load(baseline),
        max_ds_drop,
        max_route_ds_drop,
        resamples,
        seed,
        confidence,
        (str(new), str(baseline)),
    )
    text = render(c, fmt)
    out = file or sys.stdout
    if output:
        atomic_write_bytes(output, text.encode("utf-8"))
        print(verdict(c), file=out)
    else:
        out.write(text)
    return 0 if c.passed else 1


def add_arguments(p) -> None:
    """The ``compare`` sub-command's arguments (an ``argparse`` parser)."""
    p.add_argument("new", help="results file of the run under test")
    p.add_argument("baseline", help="results file to compare against")
    p.add_argument(
        "--max-ds-drop",
        type=float,
        default=0.0,
        help="allowed drop of the mean DS [points]; a larger, significant drop: exit 1",
    )
    p.add_argument(
        "--max-route-ds-drop",
        type=float,
        default=None,
        help="also fail when one route's DS drops by more than this (noise-blind)",
    )
    p.add_argument("--format", default="text", choices=list(FORMATS))
    p.add_argument("--output", default=None, help="write the report to this file")
    p.add_argument(
        "--resamples", type=int, default=DEFAULT_RESAMPLES, help="bootstrap resamples"
    )
    p.add_argument("--seed", type=int, default=DEFAULT_SEED, help="bootstrap seed")
    p.add_argument(
        "--confidence",
        type=float,
        default=DEFAULT_CONFIDENCE,
        help="level of the interval",
    )


def run(a) -> int:
    """Run ``compare`` from parsed arguments (``add_arguments``); the exit code."""
    return compare(
        a.new,
        a.baseline,
        a.max_ds_drop,
        a.max_route_ds_drop,
        a.format,
        a.output,
        a.resamples,
        a.seed,
        a.confidence,
    )
