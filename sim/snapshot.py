"""Write a picture of what the ego sees: RGB, depth, segmentation and LiDAR BEV.

Usage::

    python -m sim.snapshot --town Town05 --spawn 7 --out out/snapshots
    python -m sim.snapshot --town Town03 --overview

Writes ``<out>/<town>_spawn<N>.png`` (a 2x2 sheet: RGB, segmentation in CARLA's
palette, depth, LiDAR bird's-eye view), the four pictures on their own, and with
``--overview`` a top-down picture of the whole town.
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from worlds import gl

gl.default_egl()  # an entry point: mujoco reads MUJOCO_GL when imported

import cv2  # noqa: E402
import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from sim import suites  # noqa: E402
from sim.types import Control  # noqa: E402
from worlds.semantics import colorize  # noqa: E402

log = logging.getLogger(__name__)


def depth_image(depth: np.ndarray, far: float = 100.0) -> np.ndarray:
    """Planar depth [m] ``(H, W)`` to a colour picture ``(H, W, 3)`` uint8 RGB."""
    d = np.clip(np.log1p(np.minimum(depth, far)) / np.log1p(far), 0.0, 1.0)
    grey = (255 * (1.0 - d)).astype(np.uint8)
    return cv2.applyColorMap(grey, cv2.COLORMAP_INFERNO)[..., ::-1]


def lidar_bev(points: np.ndarray, size: int = 300, extent: float = 64.0) -> np.ndarray:
    """LiDAR points ``(N, 4)`` (x fwd, y left, z, class) to a BEV picture.

    The ego is at the centre, forward is up; ``extent`` metres across.
    """
    img = np.full((size, size, 3), 20, np.uint8)
    if len(points):
        px = size / extent
        col = (size / 2 - points[:, 1] * px).astype(int)
        row = (size / 2 - points[:, 0] * px).astype(int)
        ok = (col >= 0) & (col < size) & (row >= 0) & (row < size)
        img[row[ok], col[ok]] = colorize(points[ok, 3].astype(int))
    c = size // 2
    cv2.rectangle(img, (c - 4, c - 10), (c + 4, c + 10), (255, 255, 255), 1)
    return img


def _label(img: np.ndarray, text: str) -> np.ndarray:
    out = img.copy()
    cv2.putText(out, text, (6, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1)
    return out


def overview(world, size: int = 800) -> np.ndarray:
    """A top-down picture of the whole town (RGB ``(size, size, 3)`` uint8)."""
    xmin, ymin, xmax, ymax = world.road_map.bounds
    model = world.model
    model.vis.global_.offwidth = max(model.vis.global_.offwidth, size)
    model.vis.global_.offheight = max(model.vis.global_.offheight, size)
    cam = mujoco.MjvCamera()
    cam.lookat[:] = ((xmin + xmax) / 2, (ymin + ymax) / 2, 0.0)
    span = max(xmax - xmin, ymax - ymin) * 1.1
    cam.distance = span / (2 * np.tan(np.radians(model.vis.global_.fovy / 2)))
    cam.elevation = -90.0
    cam.azimuth = 90.0
    opt = mujoco.MjvOption()
    opt.geomgroup[:] = (1, 1, 1, 0, 0, 0)
    with mujoco.Renderer(model, size, size) as r:
        r.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
        r.update_scene(world.data, cam, scene_option=opt)
        return r.render()


def _behind_busiest_npc(world, gap: float = 12.0) -> None:
    """Put the ego ``gap`` m behind the NPC with the most actors ahead of it."""
    from sim.types import Pose2D

    v, p = world.traffic.vehicles, world.traffic.pedestrians
    # Follow a car (kind 0), not a truck that would fill the view.
    act = np.flatnonzero(v.active & (v.pos[:, 2] > -1.0) & (v.kind == 0))
    if not len(act):
        return
    heading = np.stack([np.cos(v.yaw[act]), np.sin(v.yaw[act])], 1)  # (K, 2)
    focus = v.pos[act, :2] + 20.0 * heading  # a point 20 m ahead of each
    near = lambda pts: np.linalg.norm(focus[:, None] - pts[None], axis=-1) < 30.0  # noqa: E731
    busy = near(v.pos[v.active, :2]).sum(1).astype(float)
    if p is not None and len(p.pos):  # pedestrians are rarer: weigh them more
        busy += 3.0 * near(p.pos[p.pos[:, 2] > -1.0, :2]).sum(1)
    i = act[int(np.argmax(busy))]
    lane = world.road_map.lanes[int(v.lane[i])]
    s = max(float(v.s[i]) - gap - 0.5 * float(v.length[i]), 0.0)
    x, y, z = lane.position_at(s)
    world.ego.set_pose(Pose2D(float(x), float(y), float(lane.heading_at(s)), float(z)))
    mujoco.mj_forward(world.model, world.data)


def _weather_arg(text: str):
    """``--weather k=v,k=v`` (CARLA's parameter names) as a ``sim.weather.Weather``."""
    from sim.weather import Weather

    pairs = [kv.split("=", 1) for kv in text.split(",") if kv.strip()]
    if any(len(kv) != 2 for kv in pairs):
        raise argparse.ArgumentTypeError(
            f"expected NAME=VALUE pairs separated by commas: got {text!r}; to fix, "
            "write e.g. cloudiness=90,precipitation=60"
        )
    try:
        return Weather.from_dict({k.strip(): v for k, v in pairs})
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def snapshot(
    town: str,
    spawn: int,
    out: Path,
    with_overview: bool = False,
    traffic: bool = True,
    weather=None,
    seconds: float = 3.0,
) -> Path:
    """Render the sheet for one spawn point; return its path.

    With ``traffic``, the town's default NPC vehicles and pedestrians run for
    ``seconds`` before the picture, so they are spread out and moving. ``weather``
    is a ``sim.weather.Weather`` or None (the town as built).
    """
    from sim.world import World

    config = None
    if traffic:
        from sim.traffic import TrafficConfig

        config = TrafficConfig()
    specs = suites.paper_cameras() + suites.lidar64()
    out.mkdir(parents=True, exist_ok=True)
    with World(town, sensors=specs, traffic=config, weather=weather) as world:
        world.reset(seed=0, spawn=spawn)
        obs = None
        for _ in range(max(1, round(seconds / world.config.control_dt))):
            obs = world.step(Control(brake=1.0))
        if traffic and world.traffic is not None and world.traffic.n_vehicles:
            _behind_busiest_npc(world)
            for _ in range(3):  # every sensor refreshes after the move (LiDAR 10 Hz)
                obs = world.step(Control(brake=1.0))
        s = obs.sensors
        rgb, seg = s["rgb"], colorize(s["seg"])
        dep = depth_image(s["depth"])
        h, w = rgb.shape[:2]
        bev = cv2.resize(lidar_bev(s["lidar"]), (h, h))
        bev = np.pad(bev, ((0, 0), (0, w - h), (0, 0)))
        stem = f"{world.town.lower()}_spawn{spawn}"
        parts = {"rgb": rgb, "seg": seg, "depth": dep, "lidar": bev}
        for name, img in parts.items():
            cv2.imwrite(str(out / f"{stem}_{name}.png"), img[..., ::-1])
        sheet = np.vstack(
            [
                np.hstack([_label(rgb, "RGB"), _label(seg, "segmentation")]),
                np.hstack([_label(dep, "depth"), _label(bev, "LiDAR BEV")]),
            ]
        )
        path = out / f"{stem}.png"
        cv2.imwrite(str(path), sheet[..., ::-1])
        if with_overview:
            top = overview(world)
            cv2.imwrite(str(out / f"{world.town.lower()}_overview.png"), top[..., ::-1])
    return path


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    p = argparse.ArgumentParser(
        prog="python -m sim.snapshot", description=__doc__.split("\n")[0]
    )
    p.add_argument("--town", default="Town05")
    p.add_argument("--spawn", type=int, default=0, help="spawn-point index")
    p.add_argument("--out", type=Path, default=Path("out/snapshots"))
    p.add_argument("--overview", action="store_true", help="also a top-down picture")
    p.add_argument("--no-traffic", action="store_true", help="an empty town")
    p.add_argument(
        "--weather",
        type=_weather_arg,
        default=None,
        help="CARLA weather parameters, e.g. cloudiness=90,precipitation=60",
    )
    p.add_argument("--seconds", type=float, default=3.0, help="traffic run-in time [s]")
    args = p.parse_args(argv)
    gl.exit_if_no_egl("snapshot")
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    try:
        path = snapshot(
            args.town,
            args.spawn,
            args.out,
            args.overview,
            traffic=not args.no_traffic,
            weather=args.weather,
            seconds=args.seconds,
        )
    except (ValueError, RuntimeError) as exc:
        print(f"snapshot: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
