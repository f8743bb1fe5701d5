"""Routes XML, the committed route sets and the suites registry."""

import numpy as np
import pytest

from scenarios.__main__ import main
from scenarios.routes import route_sets, suites
from scenarios.routes.keypoints import KEYPOINT_SPACING, densify_keypoints
from scenarios.routes.planner import Piece, plan_route, planner_for
from scenarios.routes.route_file import (
    Route,
    RouteFileError,
    dumps,
    parse_routes,
    read_routes,
    write_routes,
)

FILES = [f for _, _, f in route_sets.all_files()]


def _sample_routes():
    return [
        Route(
            16,
            "Town05",
            np.array([[1.0, 2.0, 0.0], [3.456, -4.5, 7.0], [10.0, 11.0, 0.25]]),
            np.radians([0.0, -90.0, 179.0]),
            {"cloudiness": 30.0, "sun_altitude_angle": 70.0},
        ),
        Route(3, "Tiny", np.array([[0.0, 0.0, 0.0], [-1.0, 1.0, 0.0]])),
    ]


def test_xml_round_trip_and_deterministic_bytes(tmp_path):
    path = write_routes(tmp_path / "r.xml", _sample_routes())
    text = path.read_bytes()
    got = read_routes(path)
    assert [r.id for r in got] == [16, 3]
    assert [r.town for r in got] == ["Town05", "Tiny"]
    np.testing.assert_allclose(
        got[0].waypoints, _sample_routes()[0].waypoints, atol=5e-3
    )
    np.testing.assert_allclose(np.degrees(got[0].yaw), [0.0, -90.0, 179.0], atol=0.05)
    assert got[0].weather == {"cloudiness": 30.0, "sun_altitude_angle": 70.0}
    assert got[1].yaw is None and got[1].weather is None
    assert b"<weather " in text and text.count(b"<waypoint ") == 5
    assert b'<waypoint x="0.00" y="0.00" z="0.00"/>' in text  # no yaw: no pose
    write_routes(tmp_path / "r2.xml", got)
    assert (tmp_path / "r2.xml").read_bytes() == text  # a fixed point
    assert dumps(parse_routes(text)) == text.decode()
    assert not list(tmp_path.glob(".r.xml.*"))  # no temporary files left


def test_reads_carla_style_file_with_extras():
    text = """<?xml version="1.0"?>
<routes>
   <route id="16" town="Town05">
      <waypoint pitch="0.0" roll="0.0" x="-71.4" y="-85.9" yaw="89.3" z="0.0" />
      <waypoint pitch="0.0" roll="0.0" x="-71.4" y="-60.1" yaw="89.3" z="0.0" />
      <scenarios><scenario name="x" type="Y"><trigger_point x="1"/></scenario>
      </scenarios>
   </route>
</routes>"""
    (r,) = parse_routes(text)
    assert r.id == 16 and r.waypoints.shape == (2, 3)
    assert r.keypoint_length == pytest.approx(25.8)


BAD = {
    "missing attribute": (
        '<routes>\n<route id="1" town="Town05">\n<waypoint x="1" z="0"/>\n'
        '<waypoint x="1" y="2" z="0"/>\n</route>\n</routes>',
        "routes.xml:3: <waypoint> missing attribute 'y'; to fix, give x, y and z",
    ),
    "non-numeric": (
        '<routes>\n<route id="1" town="Town05">\n<waypoint x="1" y="2" z="0"/>\n'
        '<waypoint x="1" y="north" z="0"/>\n</route>\n</routes>',
        "routes.xml:4: <waypoint> attribute 'y': expected a finite number: got 'north'",
    ),
    "unknown town": (
        '<routes>\n\n<route id="1" town="Town99">\n</route>\n</routes>',
        "routes.xml:3: <route> attribute 'town': expected one of Town01",
    ),
    "empty route": (
        '<routes>\n<route id="7" town="Town05">\n</route>\n</routes>',
        'routes.xml:2: <route id="7"> has 0 <waypoint>: expected at least 2',
    ),
    "not XML": ("this is not xml", "routes.xml:1: not well-formed XML"),
    "empty file": ("", "routes.xml:1: not well-formed XML"),
    "bad id": (
        '<routes><route id="a" town="Town05"/></routes>',
        "routes.xml:1: <route> attribute 'id': expected an integer: got 'a'",
    ),
    "duplicate id": (
        '<routes><route id="1" town="Tiny"><waypoint x="0" y="0" z="0"/>'
        '<waypoint x="1" y="0" z="0"/></route>\n<route id="1" town="Tiny"/></routes>',
        "routes.xml:2: <route> id 1 repeats",
    ),
    "wrong root": ("<route/>", "routes.xml:1: root element: expected <routes>"),
    "bad weather": (
        '<routes><route id="1" town="Tiny"><weather fog="2"/></route></routes>',
        "routes.xml:1: <weather> attribute 'fog': expected one of cloudiness",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_malformed_file_gives_one_clear_error(case, tmp_path):
    text, expected = BAD[case]
    path = tmp_path / "routes.xml"
    path.write_text(text)
    with pytest.raises(RouteFileError) as err:
        read_routes(path)
    msg = str(err.value)
    assert msg.startswith(expected), msg
    assert "\n" not in msg and "to fix, " in msg


def test_missing_file_error(tmp_path):
    with pytest.raises(RouteFileError, match="nope.xml: cannot read"):
        read_routes(tmp_path / "nope.xml")


# -- committed route sets ---------------------------------------------------------


@pytest.mark.parametrize("fname", FILES)
def test_every_committed_route_plans(fname):
    routes = read_routes(route_sets.DATA_DIR / fname)
    assert routes and len({r.id for r in routes}) == len(routes)
    set_name = fname.removesuffix(".xml").split("_")[-1]
    lo, hi = {"long": (500, 2200), "short": (100, 500)}.get(set_name, (30, 200))
    for r in routes:
        d = plan_route(r)
        assert np.linalg.norm(d.points[0] - r.waypoints[0]) <= 2.0
        assert np.linalg.norm(d.points[-1] - r.waypoints[-1]) <= 2.0
        assert lo <= d.length <= hi, (r.id, d.length)
        # CARLA-dense keypoints: legs at most 45 m (plus the snap) along the route
        legs = np.linalg.norm(np.diff(r.waypoints, axis=0), axis=1)
        assert legs.max() <= KEYPOINT_SPACING + 1.0, (r.id, legs.max())
        # the keypoint polyline (what per-km rates use) is the dense length
        assert abs(r.keypoint_length / d.length - 1.0) <= 0.02, (r.id, fname)
        if set_name in ("tiny", "smoke"):
            lanes = planner_for(r.town).road_map.lanes
            assert sum(lanes[p.lane].junction_id >= 0 for p in d.pieces) == 1


@pytest.mark.parametrize("fname", FILES)
def test_keypoint_km_is_the_dense_km(fname):
    routes = read_routes(route_sets.DATA_DIR / fname)
    kp = sum(r.keypoint_length for r in routes)
    dense = sum(plan_route(r).length for r in routes)
    assert abs(kp / dense - 1.0) <= 0.02, (fname, kp, dense)
    # on average about CARLA's density (38 m), a little denser in turns
    legs = sum(len(r.waypoints) - 1 for r in routes)
    assert 15.0 <= dense / legs <= 40.0, (fname, dense / legs)


def test_both_lists_agree_on_km(capsys):
    from leaderboard.cli import main as leaderboard_main

    assert main(["list"]) == 0  # planned dense km
    planned = {
        ln.split()[0]: float(ln.split()[2])
        for ln in capsys.readouterr().out.splitlines()[1:]
    }
    assert leaderboard_main(["list"]) == 0  # keypoint km
    listed = {
        ln.split()[0]: float(ln.split()[3])
        for ln in capsys.readouterr().out.splitlines()
    }
    assert set(listed) == set(planned) == set(suites.names())
    for name, km in planned.items():
        assert abs(listed[name] / km - 1.0) <= 0.02, (name, listed[name], km)
    assert listed["town05_long"] == pytest.approx(12.22, abs=0.005)  # CARLA: 12.30
    assert planned["town05_long"] == pytest.approx(12.35, abs=0.005)


def test_densified_keypoints_plan_the_same_route():
    grp = planner_for("Town03")
    walker = route_sets._Walker(grp, np.random.default_rng(5))
    for length in (300.0, 1200.0):
        pieces = walker.walk((grp.road_map.spawn_points[0].lane_id, 5.0), length, True)
        xyz, yaw, _ = route_sets.keypoints_for(grp, pieces)
        dxyz, dyaw = densify_keypoints(grp, xyz, yaw)
        # the file holds them rounded: both plan the very same dense route
        (sparse, dense) = parse_routes(
            dumps([Route(0, "Town03", xyz, yaw), Route(1, "Town03", dxyz, dyaw)])
        )
        a = grp.plan(sparse.waypoints, sparse.yaw)
        b = grp.plan(dense.waypoints, dense.yaw)
        np.testing.assert_array_equal(a.points, b.points)
        np.testing.assert_array_equal(a.options, b.options)
        assert a.pieces == b.pieces
        # the sparse keypoints are kept, in order, among the new ones
        kept = [int(np.flatnonzero((dxyz == p).all(axis=1))[0]) for p in xyz]
        assert kept == sorted(kept) and kept[0] == 0 and kept[-1] == len(dxyz) - 1
        assert sparse.keypoint_length < 0.97 * a.length  # corners cut
        assert abs(dense.keypoint_length / a.length - 1.0) <= 0.0125
        gaps = np.linalg.norm(np.diff(dense.waypoints, axis=0), axis=1)
        assert gaps.max() <= 45.5 and len(dxyz) > len(xyz)


def test_town05_long_matches_carla():
    routes = read_routes(route_sets.DATA_DIR / "town05_long.xml")
    assert [r.id for r in routes] == list(range(16, 26))
    grp = planner_for("Town05")
    for r in routes:
        d = plan_route(r)
        carla = route_sets.TOWN05_LONG_CARLA[r.id]
        assert abs(d.length - carla) <= 0.05 * carla, (r.id, d.length, carla)
        assert not route_sets.repeats_a_road(grp, d), r.id


def test_paper_counts():
    for town, (n_long, n_short, n_tiny) in route_sets.PAPER_COUNTS.items():
        sets = route_sets.set_names(town)
        if n_long is None:
            assert "long" not in sets
        else:
            assert len(
                read_routes(route_sets.DATA_DIR / f"{town.lower()}_long.xml")
            ) == (n_long)
        assert len(read_routes(route_sets.DATA_DIR / f"{town.lower()}_short.xml")) == (
            n_short
        )
        tiny = read_routes(route_sets.DATA_DIR / f"{town.lower()}_tiny.xml")
        n_moves = len(route_sets.movements(planner_for(town)))
        assert len(tiny) == min(n_tiny, n_moves)


@pytest.mark.parametrize(
    ("town", "set_name"), [("Town02", s) for s in route_sets.SETS] + [("Tiny", "smoke")]
)
def test_committed_files_match_a_regeneration(town, set_name):
    fname = "smoke.xml" if set_name == "smoke" else route_sets.file_name(town, set_name)
    got = route_sets.generate(town, set_name, planner_for(town))
    assert dumps(got) == (route_sets.DATA_DIR / fname).read_text(encoding="utf-8"), (
        f"{fname} is stale: run `python -m scenarios routes --regenerate`"
    )


def test_replanning_keypoints_reproduces_the_walk():
    grp = planner_for("Town03")
    walker = route_sets._Walker(grp, np.random.default_rng(5))
    for length in (300.0, 1200.0):
        pieces = walker.walk((grp.road_map.spawn_points[0].lane_id, 5.0), length, True)
        assert route_sets.route_length(pieces) == pytest.approx(length)
        xyz, yaw, route = route_sets.keypoints_for(grp, pieces)
        replanned = grp.plan(xyz, yaw)
        want = grp.densify(pieces).length
        assert abs(replanned.length - want) <= 0.01 * want
        assert replanned.length == pytest.approx(route.length)
        assert len(xyz) <= length / 50.0 + 2  # sparse: at most one per 50 m


def test_piece_cut():
    pieces = [Piece(0, 10.0, 30.0), Piece(1, 0.0, 20.0)]
    cut = route_sets._cut(pieces, 15.0, 25.0)
    assert cut == [Piece(0, 25.0, 30.0), Piece(1, 0.0, 5.0)]


# -- suites ------------------------------------------------------------------------


@pytest.mark.parametrize("name", suites.names())
def test_every_suite_resolves(name):
    s = suites.load(name)
    assert s.routes and len(s.routes) == len(s.origins)
    assert all(p.is_file() for p in s.files)


def test_suite_contents():
    assert len(suites.load("town05_long").routes) == 10
    assert "benchmark" in suites.load("town05_long").tags
    val = suites.load("validation")
    assert {r.town for r in val.routes} == {"Town05"}
    assert set(val.origins) == {"town05_short", "town05_tiny"}
    train = suites.load("training")
    assert "Town05" not in {r.town for r in train.routes}
    assert {r.town for r in train.routes} == {
        "Town01",
        "Town02",
        "Town03",
        "Town04",
        "Town06",
        "Town07",
        "Town10",
    }
    n_all = len(suites.load("all").routes)
    assert n_all == len(train.routes) + len(val.routes) + 10
    smoke = suites.load("smoke")
    assert len(smoke.routes) == 3 and {r.town for r in smoke.routes} == {"Tiny"}
    assert suites.names("smoke") == ["smoke"]


def test_unknown_suite_lists_names():
    with pytest.raises(ValueError, match="expected one of town01_long, .*smoke"):
        suites.load("town05_longest")
    with pytest.raises(ValueError, match="already registered"):
        suites.register_suite("smoke", ["smoke.xml"])


def test_cli_list(capsys):
    assert main(["list", "--keypoint"]) == 0
    out = capsys.readouterr().out
    row = next(ln for ln in out.splitlines() if ln.startswith("town05_long "))
    assert row.split()[1] == "10"
    assert float(row.split()[2]) == 12.22  # keypoint km (CARLA's file: 12.30)
