"""The scenario linter: one clear line per problem, every problem, exit codes."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from scenarios.__main__ import main
from scenarios.authoring import lint
from scenarios.authoring.loader import load_scenario
from scenarios.problems import ScenarioFileError
from scenarios.routes.planner import road_map_for

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "scenarios" / "examples").glob("*.xml"))
LINE = re.compile(
    r"^(?P<file>.+?):(?P<line>\d+): (?P<field>[^:]+): (?P<msg>.+); to fix, (?P<fix>.+)$"
)

MJCF = """<mujoco model="t">
  <custom>
    <text name="mjtown" data='{
      "name": "t", "description": "A cone and a walker.", "town": "Tiny",
      "placement": {"lane": 0, "s": 10.0},
      "actors": [{"body": "w", "path": [[0, -3], [0, 3]], "speed": 1.0,
                  "trigger": {"distance": 10, "point": [0, 0]}}]
    }'/>
  </custom>
  <worldbody>
    <geom name="cone" class="cone" type="cylinder" size="0.2 0.4" pos="0 0 0.4"/>
    <body name="w" childclass="pedestrian">
      <geom name="torso" type="capsule" size="0.2 0.5" pos="0 0 1"/>
    </body>
  </worldbody>
</mujoco>
"""

# (case, text replaced, replacement, line, field): each gives exactly one problem.
MJCF_CASES = [
    ("xml syntax", "    </body>", "    </bod>", 14, "xml"),
    ("unknown class", 'class="cone"', 'class="cnoe"', 11, "<geom> class"),
    ("geom without a class", 'class="cone" ', "", 11, "<geom> class"),
    ("bad metadata json", '"speed": 1.0,', '"speed": 1.0,,', 6, "metadata"),
    ("placement not a number", '"s": 10.0', '"s": "ten"', 5, "metadata placement.s"),
    (
        "placement off the map",
        '"lane": 0,',
        '"lane": 999,',
        5,
        "metadata placement.lane",
    ),
    (
        "placement unknown kind",
        '{"lane": 0, "s": 10.0}',
        '{"s": 10.0}',
        5,
        "metadata placement",
    ),
    (
        "actor body missing",
        '"body": "w"',
        '"body": "walker"',
        6,
        "metadata actors[0].body",
    ),
    ("path too short", "[[0, -3], [0, 3]]", "[[0, -3]]", 6, "metadata actors[0].path"),
    ("negative speed", '"speed": 1.0', '"speed": -1', 6, "metadata actors[0].speed"),
    ("mujoco compile error", 'size="0.2 0.4"', 'size="0.2"', 11, "<geom>"),
    (
        "unknown attribute",
        'pos="0 0 0.4"/>',
        'pos="0 0 0.4" colour="red"/>',
        11,
        "<geom> colour",
    ),
    ("missing metadata", '<text name="mjtown"', '<text name="other"', 1, "metadata"),
    (
        "a joint on a prop",
        '<geom name="torso"',
        '<joint type="hinge"/><geom name="torso"',
        13,
        "<joint>",
    ),
    # MuJoCo compiles a NaN position; the linter refuses it (and infinities).
    ("nan in a pos", 'pos="0 0 0.4"', 'pos="nan 0 0.4"', 11, "<geom> pos"),
    ("inf in a size", 'size="0.2 0.5"', 'size="0.2 inf"', 13, "<geom> size"),
    ("NaN in the metadata", '"s": 10.0', '"s": NaN', 3, "metadata placement.s"),
]
# The MJCF cases whose problem the scenario loader does not raise (lint only).
LINT_ONLY = {"nan in a pos", "inf in a size", "NaN in the metadata"}


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_clean_mjcf_and_examples_have_no_problems(tmp_path):
    assert lint.check(_write(tmp_path, "clean.xml", MJCF)) == []
    for path in EXAMPLES:
        assert lint.check(path) == [], path
    assert len(EXAMPLES) == 4


@pytest.mark.parametrize(
    "name,old,new,where",
    [
        (
            "pedestrian_behind_car.xml",
            '"point": [0.0, -3.5]',
            '"point": [-30.0, -30.0]',
            "from route 9 of town05_tiny.xml, beyond its distance 16 m",
        ),
        (
            "broken_truck.xml",
            '"point": [0.0, 0.0]',
            '"point": [0.0, 400.0]',
            "from every lane centre line, beyond its distance 20 m",
        ),
    ],
)
def test_a_trigger_that_can_never_fire_is_reported(tmp_path, name, old, new, where):
    src = ROOT / "scenarios" / "examples" / name
    text = src.read_text()
    assert text.count(old) == 1
    path = _write(tmp_path, name, text.replace(old, new))
    (prob,) = lint.check(path)
    line = next(i for i, s in enumerate(text.splitlines()) if '"body"' in s)
    assert (prob.line, prob.field) == (line, "metadata actors[0].trigger")
    assert prob.message.startswith("a trigger that can never fire: its point is ")
    assert prob.message.endswith(where)
    d = float(re.search(r"its point is ([0-9.]+) m", prob.message).group(1))
    assert d > 16.0


@pytest.mark.parametrize(("case", "old", "new", "line", "field"), MJCF_CASES)
def test_each_malformed_mjcf_gives_one_clear_problem(
    tmp_path, capsys, case, old, new, line, field
):
    assert old in MJCF
    path = _write(tmp_path, "bad.xml", MJCF.replace(old, new, 1))
    problems = lint.check(path)
    assert len(problems) == 1, [str(p) for p in problems]
    p = problems[0]
    assert (p.file, p.line, p.field) == (str(path), line, field)
    assert p.message and p.fix
    if case not in LINT_ONLY:
        with pytest.raises(ScenarioFileError) as err:
            load_scenario(path)
        assert (err.value.line, err.value.field) == (line, field)
    assert main(["check", str(path)]) == 1
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 1
    m = LINE.match(out[0])
    assert (
        m and m["file"] == str(path) and int(m["line"]) == line and m["field"] == field
    )


def test_every_mjcf_problem_is_collected(tmp_path):
    text = (
        MJCF.replace('class="cone"', 'class="cnoe"')
        .replace('"speed": 1.0', '"speed": 0')
        .replace('"s": 10.0', '"s": "x"')
        .replace('pos="0 0 1"', 'pos="0 0 1" colour="red"')
    )
    problems = lint.check(_write(tmp_path, "many.xml", text))
    got = sorted((p.line, p.field) for p in problems)
    # The attribute is only checked once the file builds: the other three first.
    assert got == [
        (5, "metadata placement.s"),
        (6, "metadata actors[0].speed"),
        (11, "<geom> class"),
    ]


# ------------------------------------------------------------------ routes
def _routes_text():
    rm = road_map_for("Tiny")
    lane = rm.lanes[0]
    a, b = lane.position_at(10.0), lane.position_at(60.0)
    return (
        "<routes>\n"
        '  <route id="0" town="Tiny">\n'
        f'    <waypoint x="{a[0]:.2f}" y="{a[1]:.2f}" z="0.0"/>\n'
        f'    <waypoint x="{b[0]:.2f}" y="{b[1]:.2f}" z="0.0"/>\n'
        "  </route>\n"
        '  <route id="1" town="Tiny">\n'
        f'    <waypoint x="{b[0]:.2f}" y="{b[1]:.2f}" z="0.0"/>\n'
        f'    <waypoint x="{a[0]:.2f}" y="{a[1]:.2f}" z="0.0"/>\n'
        "  </route>\n"
        "</routes>\n"
    )


def _routes_case(kind):
    t = _routes_text().splitlines(keepends=True)
    if kind == "xml syntax":
        t[4] = "  </rout>\n"
    elif kind == "non-numeric x":
        t[2] = re.sub(r'x="[^"]*"', 'x="east"', t[2])
    elif kind == "missing z":
        t[3] = t[3].replace(' z="0.0"', "")
    elif kind == "unknown town":
        t[5] = t[5].replace("Tiny", "Town99")
    elif kind == "empty route":
        t[7] = ""
    elif kind == "duplicate id":
        t[5] = t[5].replace('id="1"', 'id="0"')
    elif kind == "off road":
        t[3] = re.sub(r'y="[^"]*"', 'y="500.0"', t[3])
    elif kind == "unplannable leg":
        t[3] = t[3].replace('z="0.0"', 'z="30.0"')
    elif kind == "NaN waypoint":
        t[3] = re.sub(r'y="[^"]*"', 'y="NaN"', t[3])
    elif kind == "no routes":
        t = [t[0], t[-1]]
    elif kind == "weather out of range":
        t[1] += '    <weather cloudiness="150.0" sun_altitude_angle="60.0"/>\n'
    elif kind == "zero-length route":
        t[3] = t[2]  # the goal is the start
    return "".join(t)


ROUTE_CASES = [
    ("xml syntax", 5, "xml"),
    ("non-numeric x", 3, "<waypoint> x"),
    ("missing z", 4, "<waypoint> z"),
    ("unknown town", 6, "<route> town"),
    ("empty route", 6, "<route>"),
    ("duplicate id", 6, "<route> id"),
    ("off road", 4, "<waypoint> x, y"),
    ("unplannable leg", 4, "<waypoint>"),
    ("NaN waypoint", 4, "<waypoint> y"),
    ("no routes", 1, "<routes>"),
    ("weather out of range", 3, "<weather> cloudiness"),
    ("zero-length route", 2, "<route>"),
]


def test_clean_routes_files_have_no_problems(tmp_path):
    assert lint.check(_write(tmp_path, "r.xml", _routes_text())) == []
    for name in ("smoke.xml", "town05_short.xml", "tiny.xml"):
        path = ROOT / "scenarios" / "data" / "routes" / name
        if path.exists():
            assert lint.check(path) == [], name


@pytest.mark.parametrize(("kind", "line", "field"), ROUTE_CASES)
def test_each_malformed_routes_file_gives_one_clear_problem(
    tmp_path, kind, line, field
):
    path = _write(tmp_path, "r.xml", _routes_case(kind))
    problems = lint.check(path)
    assert len(problems) == 1, [str(p) for p in problems]
    p = problems[0]
    assert (p.line, p.field) == (line, field)
    assert LINE.match(str(p)), str(p)
    if kind == "off road":
        assert re.search(
            r"is \d+\.\d m off the road in Tiny: expected within 3 m", p.message
        )
    if kind == "unplannable leg":
        assert "leg 0 -> 1 cannot be planned" in p.message and "waypoint 1" in p.message
    if kind == "weather out of range":
        assert p.message == "expected cloudiness in [0, 100]: got 150.0"
    if kind == "zero-length route":
        assert p.message == (
            "route 0 is 0.0 m long once planned: expected at least 1 m"
        )


def test_every_routes_problem_is_collected(tmp_path):
    t = (
        _routes_text()
        .replace('x="', 'x="q', 1)
        .replace('town="Tiny"', 'town="Nowhere"', 2)
    )
    t = t.replace('id="1"', 'id="0"')
    problems = lint.check(_write(tmp_path, "r.xml", t))
    got = [(p.line, p.field) for p in problems]
    assert got == [
        (2, "<route> town"),
        (3, "<waypoint> x"),
        (6, "<route> id"),
        (6, "<route> town"),
    ]


# ------------------------------------------------------------------ scenario JSON
def test_scenario_json_is_checked(tmp_path):
    path = _write(tmp_path, "s.json", '{"available_scenarios": [\n')
    problems = lint.check(path)
    assert len(problems) >= 1
    assert all(p.file == str(path) and p.fix for p in problems)
    try:
        import scenarios.scenario_file  # noqa: F401
    except ImportError:
        assert "scenario JSON checking not available" in problems[0].message
    else:
        assert problems[0].line >= 1


# ------------------------------------------------------------------ command line
def test_cli_exit_codes(tmp_path):
    bad = _write(tmp_path, "bad.xml", MJCF.replace('class="cone"', 'class="cnoe"'))
    clean = EXAMPLES[0]

    def run(*files):
        return subprocess.run(
            [sys.executable, "-m", "scenarios", "check", *map(str, files)],
            cwd=ROOT, capture_output=True, text=True, timeout=120,
        )  # fmt: skip

    r = run(clean, bad)
    assert r.returncode == 1
    lines = r.stdout.splitlines()
    msg = "unknown semantic class 'cnoe'; to fix, use one of"
    assert lines == [f"{bad}:11: <geom> class: {msg} {lint_names()}"]
    assert run(clean).returncode == 0
    r = run(tmp_path / "missing.xml")
    assert r.returncode == 2
    assert r.stdout.startswith(f"{tmp_path / 'missing.xml'}:0: file: cannot read")


def test_cli_reports_nan_in_scenario_json_without_a_traceback(tmp_path):
    path = _write(
        tmp_path,
        "s.json",
        '{"available_scenarios": [{"Tiny": [{"scenario_type": "Scenario3",\n'
        '"available_event_configurations": [{"transform": {"x": NaN, "y": 2.4,\n'
        '"z": 0.0, "yaw": Infinity, "pitch": 0.0}}]}]}]}\n',
    )
    r = subprocess.run(
        [sys.executable, "-m", "scenarios", "check", str(path)],
        cwd=ROOT, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert r.returncode == 1 and r.stderr == ""
    lines = r.stdout.splitlines()
    assert [LINE.match(x)["line"] for x in lines] == ["2", "3"]
    assert [LINE.match(x)["field"].rsplit(".", 1)[1] for x in lines] == ["x", "yaw"]
    assert "got NaN" in lines[0] and "got Infinity" in lines[1]


def lint_names():
    from scenarios.authoring.classes import names

    return names()


def test_not_a_scenario_file(tmp_path):
    p = _write(tmp_path, "x.xml", "<svg/>")
    (prob,) = lint.check(p)
    assert (prob.line, prob.field) == (1, "kind")
