"""Pictures of a route with OpenCV only: top-down maps and the ``--record`` video.

``TopDown`` rasterises a road map (lane centre lines and widths) into a BGR image
once, then draws routes, trajectories, cars and infraction markers on copies of it.
``RouteVideo`` writes ``ego RGB | segmentation | top-down`` side by side, one frame
per ``runner.REC_EVERY`` control steps, to an mp4 (``mp4v``).
"""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np

from sim import semantics

ROAD_BGR = (70, 70, 70)
BG_BGR = (235, 240, 235)
ROUTE_BGR = (220, 160, 40)
TRAJ_BGR = (40, 40, 220)
EGO_BGR = (200, 80, 30)
NPC_BGR = (40, 140, 40)
PED_BGR = (0, 140, 255)
# Infraction markers by CARLA key (BGR).
MARK_BGR = {
    "collisions_pedestrian": (0, 0, 255),
    "collisions_vehicle": (0, 0, 180),
    "collisions_layout": (0, 90, 200),
    "red_light": (0, 0, 255),
    "stop_infraction": (0, 200, 255),
    "outside_route_lanes": (200, 0, 200),
    "route_dev": (120, 0, 120),
    "route_timeout": (90, 90, 90),
    "vehicle_blocked": (30, 30, 30),
}


class TopDown:
    """A road-map raster with a world <-> pixel transform.

    Args:
        road_map: the town (``worlds.roadmap.RoadMap``).
        bounds: ``(xmin, ymin, xmax, ymax)`` to show [m]; default the map's.
        size: longest image side [px].
        margin: extra world margin around ``bounds`` [m].
    """

    def __init__(self, road_map, bounds=None, size: int = 640, margin: float = 10.0):
        x0, y0, x1, y1 = bounds if bounds is not None else road_map.bounds
        x0, y0, x1, y1 = x0 - margin, y0 - margin, x1 + margin, y1 + margin
        self.scale = size / max(x1 - x0, y1 - y0, 1.0)  # [px/m]
        self.x0, self.y1 = x0, y1
        self.w = max(int(math.ceil((x1 - x0) * self.scale)), 1)
        self.h = max(int(math.ceil((y1 - y0) * self.scale)), 1)
        img = np.full((self.h, self.w, 3), BG_BGR, dtype=np.uint8)
        for lane in road_map.lanes:
            pts = self.px(np.asarray(lane.centerline)[:, :2])
            wid = float(lane.width)
            thick = max(int(round(wid * self.scale)), 1)
            cv2.polylines(img, [pts], False, ROAD_BGR, thick, cv2.LINE_AA)
        self.base = img

    def px(self, xy: np.ndarray) -> np.ndarray:
        """World ``(N, 2)`` [m] to int32 pixel ``(N, 2)`` (x right, y down = south)."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        u = (xy[:, 0] - self.x0) * self.scale
        v = (self.y1 - xy[:, 1]) * self.scale
        return np.stack([u, v], axis=1).round().astype(np.int32)

    def polyline(self, img, xy, bgr, thick: int = 2) -> None:
        """Draw a world polyline."""
        if len(xy) > 1:
            cv2.polylines(img, [self.px(xy)], False, bgr, thick, cv2.LINE_AA)

    def box(self, img, x, y, yaw, length, width, bgr) -> None:
        """Draw an oriented box (a car) [m, rad]."""
        c, s = math.cos(yaw), math.sin(yaw)
        hl, hw = length / 2, width / 2
        corners = np.array([[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]])
        rot = corners @ np.array([[c, s], [-s, c]]) + (x, y)
        cv2.fillPoly(img, [self.px(rot)], bgr, cv2.LINE_AA)

    def mark(self, img, xy, bgr, label: str = "") -> None:
        """An infraction marker: a ringed cross, with an optional label."""
        (u, v), r = self.px(xy)[0], 7
        cv2.circle(img, (int(u), int(v)), r, bgr, 2, cv2.LINE_AA)
        cv2.line(img, (u - r, v - r), (u + r, v + r), bgr, 2, cv2.LINE_AA)
        cv2.line(img, (u - r, v + r), (u + r, v - r), bgr, 2, cv2.LINE_AA)
        if label:
            cv2.putText(
                img,
                label,
                (int(u) + 9, int(v) - 6),
                cv2.FONT_HERSHEY_SIMPLEX,
                0.4,
                bgr,
                1,
                cv2.LINE_AA,
            )


def route_bounds(points: np.ndarray, pad: float = 25.0):
    """``(xmin, ymin, xmax, ymax)`` around route points [m]."""
    p = np.asarray(points)[:, :2]
    (x0, y0), (x1, y1) = p.min(axis=0) - pad, p.max(axis=0) + pad
    return float(x0), float(y0), float(x1), float(y1)


def trajectory_image(road_map, route_points, traj, marks=(), size=640) -> np.ndarray:
    """A BGR top-down of a route, the driven trajectory and infraction markers.

    Args:
        road_map: the town.
        route_points: ``(N, 3)`` dense route [m].
        traj: ``(T, 3)`` ego positions [m].
        marks: ``[(key, (3,) pos, label), ...]`` with CARLA infraction keys.
        size: longest side [px].
    """
    pts = np.concatenate([np.asarray(route_points)[:, :2], np.asarray(traj)[:, :2]])
    td = TopDown(road_map, route_bounds(pts), size=size, margin=0.0)
    img = td.base.copy()
    td.polyline(img, np.asarray(route_points)[:, :2], ROUTE_BGR, 3)
    td.polyline(img, np.asarray(traj)[:, :2], TRAJ_BGR, 2)
    if len(traj):
        cv2.circle(img, tuple(int(v) for v in td.px(traj[0][:2])[0]), 5, EGO_BGR, -1)
    for key, pos, label in marks:
        td.mark(img, np.asarray(pos)[:2], MARK_BGR.get(key, (0, 0, 0)), label)
    return img


class RouteVideo:
    """``ego RGB | segmentation | top-down`` frames of one route into an mp4.

    Args:
        path: output ``.mp4``.
        world: the ``sim.world.World`` (its recorder cameras ``_rec_rgb``/``_rec_seg``).
        route: the dense route.
        fps: frames per second of the file.
    """

    def __init__(self, path, world, route, fps: float = 10.0) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.route = route
        self.td = TopDown(world.road_map, route_bounds(route.points, 40.0), size=240)
        self.fps = fps
        self._writer = None
        self._traj: list[np.ndarray] = []

    def add(self, obs, world) -> None:
        """Append one frame from an observation (and the world's actors)."""
        rgb = obs.sensors.get("_rec_rgb")
        seg = obs.sensors.get("_rec_seg")
        h = 240
        panels = []
        if rgb is not None:
            panels.append(cv2.cvtColor(_fit(rgb, h), cv2.COLOR_RGB2BGR))
        if seg is not None:
            col = semantics.colorize(np.asarray(seg)).astype(np.uint8)
            panels.append(cv2.cvtColor(_fit(col, h), cv2.COLOR_RGB2BGR))
        st = obs.ego
        self._traj.append(np.asarray(st.position[:2]))
        img = self.td.base.copy()
        self.td.polyline(img, self.route.points[:, :2], ROUTE_BGR, 2)
        self.td.polyline(img, np.asarray(self._traj), TRAJ_BGR, 1)
        tr = world.traffic
        if tr is not None:
            v = tr.vehicles
            for i in np.flatnonzero(v.pos[:, 2] > -10.0):  # parked ones at z = -50
                x, y = v.pos[i, :2]
                ln, wd = float(v.length[i]), float(v.width[i])
                self.td.box(img, x, y, float(v.yaw[i]), ln, wd, NPC_BGR)
            if tr.pedestrians is not None:
                for p in self.td.px(tr.pedestrians.pos[:, :2]):
                    cv2.circle(img, (int(p[0]), int(p[1])), 2, PED_BGR, -1)
        self.td.box(img, st.position[0], st.position[1], st.yaw, 4.9, 2.1, EGO_BGR)
        panels.append(_fit(img, h))
        frame = np.concatenate(panels, axis=1)
        text = f"t={obs.time:6.1f}s v={st.speed:4.1f}m/s"
        font = cv2.FONT_HERSHEY_SIMPLEX
        cv2.putText(frame, text, (6, 16), font, 0.45, (255, 255, 255), 1, cv2.LINE_AA)
        if self._writer is None:
            fourcc = cv2.VideoWriter_fourcc(*"mp4v")
            size = (frame.shape[1], frame.shape[0])
            self._writer = cv2.VideoWriter(str(self.path), fourcc, self.fps, size)
        self._writer.write(np.ascontiguousarray(frame))

    def close(self) -> None:
        """Finish the file."""
        if self._writer is not None:
            self._writer.release()
            self._writer = None


def _fit(img: np.ndarray, h: int) -> np.ndarray:
    """Resize to height ``h`` keeping the aspect ratio."""
    img = np.asarray(img)
    if img.shape[0] == h:
        return img
    w = max(int(round(img.shape[1] * h / img.shape[0])), 1)
    return cv2.resize(img, (w, h), interpolation=cv2.INTER_NEAREST)
