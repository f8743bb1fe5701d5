"""The ``policy`` command: collect expert data, train models, evaluate them.

Sub-commands register themselves (each module's ``register(subparsers)``) and are
imported lazily, so ``policy --help`` works without torch and a missing torch is one
clear line, not a traceback::

    policy collect --suite training --weather clear --out data/clear
    policy train --model x13 --data data/clear --config cpu --out runs/x13
    policy evaluate --ckpt runs/x13/best_model.pth --data data/clear
    policy study --preset tiny --out runs/study-tiny
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

# Sub-command -> module that defines ``register(subparsers)``.
COMMANDS: dict[str, str] = {
    "collect": "policy.collect.cli",
    "train": "policy.train.cli",
    "evaluate": "policy.evaluate",
    "rl-train": "policy.rl.train",  # also registers rl-plot (needs the rl extra)
    "study": "policy.study.cli",
}


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="policy",
        description="Expert data collection, training and task-wise evaluation.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for name, module in COMMANDS.items():
        try:
            importlib.import_module(module).register(sub)
        except ModuleNotFoundError as err:
            if err.name not in ("torch", "efficientnet_pytorch", "stable_baselines3"):
                raise
            sub.add_parser(name, help=f"(needs the policy extra: {err.name})")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``policy`` command line; returns the exit code."""
    from worlds import gl

    gl.default_egl()  # before the sub-commands import mujoco or dm_control
    args = _parser().parse_args(argv)
    func = getattr(args, "func", None)
    if func is None:
        print(
            f"policy {args.command}: expected torch to be installed: it is not; to "
            "fix, run: pip install -e '.[policy]'",
            file=sys.stderr,
        )
        return 2
    return int(func(args) or 0)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
