"""The layer contract: worlds < sim < scenarios < leaderboard < policy.

`tools/layers.py` scans every module's imports (in-function ones included): no
module imports a higher layer, no import cycle between modules, no module over
600 lines.
"""

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _layers():
    path = ROOT / "tools" / "layers.py"
    spec = importlib.util.spec_from_file_location("layers", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_tree_keeps_the_layer_contract():
    assert _layers().check(max_lines=600) == []


def test_the_checker_finds_an_upward_import_a_cycle_and_a_long_module(tmp_path):
    layers = _layers()
    for pkg in layers.LAYERS:
        (tmp_path / pkg).mkdir()
        (tmp_path / pkg / "__init__.py").write_text("")
    (tmp_path / "worlds" / "a.py").write_text("def f():\n    import sim.b\n")
    (tmp_path / "sim" / "b.py").write_text("from sim import c\n")
    (tmp_path / "sim" / "c.py").write_text("from . import b\n" + "x = 1\n" * 700)
    layers.ROOT = tmp_path
    problems = layers.check(max_lines=600)
    assert problems == [
        "worlds/a.py:2: upward import of sim.b",
        "sim/c.py: 701 lines > 600",
        "import cycle over 2 modules: sim.b sim.c",
    ]
