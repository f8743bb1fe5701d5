"""World building: determinism, MJCF conventions, physics sanity, a rendered frame.

Runs on every town of ``worlds.towns`` that the generator provides, plus a small
hand-built road map (a signalised cross junction and an elevated road).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from dm_control import mjcf

from worlds import builder, catalog, towns
from worlds import semantics as S
from worlds.dressing import dress as dressing
from worlds.errors import WorldNotFoundError
from worlds.roadmap import (
    Crosswalk,
    Junction,
    Lane,
    Road,
    RoadMap,
    SpawnPoint,
    StopLine,
    Surface,
    TrafficLight,
)
from worlds.scenery import TownStyle
from worlds.semantics import SemanticClass as C

GEOM_BUDGET = 1800  # physics cost follows the geom count

J = 12.0  # junction half size [m]
ARM = 80.0  # arm length from the centre [m]
W = 3.5  # lane width [m]
SW = 3.0  # sidewalk width [m]
DECK_Y = 100.0
DECK_Z = 6.0


def _rot(p: np.ndarray, k: int) -> np.ndarray:
    a = k * math.pi / 2
    c, s = round(math.cos(a)), round(math.sin(a))
    q = p.copy()
    q[:, 0], q[:, 1] = c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1]
    return q


def _line(x0, x1, y, n=17, z=None) -> np.ndarray:
    x = np.linspace(x0, x1, n)
    zz = np.zeros(n) if z is None else z
    return np.stack([x, np.full(n, y), zz], 1)


def _ribbon(x0, x1, y0, y1, z=None, n=17) -> np.ndarray:
    left = _line(x0, x1, y1, n, z)
    right = _line(x0, x1, y0, n, z)
    return np.concatenate([left, right[::-1]])


def deck_z(x: np.ndarray) -> np.ndarray:
    """Height [m] of the elevated road at ``x`` [m]: ramps up, flat, ramps down."""
    return np.interp(x, [-200, -170, -130, -100], [0.0, DECK_Z, DECK_Z, 0.0])


def cross_roadmap(town: str = "Handmade") -> RoadMap:
    """A 4-arm signalised cross junction with sidewalks, plus an elevated road."""
    centers: list[np.ndarray] = []
    meta: list[tuple[int, int]] = []  # (road, arm direction: 0 out, 1 in)
    for k in range(4):
        centers.append(_rot(_line(J, ARM, -W / 2), k))  # outgoing
        meta.append((k, 0))
        centers.append(_rot(_line(ARM, J, W / 2), k))  # incoming
        meta.append((k, 1))
    conn = []  # (from in lane, to out lane, turn)
    for a in range(4):
        for b in range(4):
            if a != b:
                turn = {2: "straight", 1: "right", 3: "left"}[(b - a) % 4]
                conn.append((2 * a + 1, 2 * b, turn))
    succ: dict[int, list[int]] = {i: [] for i in range(8 + len(conn))}
    pred: dict[int, list[int]] = {i: [] for i in range(8 + len(conn))}
    conn_lines = []
    for ci, (a, b, _) in enumerate(conn):
        lid = 8 + ci
        p0, p1 = centers[a][-1], centers[b][0]
        conn_lines.append(np.stack([p0, 0.5 * (p0 + p1), p1]))
        succ[a].append(lid)
        pred[lid].append(a)
        succ[lid].append(b)
        pred[b].append(lid)
    lanes = []
    for i, c in enumerate(centers):
        lanes.append(
            Lane(i, meta[i][0], -1, c, W, 13.9, tuple(succ[i]), tuple(pred[i]))
        )
    for ci, (_, _, turn) in enumerate(conn):
        lid = 8 + ci
        lanes.append(
            Lane(
                lid,
                -1,
                0,
                conn_lines[ci],
                W,
                8.0,
                tuple(succ[lid]),
                tuple(pred[lid]),
                turn=turn,
            )
        )
    n0 = len(lanes)
    xs = np.linspace(-200, -100, 51)
    east = np.stack([xs, np.full_like(xs, DECK_Y - W / 2), deck_z(xs)], 1)
    west = east[::-1].copy()
    west[:, 1] = DECK_Y + W / 2
    lanes.append(Lane(n0, 5, -1, east, W, 13.9, kind="bridge"))
    lanes.append(Lane(n0 + 1, 5, -1, west, W, 13.9, kind="bridge"))

    roads = tuple(Road(k, (2 * k, 2 * k + 1)) for k in range(4))
    roads += (Road(4, ()), Road(5, (n0, n0 + 1), kind="bridge", elevated=True))
    sq = np.array([[-J, -J], [J, -J], [J, J], [-J, J]])
    junction = Junction(0, (0.0, 0.0), sq, tuple(range(8, n0)), True)
    surfaces = [Surface(int(C.ROAD), np.c_[sq, np.zeros(4)], "fan")]
    stop_lines, crosswalks, lights, spawns = [], [], [], []
    for k in range(4):
        surfaces.append(Surface(int(C.ROAD), _rot(_ribbon(J, ARM, -W, W), k), "ribbon"))
        for y0, y1 in ((W, W + SW), (-W - SW, -W)):
            surfaces.append(
                Surface(
                    int(C.SIDEWALK), _rot(_ribbon(J, ARM, y0, y1), k), "ribbon", 0.15
                )
            )
        inc = 2 * k + 1
        a = _rot(np.array([[J, W, 0.0], [J, 0.0, 0.0]]), k)
        stop_lines.append(StopLine(k, inc, 0, tuple(a[0, :2]), tuple(a[1, :2])))
        cw = _rot(
            np.array(
                [[J - 3.5, -W, 0], [J - 0.5, -W, 0], [J - 0.5, W, 0], [J - 3.5, W, 0]],
                float,
            ),
            k,
        )[:, :2]
        crosswalks.append(Crosswalk(k, 0, cw))
        head = _rot(np.array([[J + 0.5, W / 2, 5.2]]), k)[0]
        lights.append(
            TrafficLight(
                k,
                0,
                k,
                (inc,),
                (k,),
                tuple(head),
                k * math.pi / 2,
                (f"tl{k}_red", f"tl{k}_yellow", f"tl{k}_green"),
            )
        )
        c0 = centers[inc][0]
        spawns.append(
            SpawnPoint(float(c0[0]), float(c0[1]), 0.0, (k + 2) * math.pi / 2, inc, 0.0)
        )
    dz = deck_z(xs)
    surfaces.append(
        Surface(
            int(C.ROAD),
            np.concatenate(
                [
                    np.stack([xs, np.full_like(xs, DECK_Y + W), dz], 1),
                    np.stack([xs, np.full_like(xs, DECK_Y - W), dz], 1)[::-1],
                ]
            ),
            "ribbon",
        )
    )
    rm = RoadMap(
        town=town,
        seed=0,
        bounds=(-210.0, -90.0, 90.0, 110.0),
        lanes=tuple(lanes),
        roads=roads,
        junctions=(junction,),
        stop_lines=tuple(stop_lines),
        crosswalks=tuple(crosswalks),
        traffic_lights=tuple(lights),
        spawn_points=tuple(spawns),
        surfaces=tuple(surfaces),
    )
    rm.validate()
    return rm


# --------------------------------------------------------------------------- helpers
def _generated(town: str) -> bool:
    try:
        towns.canonical_name(town)
        return True
    except WorldNotFoundError:
        return False


TOWNS = [pytest.param(t, marks=()) for t in towns.TOWN_NAMES]


def _read_all(d) -> dict[str, bytes]:
    return {
        str(p.relative_to(d)): p.read_bytes()
        for p in sorted(d.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
def town_builds(tmp_path_factory):
    """town -> (dir of build 1, dir of build 2, stats), built lazily once."""
    cache: dict[str, tuple] = {}

    def get(town: str):
        if not _generated(town):
            pytest.skip(f"{town} is not generated yet")
        if town not in cache:
            a = tmp_path_factory.mktemp(f"{town}_a")
            b = tmp_path_factory.mktemp(f"{town}_b")
            xml_a, stats = catalog.build(town, 0, a)
            catalog.build(town, 0, b)
            cache[town] = (a, b, xml_a, stats)
        return cache[town]

    return get


def _handmade_world(tmp_path, seed=0):
    rm = dressing.with_lamp_names(cross_roadmap())
    style = TownStyle()
    sc = dressing.dress(rm, style, seed)
    root, stats = builder.build_model(sc, rm, style)
    xml = builder.write_world(tmp_path, root, rm, stats, version="test", seed=seed)
    return rm, sc, xml, stats


@pytest.fixture(scope="module")
def handmade(tmp_path_factory):
    rm, sc, xml, stats = _handmade_world(tmp_path_factory.mktemp("handmade"))
    model = mujoco.MjModel.from_xml_path(str(xml))
    return rm, sc, xml, stats, model


def _check_conventions(model: mujoco.MjModel, rm: RoadMap) -> None:
    cls = model.geom_user[:, 0]
    assert model.ngeom > 0
    assert cls.min() >= 0 and cls.max() <= 22
    for tl in rm.traffic_lights:
        assert len(tl.lamps) == 3 and all(tl.lamps)
        for name in tl.lamps:
            g = model.geom(name)
            assert int(model.geom_user[g.id, 0]) == int(C.TRAFFIC_LIGHT)
            assert model.geom_group[g.id] == S.GROUP_STATIC_VISUAL
            assert model.geom_contype[g.id] == 0
    col = model.geom_group == S.GROUP_STATIC_COLLISION
    assert col.sum() > 0
    assert np.all(model.geom_contype[col] & S.OBSTACLE_BIT)
    assert np.all(model.geom_conaffinity[col] & S.OBSTACLE_BIT)
    assert np.all(model.geom_rgba[col, 3] > 0)  # alpha 0 would hide them from rays
    assert np.all(model.geom_type[col] != mujoco.mjtGeom.mjGEOM_MESH)
    mesh = model.geom_type == mujoco.mjtGeom.mjGEOM_MESH
    assert mesh.sum() > 0
    assert np.all(model.geom_group[mesh] == S.GROUP_STATIC_VISUAL)
    assert np.all(model.geom_contype[mesh] == 0)
    assert np.all(model.geom_conaffinity[mesh] == 0)
    ground = model.geom("ground").id
    assert model.geom_type[ground] == mujoco.mjtGeom.mjGEOM_PLANE
    assert model.geom_size[ground, 2] == 50.0
    assert model.geom_contype[ground] == S.GROUND_BIT
    assert model.ngeom < GEOM_BUDGET
    # near plane 0.1 m, far plane >= 600 m
    assert model.vis.map.znear * model.stat.extent == pytest.approx(0.1, rel=1e-3)
    assert model.vis.map.zfar * model.stat.extent >= 600.0
    assert model.vis.quality.offsamples == 0
    assert model.opt.timestep == 0.01


def _steps_without_warnings(model: mujoco.MjModel, n: int = 200) -> None:
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data, nstep=n)
    assert data.time == pytest.approx(n * model.opt.timestep)
    assert [int(w.number) for w in data.warning] == [0] * len(data.warning)


# ------------------------------------------------------------------- per generated town
@pytest.mark.parametrize("town", TOWNS)
def test_build_twice_is_byte_identical(town, town_builds):
    a, b, _, _ = town_builds(town)
    fa, fb = _read_all(a), _read_all(b)
    assert sorted(fa) == sorted(fb)
    assert any(k.startswith("assets/") for k in fa)
    assert f"{town.lower()}.xml" in fa and f"{town.lower()}.roadmap.json" in fa
    for k in fa:
        assert fa[k] == fb[k], k


@pytest.mark.parametrize("town", TOWNS)
def test_model_loads_with_conventions(town, town_builds):
    _, _, xml, stats = town_builds(town)
    model = mujoco.MjModel.from_xml_path(str(xml))
    rm = RoadMap.load(xml.with_name(f"{town.lower()}.roadmap.json"))
    _check_conventions(model, rm)
    assert model.ngeom == stats.geoms
    assert (model.geom_type == mujoco.mjtGeom.mjGEOM_MESH).sum() == stats.merged_meshes
    assert (model.geom_group == S.GROUP_STATIC_COLLISION).sum() == stats.collision_prims


@pytest.mark.parametrize("town", TOWNS)
def test_physics_200_steps_without_warnings(town, town_builds):
    _, _, xml, _ = town_builds(town)
    _steps_without_warnings(mujoco.MjModel.from_xml_path(str(xml)))


# ------------------------------------------------------------------- hand-built map
def test_handmade_conventions_and_steps(handmade):
    rm, _, _, stats, model = handmade
    _check_conventions(model, rm)
    assert stats.named == 3 * len(rm.traffic_lights) == 12
    _steps_without_warnings(model)


def test_dressing_is_deterministic_per_seed():
    rm = cross_roadmap()
    a = dressing.dress(rm, TownStyle(), 3)
    b = dressing.dress(rm, TownStyle(), 3)
    c = dressing.dress(rm, TownStyle(), 4)
    assert a.prims == b.prims
    assert len(a.meshes) == len(b.meshes)
    for ma, mb in zip(a.meshes, b.meshes, strict=False):
        np.testing.assert_array_equal(ma.vertices, mb.vertices)
    assert a.prims != c.prims


def _ray(model, data, origin, direction, group):
    geomgroup = np.zeros(6, dtype=np.uint8)
    geomgroup[list(group)] = 1
    gid = np.zeros(1, dtype=np.int32)
    d = mujoco.mj_ray(
        model,
        data,
        np.asarray(origin, float),
        np.asarray(direction, float),
        geomgroup,
        1,
        -1,
        gid,
    )
    return d, int(gid[0])


def test_bridge_deck_top_equals_lane_height(handmade):
    rm, _, _, _, model = handmade
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    lane = next(ln for ln in rm.lanes if ln.kind == "bridge")
    for s in np.linspace(5.0, lane.length - 5.0, 9):
        p = lane.position_at(s)
        d, gid = _ray(model, data, [p[0], p[1], 30.0], [0, 0, -1], (0, 3))
        assert int(model.geom_user[gid, 0]) in (int(C.BRIDGE), int(C.TERRAIN))
        assert 30.0 - d == pytest.approx(p[2], abs=0.01)
    # the high deck carries the ground bit (wheels drive on it)
    p = lane.position_at(lane.length / 2)
    _, gid = _ray(model, data, [p[0], p[1], 30.0], [0, 0, -1], (3,))
    assert model.geom_contype[gid] & S.GROUND_BIT
    assert int(model.geom_user[gid, 0]) == int(C.BRIDGE)


def test_lidar_ray_hits_building_face_at_expected_range(handmade):
    _, sc, _, _, model = handmade
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    b = next(p for p in sc.prims if p.cls == C.BUILDING)
    yaw = 2 * math.atan2(b.quat[3], b.quat[0])
    n = np.array([-math.sin(yaw), math.cos(yaw)])  # the box's local +y (front/back)
    c = np.array(b.pos[:2])
    origin = c + n * (b.size[1] + 5.0)
    d, gid = _ray(model, data, [*origin, 1.0], [*(-n), 0.0], (0, 3))
    assert d == pytest.approx(5.0, abs=0.02)
    assert int(model.geom_user[gid, 0]) == int(C.BUILDING)


def test_buildings_stay_off_roads_and_sidewalks(handmade):
    import cv2

    rm, sc, _, _, _ = handmade
    polys = [
        np.asarray(s.polygon)[:, :2].astype(np.float32)
        for s in rm.surfaces
        if s.cls in (C.ROAD, C.SIDEWALK)
    ]
    blds = [p for p in sc.prims if p.cls == C.BUILDING]
    assert len(blds) >= 8
    u = np.linspace(-1, 1, 7)
    for b in blds:
        yaw = 2 * math.atan2(b.quat[3], b.quat[0])
        ax = np.array([math.cos(yaw), math.sin(yaw)]) * b.size[0]
        ay = np.array([-math.sin(yaw), math.cos(yaw)]) * b.size[1]
        pts = np.array(b.pos[:2]) + u[:, None, None] * ax + u[None, :, None] * ay
        for q in pts.reshape(-1, 2):
            for poly in polys:
                inside = cv2.pointPolygonTest(poly, (float(q[0]), float(q[1])), True)
                assert inside < -0.1, (b, q)


def test_markings_float_3cm_above_lanes(handmade):
    rm, sc, _, _, _ = handmade
    marks = [m for m in sc.meshes if m.cls == C.ROAD_LINE]
    assert marks
    ground = [m.vertices[:, 2] for m in marks]
    z = np.concatenate(ground)
    # ground-level marks at 0.03 m, deck marks at the deck height + 0.03 m
    assert np.isclose(z, 0.03, atol=1e-6).mean() > 0.5
    road = [m for m in sc.meshes if m.cls == C.ROAD]
    zr = np.concatenate([m.vertices[:, 2] for m in road])
    assert zr.min() == pytest.approx(0.02, abs=1e-6)
    assert zr.max() == pytest.approx(6.02, abs=1e-6)


def test_traffic_light_lamps_at_the_head(handmade):
    rm, _, _, _, model = handmade
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    for tl in rm.traffic_lights:
        red, yellow, green = (data.geom_xpos[model.geom(n).id] for n in tl.lamps)
        assert red[2] - yellow[2] == pytest.approx(0.32, abs=1e-6)
        assert yellow[2] - green[2] == pytest.approx(0.32, abs=1e-6)
        assert np.linalg.norm(yellow[:2] - np.array(tl.position[:2])) == pytest.approx(
            0.14, abs=1e-6
        )


# ------------------------------------------------------------------- catalog and CLI
def test_catalog_builds_caches_and_rebuilds_stale(tmp_path, monkeypatch):
    if not _generated("Tiny"):
        pytest.skip("Tiny is not generated yet")
    monkeypatch.setenv(catalog.ENV_DIR, str(tmp_path))
    xml = catalog.ensure_built("tiny")
    assert xml == tmp_path / "tiny" / "tiny.xml" and xml.is_file()
    mtime = xml.stat().st_mtime_ns
    assert catalog.ensure_built("Tiny") == xml
    assert xml.stat().st_mtime_ns == mtime  # cached, not rebuilt
    man = xml.parent / "MANIFEST.json"
    man.write_text(man.read_text().replace(catalog.version(), "old"))
    assert not catalog.is_current(xml.parent, 0)
    catalog.ensure_built("Tiny")
    assert catalog.is_current(xml.parent, 0)
    rm = catalog.load_roadmap("Tiny")
    assert rm.town == "Tiny" and len(rm.lanes) > 0
    assert not [p for p in tmp_path.iterdir() if ".tmp-" in p.name or ".old-" in p.name]
    with pytest.raises(WorldNotFoundError, match="Tiny"):
        catalog.ensure_built("Town99")


def test_cli_build_check_and_errors(tmp_path, monkeypatch, capsys):
    if not _generated("Tiny"):
        pytest.skip("Tiny is not generated yet")
    from worlds.__main__ import main

    monkeypatch.setenv(catalog.ENV_DIR, str(tmp_path / "cache"))
    assert main(["build", "Tiny", "--out", str(tmp_path / "out")]) == 0
    out = capsys.readouterr().out
    assert "Tiny" in out and "geoms=" in out and "triangles=" in out
    assert (tmp_path / "out" / "tiny" / "tiny.xml").is_file()
    assert main(["check", "Tiny"]) == 0
    assert "ok" in capsys.readouterr().out
    assert main(["build", "Nowhere"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error:") and err.count("\n") == 1


# ------------------------------------------------------------------- rendering
def _renderer(model):
    try:
        return mujoco.Renderer(model, 300, 400)
    except Exception as exc:  # no GL context on this machine
        pytest.skip(f"no GL context: {exc}")


def _look_down(renderer, data, xy, height=30.0):
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = [xy[0], xy[1], 0.0]
    cam.distance, cam.elevation, cam.azimuth = height, -90.0, 90.0
    opt = mujoco.MjvOption()
    opt.geomgroup[:] = S.RENDER_GEOMGROUP
    renderer.update_scene(data, cam, opt)
    return renderer.render()


@pytest.mark.render
def test_tiny_render_shows_road_under_a_camera_above_the_road(town_builds):
    _, _, xml, _ = town_builds("Tiny")
    model = mujoco.MjModel.from_xml_path(str(xml))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rm = RoadMap.load(xml.with_name("tiny.roadmap.json"))
    r = _renderer(model)
    try:
        r.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
        sp = rm.spawn_points[0]
        img = _look_down(r, data, (sp.x, sp.y)).astype(int)
        patch = img[140:160, 190:210].reshape(-1, 3)
        grey = patch.max(1) - patch.min(1) < 20
        dark = patch.mean(1) < 110
        assert (grey & dark).mean() > 0.9  # asphalt under the camera
        # far outside the roads: grass (green dominant), not asphalt
        bx = rm.bounds
        img = _look_down(r, data, (bx[0] - 30.0, bx[1] - 30.0)).astype(int)
        c = img[140:160, 190:210].reshape(-1, 3).mean(0)
        assert c[1] > c[0] + 10 and c[1] > c[2] + 10
    finally:
        r.close()


# ------------------------------------------------------------------- perimeter blocks
def _ring_raster(inner: float = 40.0, walk: float = 3.0, road: float = 7.0):
    """A raster of one square block (half size ``inner``) ringed by sidewalk + road."""
    from worlds.dressing import raster as R

    def layer(h: float) -> np.ndarray:
        r = R.Raster((-100.0, -100.0, 100.0, 100.0), 0.5)
        r.fill(np.array([[-h, -h], [h, -h], [h, h], [-h, h]], float), 1)
        return r.grid > 0

    ras = R.Raster((-100.0, -100.0, 100.0, 100.0), 0.5)
    ras.grid[layer(inner + walk + road)] = R.ROAD
    ras.grid[layer(inner + walk)] = R.SIDEWALK
    ras.grid[layer(inner)] = 0
    return ras


def test_find_blocks_outlines_the_enclosed_block():
    from worlds.dressing import blocks as B

    ras = _ring_raster()
    blocks = B.find_blocks(ras)
    assert len(blocks) == 1
    b = blocks[0]
    assert b.area == pytest.approx(80.0 * 80.0, rel=0.03)
    assert b.inradius == pytest.approx(40.0, abs=1.0)
    xy = b.polygon
    assert B._signed_area(xy) > 0  # counter-clockwise
    assert np.abs(xy).max() == pytest.approx(40.0, abs=0.6)


def test_block_rows_line_the_perimeter_without_touching_the_sidewalk():
    from worlds.dressing import blocks as B
    from worlds.dressing import raster as R

    ras = _ring_raster()
    blocks = B.find_blocks(ras)
    walk = ras.grid.copy()
    style = TownStyle(
        frontage=1.0, setback=0.5, building_depth=(12.0, 16.0), windows=True
    )
    prims, meshes = B.block_rows(
        blocks, ras, style, np.random.default_rng(0), np.zeros(2), 200.0
    )
    vis = [p for p in prims if p.cls == C.BUILDING and p.visual and not p.collide]
    col = [p for p in prims if p.collide]
    assert len(vis) >= 12
    assert 4 <= len(col) <= 8  # one box per contiguous run: about one per edge
    assert all(not p.visual for p in col)
    # street frontage: the fronts cover >= 75 % of the 4 x 80 m outline (each
    # corner building's side covers the rest)
    assert sum(2 * p.size[0] for p in vis if p.size[2] < 40) >= 0.75 * 320.0
    probe = R.Raster((-100.0, -100.0, 100.0, 100.0), 0.5)
    probe.grid = walk
    for p in vis:
        yaw = 2 * math.atan2(p.quat[3], p.quat[0])
        fp = dressing.g.rect(p.pos, yaw, (p.size[0] - 0.3, p.size[1] - 0.1))
        assert not probe.hits(fp, R.ROAD | R.SIDEWALK), p
    # windows: quads facing outwards, 4 cm proud of a facade
    (win,) = meshes
    v, f = win.vertices, win.faces
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    assert np.allclose(n[:, 2], 0.0, atol=1e-9)
    assert len(f) % 2 == 0 and len(f) > 100


def test_triangulate_concave_polygon_keeps_its_area():
    from worlds.dressing import blocks as B

    ell = np.array([[0, 0], [30, 0], [30, 10], [10, 10], [10, 30], [0, 30]], float)
    t = B.triangulate(ell)
    assert t.shape == (4, 3)
    a = ell[t]
    d1, d2 = a[:, 1] - a[:, 0], a[:, 2] - a[:, 0]
    area = 0.5 * (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
    assert np.all(area > 0)
    assert area.sum() == pytest.approx(500.0)


def test_gable_roof_ridge_and_triangles():
    from worlds.dressing.rural import gable_roofs
    from worlds.scenery import Prim
    from worlds.semantics import SemanticClass as SC

    house = Prim("box", (5.0, 2.0, 3.0), (6.0, 4.0, 3.0), int(SC.BUILDING))
    tall = Prim("box", (50.0, 2.0, 10.0), (6.0, 4.0, 10.0), int(SC.BUILDING))
    (roof,) = gable_roofs([house, tall], max_height=9.0)
    assert roof.faces.shape == (6, 3)
    assert roof.vertices[:, 2].max() == pytest.approx(6.0 + 0.7 * 4.0)
    assert roof.vertices[:, 2].min() == pytest.approx(6.0)


@pytest.mark.parametrize("town", ["Town10", "Town05"])
def test_city_buildings_stay_off_roads_and_sidewalks(town):
    """Every building footprint (visual and collision) misses road and sidewalk."""
    from worlds.dressing import raster as R

    rm, style = towns.generate(town)
    rm = dressing.with_lamp_names(rm)
    sc = dressing.dress(rm, style, 0)
    ras = R.Raster(dressing.scenery_bounds(rm), 0.5)
    ras.fill_many(
        [np.asarray(s.polygon)[:, :2] for s in rm.surfaces if s.cls == C.ROAD], R.ROAD
    )
    ras.fill_many(
        [np.asarray(s.polygon)[:, :2] for s in rm.surfaces if s.cls == C.SIDEWALK],
        R.SIDEWALK,
    )
    blds = [p for p in sc.prims if p.cls == C.BUILDING and p.kind == "box"]
    assert len(blds) > 200
    for b in blds:
        yaw = 2 * math.atan2(b.quat[3], b.quat[0])
        fp = dressing.g.rect(b.pos, yaw, (b.size[0] - 0.3, b.size[1] - 0.3))
        assert not ras.hits(fp, R.ROAD | R.SIDEWALK), b


def test_a_built_town_loads_standalone_in_pymjcf(tmp_path):
    xml, _ = catalog.build("Tiny", 0, tmp_path)
    root = mjcf.from_path(str(xml))
    assert 'class="/"' not in xml.read_text()
    geoms = root.find_all("geom")
    assert len(geoms) > 100
    model = mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    assert model.ngeom == len(geoms)
