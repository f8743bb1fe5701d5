"""Gymnasium registration: ``import sim`` / ``import worlds.towns`` load no gymnasium;
``mjtown/<Town>-v0`` is registered on ``import sim.gym_env``, by the installed
``mjtown-gymnasium.pth`` hook, and through a ``"sim.gym_env:..."`` id."""

import subprocess
import sys

import pytest

# Removes the .pth hook's finder, so only ``import sim.gym_env`` can register.
NO_HOOK = (
    "import sys\n"
    "sys.meta_path[:] = [f for f in sys.meta_path if type(f).__name__ != '_Finder']\n"
)


def _run(code: str) -> str:
    p = subprocess.run(
        [sys.executable, "-W", "ignore", "-c", code],
        cwd="/tmp",
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert p.returncode == 0, p.stderr[-2000:]
    return p.stdout.strip().splitlines()[-1]


def test_importing_sim_and_worlds_loads_no_gymnasium():
    out = _run(
        "import sys, sim, worlds.towns, worlds.catalog, sim.world\n"
        "print('gymnasium' in sys.modules, 'sim.gym_env' in sys.modules)\n"
    )
    assert out == "False False"


@pytest.mark.parametrize("hook", [True, False], ids=["pth-hook", "no-hook"])
def test_make_with_module_prefix_without_prior_import(hook):
    out = _run(
        ("" if hook else NO_HOOK) + "import gymnasium, sys\n"
        "assert 'sim' not in sys.modules\n"
        "env = gymnasium.make('sim.gym_env:mjtown/Town05-v0')\n"
        "print(env.spec.id, env.unwrapped._kwargs['town'], env.action_space.shape)\n"
    )
    assert out == "mjtown/Town05-v0 Town05 (3,)"


def test_ids_without_prefix_need_the_hook_or_the_import():
    out = _run(
        NO_HOOK + "import gymnasium\n"
        "from gymnasium.envs.registration import registry\n"
        "before = 'mjtown/Tiny-v0' in registry\n"
        "import sim.gym_env\n"
        "ids = [k[7:-3] for k in registry if k.startswith('mjtown/')]\n"
        "print(before, ' '.join(ids))\n"
    )
    assert out == "False Town01 Town02 Town03 Town04 Town05 Town06 Town07 Town10 Tiny"
    out = _run("import gymnasium\nprint(gymnasium.spec('mjtown/Tiny-v0').kwargs)\n")
    assert out == "{'town': 'Tiny'}"
