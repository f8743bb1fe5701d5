"""The grid caster and its primitives against MuJoCo's own ray functions, in numbers.

Random scenes (every primitive type, random sizes and orientations, geoms around,
above and containing the sensor, tilted and bounded planes) with a rolled and
pitched sensor: every ray's nearest geom must be ``mj_ray``'s and its distance
within 1e-9 m.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from sim.sensors import GroundLabeler, primitives
from sim.sensors.lidar import Lidar, channel_elevations, ground_classes
from sim.sensors.raygrid import RayGrid, ray_eligible
from sim.sensors.specs import SensorSpec
from worlds.roadmap import Surface
from worlds.semantics import LIDAR_GEOMGROUP
from worlds.semantics import SemanticClass as C

G = mujoco.mjtGeom
TYPES = {
    "box": (G.mjGEOM_BOX, primitives.box),
    "sphere": (G.mjGEOM_SPHERE, primitives.sphere),
    "capsule": (G.mjGEOM_CAPSULE, primitives.capsule),
    "cylinder": (G.mjGEOM_CYLINDER, primitives.cylinder),
    "ellipsoid": (G.mjGEOM_ELLIPSOID, primitives.ellipsoid),
    "plane": (G.mjGEOM_PLANE, primitives.plane),
}
GROUP = np.array(LIDAR_GEOMGROUP, dtype=np.uint8)


def _rotation(rng: np.random.Generator) -> np.ndarray:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, q)
    return mat.reshape(3, 3)


@pytest.mark.parametrize("name", sorted(TYPES))
def test_primitives_match_mju_ray_geom(name):
    gtype, fn = TYPES[name]
    rng = np.random.default_rng(7)
    n_hit = n = 0
    for _ in range(20):
        size = rng.uniform(0.2, 3.0, 3)
        if name == "plane":
            size[rng.integers(0, 3)] = 0.0 if rng.random() < 0.3 else size[0]
        pos, mat = rng.uniform(-2, 2, 3), _rotation(rng)
        # Origins around the geom, a fifth of them near its centre (inside).
        pnt = pos + rng.normal(0, 4, (100, 3))
        pnt[:20] = pos + rng.normal(0, 0.1, (20, 3))
        vec = rng.normal(size=(100, 3))
        vec /= np.linalg.norm(vec, axis=1, keepdims=True)
        vec[:10] = pos - pnt[:10] + rng.normal(0, 0.5, (10, 3))  # aimed at it
        vec[:10] /= np.linalg.norm(vec[:10], axis=1, keepdims=True)
        ref = np.array([mujoco.mju_rayGeom(pos, mat.ravel(), size, p, v, int(gtype))
                        for p, v in zip(pnt, vec, strict=True)])  # fmt: skip
        lp = (pnt - pos) @ mat  # rows: mat^T (pnt - pos)
        lv = vec @ mat
        cols = lambda a: tuple(np.ascontiguousarray(a[:, i]) for i in range(3))  # noqa: E731
        dist, ok = fn(cols(lp), cols(lv), cols(np.tile(size, (100, 1))))
        assert np.array_equal(ok, ref >= 0)
        assert np.abs(dist[ok] - ref[ok]).max(initial=0.0) < 1e-9
        n_hit += int(ok.sum())
        n += len(ok)
    assert 0.05 * n < n_hit < 0.95 * n  # both hits and misses were tested


def _scene(seed: int, inside: bool = False) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Ground, a tilted bounded plane and ~150 random geoms around the origin.

    ``inside``: the sensor sits inside a thin rotated box (rays see its inner
    faces through... nothing else: every ray exits through it).
    """
    rng = np.random.default_rng(seed)
    kinds = ["box", "sphere", "capsule", "cylinder", "ellipsoid"]
    parts = [
        '<geom type="plane" size="60 60 1" pos="0 0 -2.5" user="14"/>',
        '<geom type="plane" size="4 3 1" pos="6 -5 -1" euler="20 -30 0" user="7"/>',
        # the sensor inside a box (or not); one over it; a long wall past its
        # vertical axis; a pole next to it
        f'<geom type="box" size="0.5 0.4 0.3" pos="0.1 0 0" euler="10 20 30" '
        f'user="1" group="{3 if inside else 1}"/>',
        '<geom type="box" size="6 6 0.2" pos="0 0 4" euler="5 0 0" user="1"/>',
        '<geom type="box" size="30 0.3 3" pos="0 3 0" euler="0 0 40" user="1"/>',
        '<geom type="cylinder" size="0.1 4" pos="0.5 0.4 0" user="5"/>',
        '<geom type="box" size="1 1 1" pos="0 0 -5" group="1" user="1"/>',  # unseen
        '<geom type="box" size="1 1 1" pos="3 0 0" rgba="1 1 1 0" user="1"/>',
    ]
    for i in range(150):
        kind = kinds[i % len(kinds)]
        r = rng.uniform(1.5, 40.0)
        az, el = rng.uniform(-np.pi, np.pi), rng.uniform(-0.6, 0.6)
        pos = r * np.array(
            [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)]
        )
        size = rng.uniform(0.05, 2.5, 3)
        if i % 7 == 0:
            size[rng.integers(0, 3)] *= 8.0  # long and thin
        euler = rng.uniform(-180, 180, 3)
        cls = int(rng.integers(1, 22))
        parts.append(
            f'<body pos="{pos[0]} {pos[1]} {pos[2]}" euler="{euler[0]} {euler[1]} '
            f'{euler[2]}"><geom type="{kind}" size="{size[0]} {size[1]} {size[2]}" '
            f'group="{3 if i % 2 else 0}" user="{cls}"/></body>'
        )
    xml = (
        '<mujoco><size nuser_geom="1"/><worldbody>' + "".join(parts)
        + '<body name="car"><freejoint/><geom type="box" size="2 1 0.5" pos="0 0 -1.4" '
        'user="10"/><site name="lidar"/></body></worldbody></mujoco>'
    )  # fmt: skip
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.qpos[3:7] = [0.98, 0.08, -0.12, 0.1]  # rolled, pitched, yawed
    data.qpos[3:7] /= np.linalg.norm(data.qpos[3:7])
    mujoco.mj_forward(model, data)
    return model, data


def _mj_ray(model, data, pnt, world, exclude):
    gid = np.zeros(1, dtype=np.int32)
    out_g, out_d = np.full(len(world), -1), np.full(len(world), -1.0)
    for i, v in enumerate(world):
        d = mujoco.mj_ray(model, data, pnt, v, GROUP, 1, exclude, gid, None)
        if 0 <= d:
            out_g[i], out_d[i] = gid[0], d
    return out_g, out_d


@pytest.mark.parametrize(
    "seed, channels, upper, lower, points, inside, n_geoms",
    [
        (0, 32, 15.0, -40.0, 360, False, 15),
        (1, 9, 90.0, -90.0, 200, False, 8),
        (4, 1, 0.0, 0.0, 720, False, 4),
        (3, 16, 30.0, -30.0, 90, True, 2),
    ],
)
def test_grid_matches_mj_ray_on_random_scenes(
    seed, channels, upper, lower, points, inside, n_geoms
):
    model, data = _scene(seed, inside)
    spec = SensorSpec(type="sensor.lidar.ray_cast", id="l", channels=channels,
                      upper_fov=upper, lower_fov=lower, points_per_channel=points,
                      range=30.0)  # fmt: skip
    site, car = model.site("lidar").id, model.body("car").id
    cls = model.geom_user[:, 0].astype(np.int32)
    lidar = Lidar(model, data, spec, site, cls, car, method="grid")
    gid, dist = (a.copy() for a in lidar.cast())
    assert lidar.last_method == "grid" and lidar.last_pairs < 0.6 * 155 * lidar.grid.n
    rot = data.site_xmat[site].reshape(3, 3)
    world = lidar.dirs @ rot.T
    ref_g, ref_d = _mj_ray(model, data, data.site_xpos[site], world, car)
    ref_g[ref_d > spec.range] = -1
    assert np.array_equal(gid, ref_g)
    hit = gid >= 0
    assert np.abs(dist[hit] - ref_d[hit]).max() < 1e-9
    assert hit.mean() > 0.5 and len(np.unique(gid[hit])) >= n_geoms
    if inside:  # most rays leave through the box around the sensor
        assert (gid == 2).mean() > 0.5 and dist.max() < 0.8
    multi_g, _ = (a.copy() for a in lidar.cast(method="multiray"))
    assert np.array_equal(multi_g, ref_g)


def test_ray_eligible_follows_groups_alpha_and_exclusion():
    model, _ = _scene(0)
    car = model.body("car").id
    ok = ray_eligible(model, GROUP, car)
    assert not ok[model.body_geomadr[car]]  # the car's own box
    assert not ok[2] and not ok[6] and not ok[7]  # group 1 (twice), alpha 0
    assert ok[[0, 1, 3, 4, 5]].all()
    model.geom_rgba[3, 3] = 0.0
    assert not ray_eligible(model, GROUP, car)[3]


def test_grid_falls_back_to_multiray_for_meshes():
    xml = """<mujoco><asset><mesh name="t" vertex="0 0 0 1 0 0 0 1 0 0 0 1"/></asset>
    <worldbody><geom type="plane" size="20 20 1"/>
    <geom type="mesh" mesh="t" pos="5 0 0"/>
    <body name="car" pos="0 0 1"><freejoint/><site name="lidar"/>
    <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/></body>
    </worldbody></mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    spec = SensorSpec(type="sensor.lidar.ray_cast", id="l", channels=8,
                      points_per_channel=90)  # fmt: skip
    lidar = Lidar(model, data, spec, 0, np.zeros(model.ngeom, np.int32), 1)
    pts = lidar.sweep()
    assert lidar.last_method == "multiray" and len(pts) > 100
    with pytest.raises(ValueError, match="mjGEOM_MESH"):
        RayGrid(channel_elevations(spec), 90).cast(
            model, data, data.site_xpos[0], np.eye(3),
            ray_eligible(model, GROUP, 1), 100.0,
        )  # fmt: skip
    with pytest.raises(ValueError, match="method"):
        Lidar(model, data, spec, 0, np.zeros(model.ngeom, np.int32), method="bvh")


def test_ground_classes_equal_the_labelers():
    poly = np.array([[-5, -2, 0], [5, -2, 0], [5, 2, 0], [-5, 2, 0]], dtype=float)
    lab = GroundLabeler([Surface(C.ROAD, poly, "ribbon")], resolution=0.25)
    rng = np.random.default_rng(0)
    xy = rng.uniform(-9, 9, (5000, 2))
    xy[:50] = np.round(xy[:50] * 4) / 4  # on cell borders
    got = ground_classes(lab, xy[:, 0].copy(), xy[:, 1].copy())
    assert np.array_equal(got, lab.classify(xy))
    assert set(got.tolist()) == {C.ROAD, C.TERRAIN}
