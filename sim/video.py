"""Record videos: the ego view in traffic, and a junction from above over a cycle.

Usage::

    python -m sim.video --town Town05 --out out/video            # both videos
    python -m sim.video --town Town05 --junction 12 --seconds 40

Writes ``<town>_ego.mp4`` (front RGB | segmentation, 20 fps) and
``<town>_junction<J>.mp4`` (a top-down view of junction J covering one full signal
cycle, 10 fps), with the traffic of the town's default density.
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
from sim.lane_follower import LaneFollower  # noqa: E402
from worlds.semantics import RENDER_GEOMGROUP, colorize  # noqa: E402

log = logging.getLogger(__name__)


def cycle_length(world, junction_id: int) -> float:
    """Duration of one full signal cycle of a junction [s]."""
    timing = world.traffic.signals.timing
    n = len(
        {
            tl.approach
            for tl in world.road_map.traffic_lights
            if tl.junction_id == junction_id
        }
    )
    return (
        n * (timing.green + timing.yellow + timing.all_red)
        + timing.walk
        + timing.all_red
    )


def busiest_signalised_junction(world) -> int:
    """The signalised junction with the most approaches (lowest id on ties)."""
    counts: dict[int, set[int]] = {}
    for tl in world.road_map.traffic_lights:
        counts.setdefault(tl.junction_id, set()).add(tl.approach)
    if not counts:
        raise ValueError(f"{world.town} has no signalised junction")
    return max(sorted(counts), key=lambda j: len(counts[j]))


class TopDown:
    """A fixed camera looking straight down at a point."""

    def __init__(self, world, center, span: float, size: int = 480) -> None:
        model = world.model
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, size)
        model.vis.global_.offheight = max(model.vis.global_.offheight, size)
        self.renderer = mujoco.Renderer(model, size, size)
        self.renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
        self.cam = mujoco.MjvCamera()
        self.cam.lookat[:] = (center[0], center[1], 0.0)
        self.cam.distance = span / (2 * np.tan(np.radians(model.vis.global_.fovy / 2)))
        self.cam.elevation = -90.0
        self.cam.azimuth = 90.0
        self.opt = mujoco.MjvOption()
        self.opt.geomgroup[:] = RENDER_GEOMGROUP
        self.data = world.data

    def frame(self) -> np.ndarray:
        """``(size, size, 3)`` uint8 RGB."""
        self.renderer.update_scene(self.data, self.cam, scene_option=self.opt)
        return self.renderer.render()

    def project(self, points: np.ndarray) -> np.ndarray:
        """World points ``(K, 3)`` to pixel (col, row) ``(K, 2)`` of the last frame."""
        cam = self.renderer.scene.camera[0]
        pos, fwd, up = np.array(cam.pos), np.array(cam.forward), np.array(cam.up)
        right = np.cross(fwd, up)
        rel = np.asarray(points, dtype=np.float64) - pos
        z = rel @ fwd
        half_h = 0.5 * (cam.frustum_top - cam.frustum_bottom)
        size = self.renderer.height
        u = (rel @ right) / z * cam.frustum_near / half_h  # [-1, 1]
        v = ((rel @ up) / z * cam.frustum_near - cam.frustum_center) / half_h
        return np.stack([(u + 1) * 0.5 * size, (1 - v) * 0.5 * size], axis=1)

    def close(self) -> None:
        """Release the GL context."""
        self.renderer.close()


_LIGHT_BGR = {0: (0, 0, 255), 1: (0, 200, 255), 2: (0, 255, 0)}


def _draw_lights(img: np.ndarray, top: TopDown, world, junction: int) -> None:
    """Mark each stop line of the junction with its light's colour (BGR image)."""
    sig = world.actors().signals
    rm, states = world.road_map, sig.state
    for tl in rm.traffic_lights:
        if tl.junction_id != junction:
            continue
        for sl in tl.stop_lines:
            line = rm.stop_lines[sl]
            ends = np.array([[*line.start, 0.2], [*line.end, 0.2]])
            (c0, r0), (c1, r1) = top.project(ends).astype(int)
            cv2.line(img, (c0, r0), (c1, r1), _LIGHT_BGR[int(states[tl.id])], 4)
    walk = bool(sig.walk_open[junction])
    cv2.putText(
        img,
        f"t={world.time:5.1f}s  walk={'on' if walk else 'off'}",
        (8, 20),
        cv2.FONT_HERSHEY_SIMPLEX,
        0.5,
        (255, 255, 255),
        1,
    )


def _writer(path: Path, fps: int, w: int, h: int) -> cv2.VideoWriter:
    out = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h))
    if not out.isOpened():
        raise RuntimeError(f"could not open a video writer for {path}")
    return out


def record(
    town: str, out: Path, junction: int | None, seconds: float | None, seed: int = 0
) -> tuple[Path, Path]:
    """Record both videos; return their paths."""
    from sim.traffic import TrafficConfig
    from sim.world import World

    out.mkdir(parents=True, exist_ok=True)
    specs = [s for s in suites.paper_cameras() if s.id in ("rgb", "seg")]
    with World(town, sensors=specs, traffic=TrafficConfig()) as world:
        j = busiest_signalised_junction(world) if junction is None else junction
        jc = world.road_map.junctions[j].center
        # Spawn the ego on the lane nearest the junction, heading towards it.
        best = min(
            range(len(world.road_map.spawn_points)),
            key=lambda i: np.hypot(
                world.road_map.spawn_points[i].x - jc[0],
                world.road_map.spawn_points[i].y - jc[1],
            ),
        )
        obs = world.reset(seed=seed, spawn=best)
        duration = seconds if seconds is not None else cycle_length(world, j)
        steps = int(round(duration / world.config.control_dt))
        driver = LaneFollower(world.road_map, np.random.default_rng(seed), speed=6.0)
        top = TopDown(world, jc, span=70.0)
        ego_path = out / f"{world.town.lower()}_ego.mp4"
        top_path = out / f"{world.town.lower()}_junction{j}.mp4"
        ego_w = _writer(ego_path, 20, 800, 300)
        top_w = _writer(top_path, 10, 480, 480)
        try:
            for k in range(steps):
                obs = world.step(driver(obs.ego))
                s = obs.sensors
                ego_w.write(np.hstack([s["rgb"], colorize(s["seg"])])[..., ::-1])
                if k % 2 == 0:
                    img = np.ascontiguousarray(top.frame()[..., ::-1])
                    _draw_lights(img, top, world, j)
                    top_w.write(img)
        finally:
            ego_w.release()
            top_w.release()
            top.close()
    return ego_path, top_path


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    p = argparse.ArgumentParser(
        prog="python -m sim.video", description=__doc__.split("\n")[0]
    )
    p.add_argument("--town", default="Town05")
    p.add_argument(
        "--junction",
        type=int,
        default=None,
        help="junction id (default: busiest signalised)",
    )
    p.add_argument(
        "--seconds", type=float, default=None, help="default: one signal cycle"
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, default=Path("out/video"))
    args = p.parse_args(argv)
    gl.exit_if_no_egl("video")
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    try:
        paths = record(args.town, args.out, args.junction, args.seconds, args.seed)
    except (ValueError, RuntimeError) as exc:
        print(f"video: {exc}", file=sys.stderr)
        return 2
    for path in paths:
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
