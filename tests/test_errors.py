"""Every project error derives from ``worlds.errors.MjtownError``.

An AST scan of the packages: a class whose bases are all built-in exceptions is a
new root, which is allowed only for ``BaseException`` signals that must escape an
``except Exception`` (none of them is an error a caller handles).
"""

import ast
import builtins
from pathlib import Path

from worlds import errors

REPO = Path(__file__).resolve().parents[1]
PACKAGES = ("worlds", "sim", "scenarios", "leaderboard", "policy")
BUILTIN_EXC = {
    n
    for n, v in vars(builtins).items()
    if isinstance(v, type) and issubclass(v, BaseException)
}


def _roots() -> list[str]:
    out = []
    for pkg in PACKAGES:
        for path in sorted((REPO / pkg).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                if not isinstance(node, ast.ClassDef) or not node.bases:
                    continue
                names = [b.id if isinstance(b, ast.Name) else "" for b in node.bases]
                if all(n in BUILTIN_EXC for n in names) and names != ["BaseException"]:
                    out.append(f"{path.relative_to(REPO)}:{node.lineno} {node.name}")
    return out


def test_no_error_class_outside_the_mjtown_root():
    assert _roots() == ["worlds/errors.py:12 MjtownError"]


def test_the_simulator_errors_keep_their_builtin_bases():
    assert issubclass(errors.SimError, errors.MjtownError)
    assert issubclass(errors.WorldNotFoundError, errors.SimError)
    assert issubclass(errors.WorldNotFoundError, ValueError)
    assert issubclass(errors.PhysicsDivergedError, RuntimeError)
    assert issubclass(errors.EpisodeFinishedError, RuntimeError)
    assert not issubclass(errors.MjtownError, ValueError)
