"""Sensor timings on a synthetic block town: cameras (RGB / depth / seg) and LiDAR.

Usage::

    MUJOCO_GL=egl python -m sim.sensors.bench [--reps 30]

Prints the median milliseconds per frame / sweep. The scene: a ground plane, 200
box buildings (a group-1 visual box and a group-3 collision twin each), 40 poles and
30 "pedestrian" capsules (group 0), and the ego with the paper's sensors.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import mujoco
import numpy as np
from dm_control import mjcf

from sim.sensors import SensorSpec, SensorSuite, mount_sensors
from sim.sensors.lidar import Lidar
from worlds.semantics import SemanticClass as C


def town(specs, seed: int = 0):
    """Compile the synthetic town with the ego carrying ``specs``."""
    rng = np.random.default_rng(seed)
    arena = mjcf.RootElement(model="town")
    arena.size.nuser_geom = 1
    arena.statistic.extent = 100
    arena.statistic.center = [0, 0, 0]
    q = arena.visual.quality
    q.offsamples, q.numslices, q.numstacks = 0, 8, 3
    arena.visual.map.znear, arena.visual.map.zfar = 0.001, 3
    arena.asset.add("texture", type="skybox", builtin="gradient", rgb1=[0.4, 0.6, 0.8],
                    rgb2=[0, 0, 0], width=32, height=32)  # fmt: skip
    wb = arena.worldbody
    wb.add("light", pos=[0, 0, 100], dir=[0, 0, -1], directional=True)
    wb.add("geom", type="plane", size=[250, 250, 50], user=[C.ROAD])
    for _ in range(200):
        x, y = rng.uniform(-240, 240, 2)
        if abs(y) < 8:
            y += 16 * np.sign(y or 1)
        sx, sy, sz = rng.uniform(4, 10), rng.uniform(4, 10), rng.uniform(4, 30)
        for grp in (1, 3):
            wb.add("geom", type="box", size=[sx, sy, sz / 2], pos=[x, y, sz / 2],
                   group=grp, contype=0, conaffinity=0, user=[C.BUILDING],
                   rgba=[*rng.uniform(0.3, 0.9, 3), 1])  # fmt: skip
    for i in range(40):
        wb.add("geom", type="cylinder", size=[0.1, 4], pos=[8 * i - 160, 7, 4],
               group=0, contype=0, conaffinity=0, user=[C.POLE])  # fmt: skip
    for i in range(30):
        wb.add("geom", type="capsule", size=[0.25, 0.6], pos=[6 * i - 90, 5, 0.85],
               group=0, contype=0, conaffinity=0, user=[C.PEDESTRIAN])  # fmt: skip
    car = mjcf.RootElement(model="ego")
    car.size.nuser_geom = 1
    chassis = car.worldbody.add("body", name="chassis")
    chassis.add("geom", type="box", size=[2.2, 0.9, 0.7], pos=[0, 0, 1], group=3,
                user=[C.VEHICLE], contype=0, conaffinity=0)  # fmt: skip
    mount_sensors(chassis, specs)
    arena.attach(car).add("freejoint")
    model = mujoco.MjModel.from_xml_string(arena.to_xml_string(), arena.get_assets())
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data, model.body("ego/chassis").id


def _median_ms(fn, reps: int, warm: int = 3) -> float:
    for _ in range(warm):
        fn()
    ts = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(ts)


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--reps", type=int, default=30)
    p.add_argument("--width", type=int, default=400)
    p.add_argument("--height", type=int, default=300)
    args = p.parse_args(argv)
    os.environ.setdefault("MUJOCO_GL", "egl")
    size = dict(width=args.width, height=args.height)
    lidar = SensorSpec(type="sensor.lidar.ray_cast", id="lidar")  # 64 x 938
    specs = [
        SensorSpec(type="sensor.camera.rgb", id="rgb", **size),
        SensorSpec(type="sensor.camera.depth", id="depth", **size),
        SensorSpec(type="sensor.camera.semantic_segmentation", id="seg", **size),
        lidar,
    ]
    model, data, chassis = town(specs)
    print(f"scene: {model.ngeom} geoms; camera {args.width}x{args.height}")
    for label, keep in [
        ("RGB", {"rgb"}),
        ("RGB + depth (one pass)", {"rgb", "depth"}),
        ("seg only", {"seg"}),
        ("RGB + depth + seg", {"rgb", "depth", "seg"}),
    ]:
        sub = [s for s in specs if s.id in keep]
        with SensorSuite(model, data, sub, prefix="ego/") as suite:
            ms = _median_ms(lambda s=suite: s.read(0.0), args.reps)
            cam = suite._cameras[0][0]
            print(
                f"{label:28s} {ms:7.1f} ms   ({cam.renderer.scene.ngeom} scene geoms)"
            )
    with SensorSuite(model, data, specs[:3], prefix="ego/", cull_distance=0.0) as suite:
        ms = _median_ms(lambda s=suite: s.read(0.0), args.reps)
        n = suite._cameras[0][0].renderer.scene.ngeom
        print(f"{'RGB + depth + seg, no culling':28s} {ms:7.1f} ms   ({n} scene geoms)")
    with SensorSuite(model, data, specs[2:3], prefix="ego/") as suite:
        cam = suite._cameras[0][0]
        cam.render(seg=True)
        view_ms = _median_ms(cam._class_lut, args.reps)
        saved, cam._view = cam._view, None
        cam._view_checked = True
        loop_ms = _median_ms(cam._class_lut, args.reps)
        cam._view = saved
        print(f"seg LUT: numpy view {view_ms:.3f} ms, Python loop {loop_ms:.3f} ms")
    sid = model.site("ego/site_lidar").id
    cls = model.geom_user[:, 0].astype(np.int32)
    n = lidar.channels * lidar.points_per_channel
    for threads in (1, 2):
        lid = Lidar(model, data, lidar, sid, cls, chassis, threads=threads)
        ms = _median_ms(lid.sweep, max(5, args.reps // 3))
        hits = len(lid.sweep())
        lid.close()
        print(f"LiDAR {lidar.channels}x{lidar.points_per_channel} = {n} rays, "
              f"{threads} thread(s): {ms:7.1f} ms ({hits} hits)")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
