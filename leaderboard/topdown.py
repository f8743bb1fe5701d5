"""Top-down maps of a town with OpenCV: roads, sidewalks, buildings, props, a legend.

``TopDown`` rasterises once per view: the road map's ground surfaces (roads,
sidewalks, crosswalks, stop lines) and the world's static collision primitives
(``group 3`` geoms of the world body: buildings, trees, poles, guard rails, bridge
decks) by semantic class, plus the signals of the road map. Routes, trajectories,
cars and numbered infraction markers are drawn on copies of that base; ``legend``
lists what a picture shows and ``with_legend`` appends it as a panel under the map.

World -> pixel: x to the right, y up (north up), ``scale`` pixels per metre.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from worlds.semantics import GROUP_STATIC_COLLISION, SemanticClass

C = SemanticClass
FONT = cv2.FONT_HERSHEY_SIMPLEX

# Map colours (BGR).
BG_BGR = (226, 232, 224)  # open ground
ROAD_BGR = (98, 98, 98)
SIDEWALK_BGR = (200, 198, 204)
CROSSWALK_BGR = (236, 236, 236)
LANE_BGR = (175, 175, 175)
STOPLINE_BGR = (245, 245, 245)
# Static classes drawn, in drawing order: class -> (label, BGR).
STATIC_STYLE: dict[int, tuple[str, tuple[int, int, int]]] = {
    int(C.BRIDGE): ("bridge", (150, 128, 118)),
    int(C.GUARD_RAIL): ("guard rail / fence", (150, 120, 165)),
    int(C.FENCE): ("guard rail / fence", (150, 120, 165)),
    int(C.WALL): ("wall", (130, 110, 120)),
    int(C.BUILDING): ("building", (120, 104, 92)),
    int(C.STATIC): ("static prop", (150, 170, 110)),
    int(C.VEGETATION): ("tree", (70, 150, 70)),
    int(C.POLE): ("pole / lamp", (45, 45, 45)),
    int(C.TRAFFIC_SIGN): ("sign", (0, 200, 220)),
}
_TREE_R = 1.8  # drawn crown radius around a trunk [m]
_POLE_MIN_R = 0.35  # smallest drawn pole radius [m]
LIGHT_BGR = (0, 170, 250)
STOP_SIGN_BGR = (30, 30, 200)
ROUTE_BGR = (200, 140, 40)
TRAJ_BGR = (14, 127, 255)
START_BGR = (60, 160, 40)
EGO_BGR = (160, 60, 20)
NPC_BGR = (140, 40, 140)
PED_BGR = (0, 140, 255)
# Infraction markers by CARLA key: (legend label, BGR).
MARK_STYLE: dict[str, tuple[str, tuple[int, int, int]]] = {
    "collisions_pedestrian": ("collision: pedestrian", (194, 80, 227)),
    "collisions_vehicle": ("collision: vehicle", (40, 39, 214)),
    "collisions_layout": ("collision: static", (45, 70, 140)),
    "red_light": ("red light run", (160, 60, 150)),
    "stop_infraction": ("stop sign not obeyed", (20, 160, 160)),
    "outside_route_lanes": ("outside route lanes", (190, 150, 0)),
    "route_dev": ("route deviation", (40, 40, 40)),
    "route_timeout": ("route timeout", (110, 110, 110)),
    "vehicle_blocked": ("agent blocked", (0, 0, 0)),
}

_BOX, _CYL, _SPHERE, _CAPSULE = 6, 5, 2, 3  # mjtGeom values


@dataclass(frozen=True)
class Statics:
    """Footprints of a world's static collision primitives.

    Attributes:
        cls: ``(N,)`` semantic class ids.
        round: ``(N,)`` bool, a disc (cylinder, sphere, capsule) not a box.
        xy: ``(N, 2)`` centres [m].
        half: ``(N, 2)`` box half-sizes along the geom's x, y [m] (discs: radius).
        yaw: ``(N,)`` heading of the geom's x axis [rad].
    """

    cls: np.ndarray
    round: np.ndarray
    xy: np.ndarray
    half: np.ndarray
    yaw: np.ndarray

    @classmethod
    def empty(cls) -> Statics:
        """No primitives."""
        z = np.zeros((0, 2))
        return cls(np.zeros(0, int), np.zeros(0, bool), z, z, np.zeros(0))

    def __len__(self) -> int:
        return len(self.cls)


def statics_from_model(model) -> Statics:
    """The static collision primitives of a compiled MuJoCo model.

    Takes the geoms of the world body in ``GROUP_STATIC_COLLISION`` (the town's
    ``col_<class>_<i>`` primitives; the ego's chassis box is on its own body).

    Args:
        model: ``mujoco.MjModel`` whose geoms carry their class in ``geom_user[:, 0]``.
    """
    sel = np.flatnonzero(
        (model.geom_group == GROUP_STATIC_COLLISION) & (model.geom_bodyid == 0)
    )
    if not len(sel) or model.nuser_geom < 1:
        return Statics.empty()
    typ = model.geom_type[sel]
    size = model.geom_size[sel]
    q = model.geom_quat[sel]
    rnd = typ != _BOX
    half = np.where(rnd[:, None], size[:, :1].repeat(2, axis=1), size[:, :2])
    # Heading of the rotated x axis (exact for yaw-only quaternions).
    w, x, y, z = q.T
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return Statics(
        cls=np.round(model.geom_user[sel, 0]).astype(int),
        round=rnd,
        xy=np.array(model.geom_pos[sel, :2], dtype=np.float64),
        half=np.asarray(half, dtype=np.float64),
        yaw=yaw,
    )


def statics_for_town(town: str, seed: int = 0) -> Statics:
    """The static primitives of a built town (builds it on first use)."""
    import mujoco

    from worlds import catalog

    xml = catalog.ensure_built(town, seed)
    return statics_from_model(mujoco.MjModel.from_xml_path(str(xml)))


class TopDown:
    """A town raster with a world <-> pixel transform.

    Args:
        road_map: the town (``worlds.roadmap.RoadMap``).
        bounds: ``(xmin, ymin, xmax, ymax)`` to show [m]; default the map's.
        size: longest image side [px].
        margin: extra world margin around ``bounds`` [m].
        statics: the world's static primitives (``statics_from_model``); None
            draws roads only.
    """

    def __init__(
        self,
        road_map,
        bounds=None,
        size: int = 640,
        margin: float = 10.0,
        statics: Statics | None = None,
    ):
        x0, y0, x1, y1 = bounds if bounds is not None else road_map.bounds
        x0, y0, x1, y1 = x0 - margin, y0 - margin, x1 + margin, y1 + margin
        self.scale = size / max(x1 - x0, y1 - y0, 1.0)  # [px/m]
        self.x0, self.y1 = x0, y1
        self.w = max(int(math.ceil((x1 - x0) * self.scale)), 1)
        self.h = max(int(math.ceil((y1 - y0) * self.scale)), 1)
        self.view = (x0, y0, x1, y1)
        self.shown: dict[str, tuple[str, tuple[int, int, int]]] = {}
        self._marks: list[tuple[int, int]] = []  # pixel centres of markers drawn
        img = np.full((self.h, self.w, 3), BG_BGR, dtype=np.uint8)
        self._ground(img, road_map)
        if statics is not None:
            self._statics(img, statics)
        self._signals(img, road_map)
        self._map_labels = list(self.shown)
        self.base = img

    # -- transform -----------------------------------------------------------------

    def px(self, xy: np.ndarray) -> np.ndarray:
        """World ``(N, 2)`` [m] to int32 pixel ``(N, 2)`` (x right, y down = south)."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        u = (xy[:, 0] - self.x0) * self.scale
        v = (self.y1 - xy[:, 1]) * self.scale
        return np.stack([u, v], axis=1).round().astype(np.int32)

    def _r(self, metres: float, least: int = 1) -> int:
        return max(int(round(metres * self.scale)), least)

    def _note(self, kind: str, label: str, bgr) -> None:
        self.shown.setdefault(label, (kind, tuple(int(c) for c in bgr)))

    # -- the static layer ----------------------------------------------------------

    def _ground(self, img, road_map) -> None:
        surfaces = [s for s in road_map.surfaces if len(s.polygon) >= 3]
        order = {int(C.SIDEWALK): 0, int(C.ROAD): 1}
        drawn = False
        for s in sorted(surfaces, key=lambda s: order.get(int(s.cls), -1)):
            bgr = {int(C.ROAD): ROAD_BGR, int(C.SIDEWALK): SIDEWALK_BGR}.get(int(s.cls))
            if bgr is None:
                continue
            cv2.fillPoly(img, [self.px(np.asarray(s.polygon)[:, :2])], bgr)
            drawn = True
            self._note("fill", "road" if bgr == ROAD_BGR else "sidewalk", bgr)
        if not drawn:  # no surfaces: lane ribbons
            for lane in road_map.lanes:
                pts = self.px(np.asarray(lane.centerline)[:, :2])
                thick = self._r(float(lane.width))
                cv2.polylines(img, [pts], False, ROAD_BGR, thick, cv2.LINE_AA)
            if road_map.lanes:
                self._note("fill", "road", ROAD_BGR)
        if drawn:
            for lane in road_map.lanes:
                if lane.junction_id < 0:
                    self._lane_edge(img, lane)
        for cw in road_map.crosswalks:
            poly = self.px(np.asarray(cw.polygon)[:, :2])
            cv2.fillPoly(img, [poly], CROSSWALK_BGR, cv2.LINE_AA)
        for sl in road_map.stop_lines:
            a, b = self.px(np.array([sl.start, sl.end])[:, :2])
            cv2.line(img, tuple(map(int, a)), tuple(map(int, b)), STOPLINE_BGR, 1)

    def _lane_edge(self, img, lane, dash: float = 3.0) -> None:
        """A dashed line along the lane's left edge (between lanes)."""
        c = np.asarray(lane.centerline, dtype=np.float64)[:, :2]
        if len(c) < 2 or lane.width * self.scale < 4:
            return
        d = np.gradient(c, axis=0)
        d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
        edge = c + np.stack([-d[:, 1], d[:, 0]], axis=1) * (0.5 * float(lane.width))
        seg = np.linalg.norm(np.diff(edge, axis=0), axis=1)
        s = np.concatenate([[0.0], np.cumsum(seg)])
        if s[-1] < dash:
            return
        q = np.arange(0.0, s[-1], dash)
        pts = np.stack([np.interp(q, s, edge[:, 0]), np.interp(q, s, edge[:, 1])], 1)
        px = self.px(pts)
        for a, b in zip(px[0:-1:2], px[1::2], strict=False):
            cv2.line(img, tuple(map(int, a)), tuple(map(int, b)), LANE_BGR, 1)

    def _statics(self, img, st: Statics) -> None:
        x0, y0, x1, y1 = self.view
        reach = np.max(st.half, axis=1, initial=0.0) if len(st) else np.zeros(0)
        inside = (
            (st.xy[:, 0] + reach >= x0)
            & (st.xy[:, 0] - reach <= x1)
            & (st.xy[:, 1] + reach >= y0)
            & (st.xy[:, 1] - reach <= y1)
        )
        for cls, (label, bgr) in STATIC_STYLE.items():
            idx = np.flatnonzero(inside & (st.cls == cls))
            if not len(idx):
                continue
            self._note("disc" if cls in (C.VEGETATION, C.POLE) else "fill", label, bgr)
            edge = tuple(int(c * 0.6) for c in bgr)
            for i in idx:
                x, y = st.xy[i]
                if st.round[i] or cls == C.VEGETATION:
                    r = float(st.half[i, 0])
                    if cls == C.VEGETATION:
                        r = max(r, _TREE_R)
                    elif cls == C.POLE:
                        r = max(r, _POLE_MIN_R)
                    (u, v), rp = self.px((x, y))[0], self._r(r)
                    cv2.circle(img, (int(u), int(v)), rp, bgr, -1, cv2.LINE_AA)
                else:
                    poly = self._box_px(x, y, st.yaw[i], *st.half[i])
                    cv2.fillPoly(img, [poly], bgr, cv2.LINE_AA)
                    if cls == C.BUILDING:
                        cv2.polylines(img, [poly], True, edge, 1, cv2.LINE_AA)

    def _signals(self, img, road_map) -> None:
        r = max(self._r(0.6), 3)
        for tl in road_map.traffic_lights:
            if not self._in_view(tl.position):
                continue
            u, v = self.px(np.asarray(tl.position)[:2])[0]
            cv2.circle(img, (int(u), int(v)), r, (30, 30, 30), -1, cv2.LINE_AA)
            cv2.circle(img, (int(u), int(v)), max(r - 1, 1), LIGHT_BGR, -1, cv2.LINE_AA)
            self._note("dot", "traffic light", LIGHT_BGR)
        for ss in road_map.stop_signs:
            if not self._in_view(ss.position):
                continue
            u, v = self.px(np.asarray(ss.position)[:2])[0]
            pts = [
                (u + r * math.cos(a), v + r * math.sin(a))
                for a in np.arange(8) * math.pi / 4 + math.pi / 8
            ]
            poly = np.round(np.array(pts)).astype(np.int32)
            cv2.fillPoly(img, [poly], STOP_SIGN_BGR, cv2.LINE_AA)
            cv2.polylines(img, [poly], True, (255, 255, 255), 1, cv2.LINE_AA)
            self._note("dot", "stop sign", STOP_SIGN_BGR)

    def _in_view(self, pos) -> bool:
        x0, y0, x1, y1 = self.view
        return bool(x0 <= pos[0] <= x1 and y0 <= pos[1] <= y1)

    # -- overlays ------------------------------------------------------------------

    def _box_px(self, x, y, yaw, hl, hw) -> np.ndarray:
        c, s = math.cos(yaw), math.sin(yaw)
        corners = np.array([[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]])
        return self.px(corners @ np.array([[c, s], [-s, c]]) + (x, y))

    def polyline(self, img, xy, bgr, thick: int = 2) -> None:
        """Draw a world polyline ``(N, 2)`` [m]."""
        if len(xy) > 1:
            cv2.polylines(img, [self.px(xy)], False, bgr, thick, cv2.LINE_AA)

    def route(self, img, xy, width_m: float = 3.0) -> None:
        """The planned route: a translucent band ``width_m`` wide."""
        if len(xy) < 2:
            return
        over = img.copy()
        cv2.polylines(
            over, [self.px(xy)], False, ROUTE_BGR, self._r(width_m, 3), cv2.LINE_AA
        )
        cv2.addWeighted(over, 0.55, img, 0.45, 0, dst=img)
        self._note("band", "planned route", ROUTE_BGR)

    def trajectory(self, img, xy) -> None:
        """The driven trajectory ``(T, 2)`` [m], with its start."""
        self.polyline(img, xy, TRAJ_BGR, 2)
        self._note("line", "driven trajectory", TRAJ_BGR)
        if len(xy):
            u, v = self.px(xy[0])[0]
            cv2.circle(img, (int(u), int(v)), 6, START_BGR, -1, cv2.LINE_AA)
            cv2.circle(img, (int(u), int(v)), 6, (255, 255, 255), 1, cv2.LINE_AA)
            self._note("dot", "start", START_BGR)

    def box(
        self, img, x, y, yaw, length, width, bgr, label: str = "", outline=None
    ) -> None:
        """Draw an oriented box (a car) [m, rad], optionally outlined."""
        poly = self._box_px(x, y, yaw, length / 2, width / 2)
        cv2.fillPoly(img, [poly], bgr, cv2.LINE_AA)
        if outline is not None:
            cv2.polylines(img, [poly], True, outline, 1, cv2.LINE_AA)
        if label:
            self._note("fill", label, bgr)

    def marks(self, img, marks) -> None:
        """Numbered infraction markers: discs in each key's colour.

        A marker that would cover an earlier one moves to the nearest free spot
        around it, with a leader line to where the infraction happened.

        Args:
            img: the picture to draw on.
            marks: ``[(key, (>=2,) pos [m], number or None), ...]``.
        """
        r = 9
        placed = []
        for key, xy, number in marks:
            u0, v0 = (int(c) for c in self.px(np.asarray(xy)[:2])[0])
            u, v = self._free_spot(u0, v0, 2 * r + 3)
            self._marks.append((u, v))
            placed.append((key, number, (u0, v0), (u, v)))
        for key, _, at, (u, v) in placed:  # leader lines under every disc
            if at != (u, v):
                bgr = MARK_STYLE.get(key, ("", (0, 0, 0)))[1]
                cv2.line(img, at, (u, v), (255, 255, 255), 3, cv2.LINE_AA)
                cv2.line(img, at, (u, v), bgr, 1, cv2.LINE_AA)
                cv2.circle(img, at, 3, bgr, -1, cv2.LINE_AA)
        for key, number, _, (u, v) in placed:
            label, bgr = MARK_STYLE.get(key, (key.replace("_", " "), (0, 0, 0)))
            cv2.circle(img, (u, v), r + 1, (255, 255, 255), -1, cv2.LINE_AA)
            cv2.circle(img, (u, v), r, bgr, -1, cv2.LINE_AA)
            if number is not None:
                text = str(number)
                (tw, th), _ = cv2.getTextSize(text, FONT, 0.4, 1)
                org = (u - tw // 2, v + th // 2)
                cv2.putText(img, text, org, FONT, 0.4, (255, 255, 255), 1, cv2.LINE_AA)
            self._note("mark", label, bgr)

    def _free_spot(self, u: int, v: int, gap: int) -> tuple[int, int]:
        """``(u, v)`` or the nearest spot on rings around it ``gap`` px from markers."""

        def free(a, b):
            return all((a - p) ** 2 + (b - q) ** 2 >= gap * gap for p, q in self._marks)

        if free(u, v):
            return u, v
        for ring in range(1, 6):
            rad = ring * gap
            for k in range(8 * ring):
                a = -math.pi / 2 + 2 * math.pi * k / (8 * ring)
                cand = (
                    int(round(u + rad * math.cos(a))),
                    int(round(v + rad * math.sin(a))),
                )
                if free(*cand):
                    return cand
        return u, v

    def scale_bar(self, img) -> None:
        """A scale bar (a round number of metres) in the lower-left corner."""
        target = 0.2 * self.w / self.scale
        metres = max(
            (m for m in (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000) if m <= target),
            default=1,
        )
        n = int(round(metres * self.scale))
        x, y = 10, self.h - 12
        (tw, _), _ = cv2.getTextSize(f"{metres} m", FONT, 0.4, 1)
        cv2.rectangle(
            img, (x - 5, y - 19), (x + max(n, tw) + 6, y + 7), (255, 255, 255), -1
        )
        cv2.line(img, (x, y), (x + n, y), (0, 0, 0), 2)
        for xx in (x, x + n):
            cv2.line(img, (xx, y - 4), (xx, y + 4), (0, 0, 0), 2)
        cv2.putText(
            img, f"{metres} m", (x, y - 7), FONT, 0.4, (0, 0, 0), 1, cv2.LINE_AA
        )

    def _ordered(self) -> dict:
        # What was drawn on top (route, trajectory, markers) first, then the map.
        over = [k for k in self.shown if k not in self._map_labels]
        return {k: self.shown[k] for k in over + self._map_labels}

    def legend(self) -> list[str]:
        """Labels of everything drawn, the overlays first, then the map's."""
        return list(self._ordered())

    def with_legend(self, img: np.ndarray) -> np.ndarray:
        """``img`` with a legend panel appended below it (every drawn item)."""
        return legend_panel(img, self._ordered())


def legend_panel(img: np.ndarray, items: dict) -> np.ndarray:
    """Append a white legend panel under ``img``.

    Args:
        img: ``(H, W, 3)`` BGR picture.
        items: label -> ``(kind, bgr)`` with kind one of "fill", "disc", "dot",
            "line", "band", "mark".

    Returns:
        ``(H + h, W, 3)`` BGR, ``h`` the rows of entries needed at width ``W``.
    """
    w = img.shape[1]
    pad, row_h, sw = 8, 20, 16
    cells = []
    for label, (_, _) in items.items():
        (tw, _), _ = cv2.getTextSize(label, FONT, 0.42, 1)
        cells.append(sw + 6 + tw + 16)
    rows, x = 1, pad
    for cw in cells:
        if x + cw > w - pad and x > pad:
            rows, x = rows + 1, pad
        x += cw
    panel = np.full((rows * row_h + 2 * pad, w, 3), 255, dtype=np.uint8)
    cv2.line(panel, (0, 0), (w, 0), (200, 200, 200), 1)
    x, y = pad, pad
    for cw, (label, (kind, bgr)) in zip(cells, items.items(), strict=True):
        if x + cw > w - pad and x > pad:
            x, y = pad, y + row_h
        cy = y + row_h // 2
        _swatch(panel, kind, bgr, x, cy, sw)
        cv2.putText(
            panel, label, (x + sw + 6, cy + 5), FONT, 0.42, (30, 30, 30), 1, cv2.LINE_AA
        )
        x += cw
    return np.concatenate([img, panel], axis=0)


def _swatch(img, kind, bgr, x, cy, sw) -> None:
    if kind == "line":
        cv2.line(img, (x, cy), (x + sw, cy), bgr, 2, cv2.LINE_AA)
    elif kind == "band":
        light = tuple(int(0.55 * c + 0.45 * 255) for c in bgr)
        cv2.line(img, (x, cy), (x + sw, cy), light, 7, cv2.LINE_AA)
    elif kind in ("disc", "dot", "mark"):
        cv2.circle(img, (x + sw // 2, cy), 6, bgr, -1, cv2.LINE_AA)
    else:
        cv2.rectangle(img, (x, cy - 6), (x + sw, cy + 6), bgr, -1)
        cv2.rectangle(img, (x, cy - 6), (x + sw, cy + 6), (90, 90, 90), 1)


def route_bounds(points: np.ndarray, pad: float = 25.0):
    """``(xmin, ymin, xmax, ymax)`` around route points ``(N, >=2)`` [m]."""
    p = np.asarray(points)[:, :2]
    (x0, y0), (x1, y1) = p.min(axis=0) - pad, p.max(axis=0) + pad
    return float(x0), float(y0), float(x1), float(y1)


def route_plot(
    road_map,
    route_points,
    traj,
    marks=(),
    statics: Statics | None = None,
    size: int = 640,
    end_pose=None,
) -> tuple[np.ndarray, list[str]]:
    """A BGR top-down of a route with a legend panel.

    Args:
        road_map: the town.
        route_points: ``(N, 3)`` dense route [m].
        traj: ``(T, 3)`` ego positions [m].
        marks: ``[(key, (3,) pos, number), ...]`` with CARLA infraction keys;
            ``number`` is the marker's label (None: unlabelled).
        statics: the town's static primitives (buildings, props).
        size: longest side of the map part [px].
        end_pose: ``(x, y, yaw, length, width)`` of the ego at the end, drawn as
            a box [m, rad].

    Returns:
        The image ``(H, W, 3)`` uint8 and the legend labels it shows.
    """
    route_xy = np.asarray(route_points)[:, :2]
    traj_xy = np.asarray(traj).reshape(-1, 3)[:, :2]
    pts = np.concatenate([route_xy, traj_xy])
    td = TopDown(road_map, route_bounds(pts), size=size, margin=0.0, statics=statics)
    img = td.base.copy()
    td.route(img, route_xy)
    td.trajectory(img, traj_xy)
    if end_pose is not None:
        td.box(img, *end_pose, EGO_BGR, label="ego at the end", outline=(255, 255, 255))
    td.marks(img, marks)
    td.scale_bar(img)
    return td.with_legend(img), td.legend()
