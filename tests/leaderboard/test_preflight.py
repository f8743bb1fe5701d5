"""Bad input is refused before the first route: exit 2, one line, no results written.

Each case runs the real CLI (``leaderboard.cli.main``, one case also as a
subprocess) with an existing results file and ``--overwrite``: the refusal must
come from the check of the input, before any route, and leave the file as it was.
"""

from __future__ import annotations

import os
import re

import pytest

from leaderboard.cli import main
from leaderboard.types import RunConfig
from scenarios import scenario_file
from scenarios.routes.planner import road_map_for
from tests._support.lb_cli import lb
from worlds import gl

KEEP = '{"keep": true}\n'
LINE = re.compile(r"^leaderboard: error: \S.*$")


def _routes_text(extra_weather: str = "", goal: float = 60.0) -> str:
    lane = road_map_for("Tiny").lanes[0]
    a, b = lane.position_at(10.0), lane.position_at(goal)
    return (
        "<routes>\n"
        '  <route id="0" town="Tiny">\n'
        f"{extra_weather}"
        f'    <waypoint x="{a[0]:.2f}" y="{a[1]:.2f}" z="0.0"/>\n'
        f'    <waypoint x="{b[0]:.2f}" y="{b[1]:.2f}" z="0.0"/>\n'
        "  </route>\n"
        "</routes>\n"
    )


def _write(tmp_path, name: str, text: str) -> str:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return str(p)


def _refused(tmp_path, capsys, *args: str) -> str:
    """Run ``leaderboard run ARGS``; assert exit 2, one line, results untouched."""
    ckpt = tmp_path / "results.json"
    ckpt.write_text(KEEP)
    base = ["run", "--agent", "constant", "--checkpoint", str(ckpt), "-q"]
    code = main([*base, "--overwrite", *args])
    out, err = capsys.readouterr()
    lines = [x for x in err.splitlines() if x.strip()]
    assert code == 2, (out, err)
    assert len(lines) == 1 and LINE.match(lines[0]), err
    assert "Traceback" not in err and out == ""
    assert ckpt.read_text() == KEEP  # nothing ran, nothing was written
    return lines[0]


def test_learned_agent_without_agent_config(tmp_path, capsys):
    pytest.importorskip("policy.agents.learned")
    line = _refused(tmp_path, capsys, "--routes", "smoke", "--agent", "x13")
    assert "--agent x13 --agent-config ''" in line
    assert (
        'expected --agent-config CHECKPOINT (or a JSON file with "checkpoint")' in line
    )


def test_nan_in_a_json_agent_config(tmp_path, capsys):
    f = _write(tmp_path, "agent.json", '{"steer": 0.0,\n "throttle": NaN}\n')
    line = _refused(tmp_path, capsys, "--routes", "smoke", "--agent-config", f)
    assert line == (
        f"leaderboard: error: {f}:2: throttle: expected a finite number: got NaN; to "
        "fix, write a finite number in the --agent-config file"
    )


def test_resume_with_overwrite(tmp_path, capsys):
    line = _refused(tmp_path, capsys, "--routes", "smoke", "--resume")
    assert "--overwrite: expected either --resume" in line and "got both" in line


def test_a_track_the_agent_cannot_use(tmp_path, capsys):
    line = _refused(
        tmp_path, capsys, "--routes", "smoke", "--agent", "expert", "--track", "rgbd"
    )
    assert "--track rgbd: expected a track agent 'expert' can run on" in line
    assert "declares track 'privileged'" in line and "--track privileged" in line


def test_weather_with_a_protocol(tmp_path, capsys):
    line = _refused(
        tmp_path, capsys, "--routes", "smoke", "--protocol", "1W-N", "--weather", "all"
    )
    assert line.startswith("leaderboard: error: --weather: expected no --weather")
    assert "to fix, drop --weather or --protocol" in line


def test_scenarios_with_a_protocol(tmp_path, capsys):
    line = _refused(
        tmp_path,
        capsys,
        "--routes",
        "smoke",
        "--protocol",
        "AW-N",
        "--scenarios",
        "all",
    )
    assert "--scenarios: expected no --scenarios with --protocol AW-N" in line


def test_an_unknown_town(tmp_path, capsys):
    f = _write(tmp_path, "r.xml", _routes_text().replace("Tiny", "Town99"))
    line = _refused(tmp_path, capsys, "--routes", f)
    assert "r.xml:2: <route> attribute 'town'" in line and "'Town99'" in line


def test_an_empty_routes_file(tmp_path, capsys):
    f = _write(tmp_path, "empty.xml", "<routes>\n</routes>\n")
    line = _refused(tmp_path, capsys, "--routes", f)
    assert f"{f}:1: <routes>: has no <route>: expected at least one" in line


def test_a_zero_length_route(tmp_path, capsys):
    f = _write(tmp_path, "r.xml", _routes_text(goal=10.0))
    line = _refused(tmp_path, capsys, "--routes", f)
    assert f"{f}:2: <route>: route 0 is 0.0 m long once planned" in line
    assert "expected at least 1 m" in line


def test_weather_out_of_range_in_a_route(tmp_path, capsys):
    w = '    <weather cloudiness="20.0" precipitation="-5.0"/>\n'
    f = _write(tmp_path, "r.xml", _routes_text(extra_weather=w))
    line = _refused(tmp_path, capsys, "--routes", f)
    assert f"{f}:3: <weather> precipitation: expected precipitation in [0, 100]" in line
    assert "got -5.0; to fix, pass a percentage" in line


def test_nan_in_a_routes_file(tmp_path, capsys):
    text = re.sub(r'x="[^"]*"', 'x="nan"', _routes_text(), count=1)
    f = _write(tmp_path, "r.xml", text)
    line = _refused(tmp_path, capsys, "--routes", f)
    assert "r.xml:3: <waypoint> attribute 'x': expected a finite number" in line


def test_an_off_road_waypoint(tmp_path, capsys):
    text = re.sub(r'y="[^"]*"', 'y="500.0"', _routes_text(), count=1)
    f = _write(tmp_path, "r.xml", text)
    line = _refused(tmp_path, capsys, "--routes", f)
    assert f"{f}:3: <waypoint> x, y: waypoint 0 of route 0" in line
    assert "off the road in Tiny: expected within 3 m" in line


def test_an_unplannable_waypoint(tmp_path, capsys):
    lines = _routes_text().splitlines(keepends=True)
    lines[3] = lines[3].replace('z="0.0"', 'z="30.0"')  # no lane up there
    f = _write(tmp_path, "r.xml", "".join(lines))
    line = _refused(tmp_path, capsys, "--routes", f)
    assert f"{f}:4: <waypoint>: route 0: leg 0 -> 1 cannot be planned" in line


def test_nan_and_infinity_in_a_scenario_file(tmp_path, capsys):
    text = scenario_file.all_file("Tiny").read_text()
    first = re.search(r'"x": (-?[0-9.]+)', text)
    bad = text[: first.start(1)] + "NaN" + text[first.end(1) :]
    bad = bad.replace('"yaw": ', '"yaw": Infinity, "was": ', 1)
    f = _write(tmp_path, "s.json", bad)
    line = _refused(tmp_path, capsys, "--routes", "smoke", "--scenarios", f)
    assert re.search(rf"{re.escape(f)}:\d+: available_scenarios\[0\]\.Tiny", line)
    assert ".transform.x: expected a finite number: got NaN" in line
    assert "(1 more: `python -m scenarios check" in line


def test_invalid_json_in_a_scenario_file(tmp_path, capsys):
    f = _write(tmp_path, "s.json", '{"available_scenarios": [\n  {"Tiny": [}\n]}\n')
    line = _refused(tmp_path, capsys, "--routes", "smoke", "--scenarios", f)
    assert f"{f}:2: <document>: expected valid JSON" in line


def test_the_real_cli_refuses_in_one_line_too(tmp_path):
    f = _write(tmp_path, "empty.xml", "<routes/>\n")
    ckpt = tmp_path / "r.json"
    p = lb("run", "--routes", f, "--agent", "constant", "--checkpoint", str(ckpt))
    assert p.returncode == 2
    assert p.stderr.splitlines() == [
        f"leaderboard: error: {f}:1: <routes>: has no <route>: expected at least one "
        'route to run; to fix, add <route id="0" town="..."> with its <waypoint>s'
    ]
    assert not ckpt.exists()


def test_preflight_of_town05_long_plans_every_route_in_little_time(tmp_path):
    from leaderboard import preflight

    cfg = RunConfig(
        routes="town05_long", agent="expert", checkpoint=str(tmp_path / "r.json")
    )
    plan = preflight.check(cfg)
    assert [j.route_id for j in plan.jobs] == list(range(16, 26))
    assert plan.inputs["routes"] and plan.inputs["scenarios"] == ""
    assert plan.checkpoint is None and not (tmp_path / "r.json").exists()
    assert plan.seconds < 30.0  # measured ~1 s (planners built); see the README


def test_egl_problem_names_the_library_and_the_fix(monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "egl")
    assert gl.egl_problem() is None  # this machine renders with EGL
    msg = gl.egl_problem(("libEGL-not-here.so.1",))
    assert msg.startswith("MUJOCO_GL=egl: expected the EGL library")
    assert "to fix, install the EGL libraries" in msg and "\n" not in msg
    monkeypatch.setenv("MUJOCO_GL", "osmesa")
    assert gl.egl_problem(("libEGL-not-here.so.1",)) is None


def test_default_egl_keeps_what_the_user_set(monkeypatch):
    monkeypatch.delenv("MUJOCO_GL", raising=False)
    monkeypatch.delenv("PYOPENGL_PLATFORM", raising=False)
    assert gl.default_egl() == "egl"
    assert os.environ["MUJOCO_GL"] == os.environ["PYOPENGL_PLATFORM"] == "egl"
    monkeypatch.setenv("MUJOCO_GL", "osmesa")
    monkeypatch.delenv("PYOPENGL_PLATFORM")
    assert gl.default_egl() == "osmesa"
    assert os.environ["PYOPENGL_PLATFORM"] == "osmesa"
    import logging

    assert logging.getLogger("absl").getEffectiveLevel() == logging.WARNING
