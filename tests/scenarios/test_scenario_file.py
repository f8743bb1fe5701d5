"""Scenario JSON files: round trip, committed generated files, the linter's problems."""

import glob
import json
from contextlib import nullcontext

import numpy as np
import pytest

from scenarios import scenario_file as sf
from scenarios import scenario_gen
from scenarios.events import registry
from scenarios.routes.planner import road_map_for

FILES = sorted(glob.glob(str(sf.DATA_DIR / "*_all_scenarios.json")))


def _configs():
    a = sf.Transform(-14.3, 2.04, 0.0, -179.5, 0.0)
    b = sf.Transform(30.19, 2.4, 0.0, -179.5, 0.0)
    left = sf.Transform(-42.16, -27.75, 0.0, 119.7, 0.0)
    return [
        sf.EventConfig("DoubleGreen", a, (("left", (left,)),), "Tiny"),
        sf.EventConfig("Scenario3", b, (), "Tiny"),
        sf.EventConfig("Scenario7", a, (("left", (left,)), ("front", (b,))), "Tiny"),
    ]


def test_round_trip_is_exact_and_deterministic(tmp_path):
    configs = _configs()
    p = sf.write(tmp_path / "s.json", configs)
    back = sf.read(p)
    # Written grouped by type (numeric Scenario order first, then our own).
    assert [c.type for c in back] == ["Scenario3", "Scenario7", "DoubleGreen"]
    assert sorted(back, key=lambda c: c.type) == sorted(configs, key=lambda c: c.type)
    assert back[1].actors("front")[0].x == 30.19
    assert back[0].line == 4  # one configuration per line
    text = p.read_text()
    sf.write(p, back)
    assert p.read_text() == text
    assert json.loads(text)["available_scenarios"][0]["Tiny"][0]["scenario_type"] == (
        "Scenario3"
    )
    assert sf.check(p) == []


def test_carla_style_string_numbers_are_accepted(tmp_path):
    p = tmp_path / "carla.json"
    p.write_text(
        '{"available_scenarios": [{"Tiny": [{"scenario_type": "Scenario3",\n'
        '"available_event_configurations": [{"transform": {"x": "30.19", "y": "2.4",'
        ' "z": "0.0", "yaw": "-179.5", "pitch": "0"}}]}]}]}'
    )
    (c,) = sf.read(p)
    assert (c.transform.x, c.transform.yaw, c.line) == (30.19, -179.5, 2)
    assert sf.check(p) == []


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.rsplit("/", 1)[-1])
def test_committed_files_load_and_lie_on_lanes(path):
    configs = sf.read(path)
    assert configs
    town = configs[0].town
    assert {c.town for c in configs} == {town}
    assert {c.type for c in configs} <= set(registry.names())
    rm = road_map_for(town)
    r = [abs(rm.locate(np.array([c.transform.x, c.transform.y]))[2]) for c in configs]
    assert max(r) < 0.05  # lane centre points, rounded to the cm
    assert sf.check(path) == []


def test_generated_files_are_current():
    for town in ("Tiny", "Town01"):
        text = sf.all_file(town).read_text()
        assert sf.dumps(scenario_gen.generate_town(town)) == text


def test_resolve_none_all_and_file(tmp_path):
    assert sf.resolve("none", "Tiny") == []
    assert sf.resolve("all", "tiny") == sf.read(sf.all_file("Tiny"))
    p = sf.write(tmp_path / "x.json", _configs())
    assert len(sf.resolve(p, "Tiny")) == 3
    assert sf.resolve(p, "Town01") == []


GOOD = (
    '{"available_scenarios": [{\n'  # 1
    '  "Tiny": [\n'  # 2
    '    {"scenario_type": "Scenario3",\n'  # 3
    '     "available_event_configurations": [\n'  # 4
    '       {"transform": {"x": 30.19, "y": 2.4, "z": 0.0, "yaw": -179.5,\n'  # 5
    '                      "pitch": 0.0}}\n'  # 6
    "     ]}\n"  # 7
    "  ]\n"  # 8
    "}]}\n"
)
CFG = "available_scenarios[0].Tiny[0].available_event_configurations[0]"

MALFORMED = [
    # (edit of GOOD, line, field, message fragment)
    (("30.19, ", "30.19 "), 5, "<document>", "expected valid JSON"),
    (
        ('"Scenario3"', '"Scenario99"'),
        3,
        "available_scenarios[0].Tiny[0].scenario_type",
        "'Scenario99'",
    ),
    ((', "yaw": -179.5', ""), 5, CFG + ".transform", "missing field 'yaw'"),
    (('"x": 30.19', '"x": "abc"'), 5, CFG + ".transform.x", "finite number"),
    (('"y": 2.4', '"y": true'), 5, CFG + ".transform.y", "finite number"),
    (('"Tiny"', '"Town99"'), 2, "available_scenarios[0].Town99", "'Town99'"),
    (('"x": 30.19', '"x": 900.0'), 5, CFG + ".transform", "within 3 m of a lane"),
    # Against the lane: no route point can match the trigger (15 deg tolerance).
    (('"yaw": -179.5', '"yaw": 0.5'), 5, CFG + ".transform.yaw", "lanes there head"),
    (('"transform"', '"transfrom"'), 5, CFG, "missing 'transform'"),
    (
        ('"scenario_type": "Scenario3",', ""),
        3,
        "available_scenarios[0].Tiny[0]",
        "missing 'scenario_type'",
    ),
    (
        ('"available_scenarios"', '"scenarios"'),
        1,
        "<document>",
        "'available_scenarios'",
    ),
    (
        ('"pitch": 0.0}}', '"pitch": 0.0}, "other_actors": {"behind": []}}'),
        6,
        CFG + ".other_actors.behind",
        "expected a side",
    ),
    # NaN and +-Infinity: Python's json reads them; the file is refused, no traceback.
    (('"x": 30.19', '"x": NaN'), 5, CFG + ".transform.x", "got NaN"),
    (('"z": 0.0, "yaw"', '"z": Infinity, "yaw"'), 5, CFG + ".transform.z", "Infinity"),
    (('"pitch": 0.0}', '"pitch": -Infinity}'), 6, CFG + ".transform.pitch", "-Inf"),
    (
        ('"pitch": 0.0}}', '"pitch": 0.0}, "weight": NaN}'),
        6,
        CFG + ".weight",
        "expected a finite number: got NaN",
    ),
]


@pytest.mark.parametrize("edit,line,field,fragment", MALFORMED)
def test_malformed_files_yield_the_right_problem(tmp_path, edit, line, field, fragment):
    text = GOOD.replace(*edit)
    assert text != GOOD
    p = tmp_path / "bad.json"
    p.write_text(text)
    problems = sf.check(p)
    assert len(problems) == 1, problems
    (pr,) = problems
    assert (pr.file, pr.line, pr.field) == ("bad.json", line, field)
    assert fragment in pr.message
    assert pr.fix
    # read() checks the structure only (no road maps): lanes are check()'s job.
    ctx = nullcontext() if "lane" in fragment else pytest.raises(sf.ScenarioFileError)
    with ctx:
        sf.read(p)


def test_every_problem_is_reported(tmp_path):
    text = (
        GOOD.replace('"x": 30.19', '"x": "abc"')
        .replace(', "yaw": -179.5', "")
        .replace('"Scenario3"', '"Nope"')
    )
    p = tmp_path / "bad.json"
    p.write_text(text)
    got = sorted((pr.line, pr.field) for pr in sf.check(p))
    assert got == [
        (3, "available_scenarios[0].Tiny[0].scenario_type"),
        (5, CFG + ".transform"),
        (5, CFG + ".transform.x"),
    ]
    assert sf.check(tmp_path / "missing.json")[0].line == 1
    assert sf.check(sf.all_file("Tiny")) == []
