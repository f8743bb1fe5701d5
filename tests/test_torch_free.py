"""The benchmark side must install and run without torch (torch is policy-only)."""

import subprocess
import sys
import textwrap


def test_benchmark_imports_do_not_pull_torch():
    code = textwrap.dedent(
        """
        import sys
        import leaderboard.cli, leaderboard.runner, leaderboard.evaluate
        import sim, sim.world, sim.env, scenarios, scenarios.routes.planner, worlds
        import policy, policy.cli, policy.expert
        from leaderboard.agents import builtin_agents, load_agent
        assert "expert" in builtin_agents()
        load_agent("expert")
        heavy = sorted(m for m in ("torch", "efficientnet_pytorch") if m in sys.modules)
        print(",".join(heavy) or "none")
        """
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    assert out.stdout.strip() == "none"


def test_policy_help_works_without_importing_torch_models():
    out = subprocess.run(
        [sys.executable, "-m", "policy", "--help"], capture_output=True, text=True
    )
    assert out.returncode == 0
    for cmd in ("collect", "train", "evaluate"):
        assert cmd in out.stdout
