"""Bird's-eye-view rasters of a town around an ego car (numpy + OpenCV).

An ego-centred, ego-aligned multi-channel ``uint8`` image like Roach's privileged
input: forward is up, the ego sits at ``ego_row`` (a fraction of the height from the
top) and the horizontal centre. Channels (``CHANNELS``):

====  ==============  ==========================================================
 0    ``road``        drivable area (road surfaces and every lane ribbon): 255
 1    ``lanes``       lane boundaries outside junctions: 255
 2    ``route``       the route ahead, a 1.5 m wide line: 255
 3    ``vehicles``    vehicle boxes (NPCs, scenario cars, other egos) now (255) and
                      0.25 s / 0.5 s / 0.75 s ago (fading: 191, 127, 63)
 4    ``walkers``     pedestrians (the crowd's and scenarios'), the same history
 5    ``lights``      stop lines of traffic lights: red 255, yellow 170, green 85
 6    ``stops``       stop-sign trigger boxes: 255
====  ==============  ==========================================================

The static layers (road, lanes, stop signs) are drawn once per (town, resolution)
into a north-up raster of the whole town (cached in the process) and cut out per
step with ``cv2.warpAffine`` (rotation + translation, nearest neighbour); the
dynamic layers are filled polygons and lines drawn in the ego frame (only actors
within reach of the image). ``bench/rl_speed.py`` times it inside the route env.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import cv2
import numpy as np

from sim import car_constants as car
from sim.actors import Owner
from worlds.semantics import SemanticClass

CHANNELS = ("road", "lanes", "route", "vehicles", "walkers", "lights", "stops")
HISTORY = (0, 5, 10, 15)  # control steps back (20 Hz) of the actor layers
_FADE = (255, 191, 127, 63)
_EGO = int(Owner.EGO)
_VEHICLE = int(SemanticClass.VEHICLE)
_PEDESTRIAN = int(SemanticClass.PEDESTRIAN)
_LIGHT_VALUE = np.array([255, 170, 85], dtype=np.uint8)  # red, yellow, green
_STATIC_CACHE: dict[tuple[int, float], tuple] = {}
WALKER_SIZE = 0.8  # [m] side of a pedestrian's square


@dataclass(frozen=True)
class BevConfig:
    """Raster geometry.

    Attributes:
        size: image height and width [px].
        px_per_m: resolution [px/m].
        ego_row: the ego's row as a fraction of the height (0.75: 3/4 down, so the
            image shows 3x more road ahead than behind).
        route_points: route points drawn ahead (1 m apart on the dense route).
    """

    size: int = 192
    px_per_m: float = 5.0
    ego_row: float = 0.75
    route_points: int = 80

    @property
    def radius(self) -> float:
        """Distance [m] from the ego to the farthest image corner."""
        back = max(self.ego_row, 1.0 - self.ego_row)
        return float(np.hypot(0.5 * self.size, back * self.size) / self.px_per_m)


def _lane_ribbon(centerline: np.ndarray, width: float) -> np.ndarray:
    """``(2N, 2)`` outline of a lane: the left edge forward, the right edge back."""
    c = centerline[:, :2]
    d = np.gradient(c, axis=0) if len(c) > 1 else np.array([[1.0, 0.0]])
    d = d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    n = np.stack([-d[:, 1], d[:, 0]], 1) * (0.5 * width)
    return np.concatenate([c + n, (c - n)[::-1]])


def _static_raster(road_map, ppm: float) -> tuple[np.ndarray, float, float]:
    """North-up ``(H, W)`` rasters (road, lanes, stops) and their (xmin, ymax)."""
    key = (id(road_map), float(ppm))
    hit = _STATIC_CACHE.get(key)
    if hit is not None and hit[3] is road_map:
        return hit[0], hit[1], hit[2]
    xmin, ymin, xmax, ymax = road_map.bounds
    pad = 20.0
    xmin, ymin, xmax, ymax = xmin - pad, ymin - pad, xmax + pad, ymax + pad
    w = int(np.ceil((xmax - xmin) * ppm))
    h = int(np.ceil((ymax - ymin) * ppm))
    road = np.zeros((h, w), np.uint8)
    lanes = np.zeros((h, w), np.uint8)
    stops = np.zeros((h, w), np.uint8)
    shift = 2  # sub-pixel bits of the OpenCV polygons
    scale = ppm * (1 << shift)

    def px(xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, dtype=np.float64)[:, :2]
        return np.round(
            np.stack([(xy[:, 0] - xmin) * scale, (ymax - xy[:, 1]) * scale], 1)
        ).astype(np.int32)

    polys = [
        px(s.polygon) for s in road_map.surfaces if s.cls == SemanticClass.ROAD
    ] + [px(_lane_ribbon(ln.centerline, ln.width)) for ln in road_map.lanes]
    for poly in polys:  # one call each: one call would XOR the overlaps
        cv2.fillPoly(road, [poly], 255, lineType=cv2.LINE_8, shift=shift)
    edges = []
    for ln in road_map.lanes:
        if ln.junction_id >= 0:
            continue
        rib = _lane_ribbon(ln.centerline, ln.width)
        m = len(rib) // 2
        edges += [px(rib[:m]), px(rib[m:])]
    cv2.polylines(lanes, edges, False, 255, 1, cv2.LINE_8, shift)
    boxes = [px(s.trigger) for s in road_map.stop_signs]
    for box in boxes:
        cv2.fillPoly(stops, [box], 255, lineType=cv2.LINE_8, shift=shift)
    img = (road, lanes, stops)
    _STATIC_CACHE[key] = (img, xmin, ymax, road_map)
    return img, xmin, ymax


def light_stop_lines(road_map) -> tuple[np.ndarray, np.ndarray]:
    """Stop-line segments of the traffic lights.

    Returns:
        ``(segments (S, 2, 2) [m], light (S,) int)``: each lane a light controls
        gives one segment (its stop line, else 0.4 lane widths either side of the
        lane's end, across it).
    """
    lines = {sl.lane_id: sl for sl in road_map.stop_lines}
    segs, owner = [], []
    for tl in road_map.traffic_lights:
        for lid in tl.lanes:
            sl = lines.get(lid)
            if sl is not None:
                segs.append([sl.start, sl.end])
            else:
                lane = road_map.lanes[lid]
                end = lane.centerline[-1, :2]
                h = float(lane.heading_at(lane.length))
                left = np.array([-np.sin(h), np.cos(h)]) * 0.4 * lane.width
                segs.append([end + left, end - left])
            owner.append(tl.id)
    return (
        np.asarray(segs, dtype=np.float64).reshape(-1, 2, 2),
        np.asarray(owner, dtype=np.int64),
    )


_SF = np.array([1.0, 1.0, -1.0, -1.0])  # corner signs along the heading
_SL = np.array([1.0, -1.0, -1.0, 1.0])  # and across it


def _boxes(xy, yaw, length, width) -> np.ndarray:
    """``(N, 4, 2)`` corners [m] of oriented boxes (front-left, clockwise)."""
    xy = np.asarray(xy, dtype=np.float64)
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    a = 0.5 * np.asarray(length)[:, None] * _SF  # (N, 4) along
    b = 0.5 * np.asarray(width)[:, None] * _SL  # (N, 4) across
    out = np.empty((len(xy), 4, 2))
    out[..., 0] = xy[:, :1] + a * c - b * s
    out[..., 1] = xy[:, 1:2] + a * s + b * c
    return out


class BevRenderer:
    """Ego-centred BEV rasters of one town (see the module docstring).

    Args:
        road_map: the town's ``worlds.roadmap.RoadMap``.
        config: raster geometry.
    """

    def __init__(self, road_map, config: BevConfig | None = None) -> None:
        self.road_map = road_map
        self.config = cfg = config or BevConfig()
        self.static, self._xmin, self._ymax = _static_raster(road_map, cfg.px_per_m)
        self.light_segs, self.light_owner = light_stop_lines(road_map)
        self._seg_mid = (
            self.light_segs.mean(1) if len(self.light_segs) else np.zeros((0, 2))
        )
        self._hist: deque = deque(maxlen=max(HISTORY) + 1)
        self.shape = (len(CHANNELS), cfg.size, cfg.size)
        self._cx = 0.5 * cfg.size
        self._cy = cfg.ego_row * cfg.size

    def reset(self) -> None:
        """Forget the actor history (a new episode)."""
        self._hist.clear()

    def push(self, vehicles: np.ndarray, walkers: np.ndarray) -> None:
        """Record this step's actors for the history layers.

        Args:
            vehicles: ``(N, 5)`` x, y [m], yaw [rad], length, width [m].
            walkers: ``(M, 3)`` x, y [m], yaw [rad].
        """
        v = np.asarray(vehicles, dtype=np.float64).reshape(-1, 5)
        w = np.asarray(walkers, dtype=np.float64).reshape(-1, 3)
        side = np.full(len(w), WALKER_SIZE)
        self._hist.append(
            (
                (_boxes(v[:, :2], v[:, 2], v[:, 3], v[:, 4]), v[:, :2].copy()),
                (_boxes(w[:, :2], w[:, 2], side, side), w[:, :2].copy()),
            )
        )

    def _affine(self, ego: np.ndarray, c: float, s: float) -> np.ndarray:
        """``(3, 2)``: image (col, row) [px] = ``[x, y, 1] @ A`` for world x, y [m]."""
        ppm = self.config.px_per_m
        # col = cx - ppm * left, row = cy - ppm * fwd, with fwd = d.(c, s) and
        # left = d.(-s, c), d = xy - ego.
        a = np.array([[ppm * s, -ppm * c], [-ppm * c, -ppm * s]])
        t = np.array([self._cx, self._cy]) - ego @ a
        return np.vstack([a, t])

    def _to_px(self, xy: np.ndarray, aff: np.ndarray) -> np.ndarray:
        """World ``(..., 2)`` [m] to image (col, row) [px], float."""
        xy = np.asarray(xy)
        # (M, 2) @ (2, 2) (a stacked (..., 2) matmul is far slower)
        return (xy.reshape(-1, 2) @ aff[:2] + aff[2]).reshape(xy.shape)

    def render(
        self,
        ego_xy,
        ego_yaw: float,
        route: np.ndarray | None = None,
        lights: np.ndarray | None = None,
    ) -> np.ndarray:
        """The ``(C, H, W)`` uint8 raster at the ego pose (after ``push``).

        Args:
            ego_xy: ``(2,)`` ego position [m].
            ego_yaw: ego heading [rad].
            route: ``(K, 2)`` route points ahead [m] (None: empty route layer).
            lights: ``(L,)`` light states (0 red, 1 yellow, 2 green), or None.
        """
        cfg = self.config
        n = cfg.size
        ppm = cfg.px_per_m
        ego = np.asarray(ego_xy, dtype=np.float64)[:2]
        c, s = float(np.cos(ego_yaw)), float(np.sin(ego_yaw))
        out = np.zeros((len(CHANNELS), n, n), np.uint8)
        # static: big-raster pixel (u, v) -> world (xmin + u/ppm, ymax - v/ppm)
        # -> image (cx - ppm*left, cy - ppm*fwd); a rotation + translation.
        ex, ey = ego[0] - self._xmin, self._ymax - ego[1]  # ego in raster metres
        m = np.array(
            [
                [s, c, self._cx - ppm * (s * ex + c * ey)],
                [-c, s, self._cy - ppm * (-c * ex + s * ey)],
            ]
        )
        for plane, layer in zip(self.static, (0, 1, 6), strict=True):
            cv2.warpAffine(
                plane, m, (n, n), dst=out[layer], flags=cv2.INTER_NEAREST,
                borderMode=cv2.BORDER_CONSTANT, borderValue=0,
            )  # fmt: skip
        shift = 2
        k = float(1 << shift)
        aff = self._affine(ego, c, s)
        r2 = (cfg.radius + 8.0) ** 2  # [m^2] actors beyond cannot show
        if route is not None and len(route) > 1:
            p = np.round(self._to_px(np.asarray(route)[:, :2], aff) * k)
            cv2.polylines(
                out[2],
                [p.astype(np.int32)],
                False,
                255,
                max(1, round(1.5 * ppm)),
                cv2.LINE_8,
                shift,
            )
        hist = list(self._hist)
        frames = [
            (back, val) for back, val in zip(HISTORY[::-1], _FADE[::-1], strict=True)
            if back < len(hist)
        ]  # fmt: skip
        for li, layer in ((0, 3), (1, 4)):
            # All frames of the layer at once: one transform, one visibility test.
            parts = [hist[-1 - back][li] for back, _ in frames]
            sizes = [len(b) for b, _ in parts]
            if not sum(sizes):
                continue
            box = np.concatenate([b for b, _ in parts])
            cen = np.concatenate([c for _, c in parts])
            d = cen - ego
            idx = np.flatnonzero((d * d).sum(1) < r2)
            if not len(idx):
                continue
            pts = np.round(self._to_px(box[idx], aff) * k).astype(np.int32)
            frame = np.searchsorted(np.cumsum(sizes), idx, side="right")
            for f, (_, val) in enumerate(frames):
                sel = frame == f
                if sel.any():
                    # One call per step and layer: actors of one step do not
                    # overlap (where they would, one call XORs the overlap).
                    poly = list(pts[sel])
                    cv2.fillPoly(out[layer], poly, int(val), cv2.LINE_8, shift)
        if lights is not None and len(self.light_segs):
            d = self._seg_mid - ego
            vis = np.flatnonzero((d * d).sum(1) < r2)
            if len(vis):
                st_l = np.asarray(lights)[self.light_owner[vis]]
                p = self._to_px(self.light_segs[vis], aff) * k
                p = np.round(p).astype(np.int32)
                th = max(1, round(1.0 * ppm))
                for state in (2, 1, 0):  # red drawn last, on top
                    sel = st_l == state
                    if sel.any():
                        cv2.polylines(
                            out[5],
                            list(p[sel]),
                            False,
                            int(_LIGHT_VALUE[state]),
                            th,
                            cv2.LINE_8,
                            shift,
                        )
        return out


def world_actors(world) -> tuple[np.ndarray, np.ndarray]:
    """This step's vehicles ``(N, 5)`` and pedestrians ``(M, 3)`` of a World.

    Read from ``world.actors()``: every active actor but the egos, of any owner
    (traffic, scenario events, authored scenarios), moving or parked. Vehicles
    (class VEHICLE): x, y [m], yaw [rad], length, width [m]; pedestrians (class
    PEDESTRIAN): x, y, yaw. Traffic rows come first, in their order. Empty arrays
    in a town with neither.
    """
    tab = world.actor_table
    if tab is None:
        return np.zeros((0, 5)), np.zeros((0, 3))
    s = world.actors()
    sel = s.active & (s.owner != _EGO)
    act = np.flatnonzero(sel & (s.semantic == _VEHICLE))
    half = s.half_extent[act]
    veh = np.column_stack(
        [s.pos[act, 0], s.pos[act, 1], s.yaw[act], 2.0 * half[:, 0], 2.0 * half[:, 1]]
    )
    pa = np.flatnonzero(sel & (s.semantic == _PEDESTRIAN))
    wlk = np.column_stack([s.pos[pa, 0], s.pos[pa, 1], s.yaw[pa]])
    return veh, wlk


def colorize(bev: np.ndarray, config: BevConfig | None = None) -> np.ndarray:
    """An ``(H, W, 3)`` uint8 RGB picture of a ``(C, H, W)`` raster (for videos).

    With ``config``, the ego's box (4.9 x 2.1 m) is outlined in white.
    """
    _, h, w = bev.shape
    img = np.full((h, w, 3), 20, np.uint8)
    img[bev[0] > 0] = (70, 70, 70)
    img[bev[6] > 0] = (120, 90, 40)
    img[bev[1] > 0] = (200, 200, 200)
    img[bev[2] > 0] = (30, 120, 60)
    for ch, rgb in ((3, (40, 120, 255)), (4, (230, 60, 230))):
        a = bev[ch].astype(np.float32)[..., None] / 255.0
        img = (img * (1 - a) + np.array(rgb) * a).astype(np.uint8)
    lt = bev[5]
    img[lt == 85] = (0, 200, 0)
    img[lt == 170] = (230, 200, 0)
    img[lt == 255] = (230, 0, 0)
    if config is not None:
        ppm, cx, cy = config.px_per_m, 0.5 * w, config.ego_row * h
        hl, hw = car.HALF_LENGTH * ppm, 0.5 * car.WIDTH * ppm
        p1 = (int(round(cx - hw)), int(round(cy - hl)))
        p2 = (int(round(cx + hw)), int(round(cy + hl)))
        cv2.rectangle(img, p1, p2, (255, 255, 255), 1)
    return img
