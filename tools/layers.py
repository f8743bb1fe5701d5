"""Check the package layering of mjtown: imports point down, no cycles, small modules.

Layers, lowest first: ``worlds < sim < scenarios < leaderboard < policy``. Every
import of a project module counts, at module level or inside a function. Prints one
line per violation and exits 1 if there is any, 0 otherwise::

    python tools/layers.py            # all three checks
    python tools/layers.py --max-lines 600
"""

from __future__ import annotations

import argparse
import ast
import sys
from pathlib import Path

LAYERS = ("worlds", "sim", "scenarios", "leaderboard", "policy")
ROOT = Path(__file__).resolve().parent.parent


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _modules() -> dict[str, Path]:
    found = {}
    for top in LAYERS:
        for path in sorted((ROOT / top).rglob("*.py")):
            found[_module_name(path)] = path
    return found


def _imports(name: str, path: Path, known: set[str]) -> list[tuple[int, str]]:
    """(line, imported project module) for every import in one file."""
    tree = ast.parse(path.read_text(), str(path))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []
    for node in ast.walk(tree):
        targets: list[str] = []
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")
                anchor = anchor[: len(anchor) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            targets = [f"{base}.{alias.name}" for alias in node.names] + [base]
        for target in targets:
            # the longest known module that prefixes the target
            parts = target.split(".")
            for cut in range(len(parts), 0, -1):
                mod = ".".join(parts[:cut])
                if mod in known:
                    if mod != name:
                        out.append((node.lineno, mod))
                    break
    return sorted(set(out))


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    comps: list[list[str]] = []
    counter = [0]
    sys.setrecursionlimit(10000)

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                comps.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return comps


def check(max_lines: int = 600) -> list[str]:
    """Every violation of the layer contract, one line each."""
    mods = _modules()
    known = set(mods)
    problems = []
    graph: dict[str, set[str]] = {}
    for name, path in mods.items():
        layer = LAYERS.index(name.split(".")[0])
        rel = path.relative_to(ROOT)
        for line, target in _imports(name, path, known):
            if LAYERS.index(target.split(".")[0]) > layer:
                problems.append(f"{rel}:{line}: upward import of {target}")
            # a package's __init__ importing its own submodules is not a cycle edge
            if not (path.name == "__init__.py" and target.startswith(name + ".")):
                graph.setdefault(name, set()).add(target)
        n = len(path.read_text().splitlines())
        if n > max_lines:
            problems.append(f"{rel}: {n} lines > {max_lines}")
    for comp in _cycles(graph):
        problems.append(f"import cycle over {len(comp)} modules: {' '.join(comp)}")
    return problems


def main() -> int:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-lines", type=int, default=600)
    args = parser.parse_args()
    problems = check(args.max_lines)
    for p in problems:
        print(p)
    print(f"{len(problems)} layer problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
