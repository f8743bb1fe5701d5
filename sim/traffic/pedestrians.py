"""Pedestrians: mocap walkers on the road map's walkway graph.

Each pedestrian is a mocap body ``ped_{i}`` (a capsule torso and a sphere head,
class 4 PEDESTRIAN, group 0, ``OBSTACLE_BIT``; origin at the feet). ``Pedestrians``
moves them every control step, in numpy over all of them:

1. obstacles: a pedestrian stops while a vehicle or an ego is less than
   ``STOP_DISTANCE`` in front of it, and follows (at most at the speed of) a
   pedestrian walking the same way less than ``FOLLOW_GAP`` ahead in its lane;
   pedestrians with other lateral offsets pass each other;
2. crossings: at the kerb of a crosswalk a pedestrian waits for the walk phase
   (``signals.walk_open``) at signalised junctions, or for a gap elsewhere: no
   vehicle or ego whose footprint, stretched ``GAP_TIME`` x speed + ``GAP_MARGIN``
   ahead, reaches the crosswalk. Once off the kerb it finishes the crossing;
3. walking: ``s += speed x dt`` along the walkway, at the end a seeded random
   successor (turning back only at dead ends or with ``P_UTURN``); the position is
   the walkway point plus a per-person lateral offset to the right, faded in and
   out over ``OFFSET_RAMP`` at the walkway ends (so joins stay continuous);
4. overrides: ``actions["ped_i"] = (vx, vy)`` drives a pedestrian off the graph for
   that step (world-frame velocity, clipped to ``MAX_ACTION_SPEED``); without an
   action it walks back to the nearest walkway point and resumes its script. The
   same off-graph mode carries jaywalkers (``allow_jaywalk``, off by default).

Unused bodies park at z = -50.
"""

from __future__ import annotations

import mujoco
import numpy as np
from dm_control import mjcf

from sim import car_constants as cc
from sim import semantics
from sim.traffic.walkgraph import WalkGraph
from worlds.roadmap import RoadMap

__all__ = ["Pedestrians", "WalkGraph", "add_pedestrian_bodies"]

PARK_Z = -50.0  # [m]
RADIUS = 0.3  # [m] footprint radius other actors keep clear of
BODY_RADIUS = 0.25  # [m] capsule radius
BODY_HEIGHT = 1.45  # [m] capsule top above the feet
HEAD_RADIUS = 0.12  # [m]
SPEED_RANGE = (1.0, 1.6)  # [m/s] per-person walking speed
LATERAL_RANGE = (0.2, 1.0)  # per-person offset, fraction of the walkway's room
MAX_ACTION_SPEED = 2.5  # [m/s]
STOP_DISTANCE = 1.5  # [m] vehicle footprint this close in front: stop
FOLLOW_GAP = 0.9  # [m] follow a pedestrian ahead closer than this
STOP_GAP = 0.6  # [m] and stop behind it closer than this
SAME_LANE = 0.45  # [m] lateral distance under which two pedestrians queue
GAP_TIME = 4.0  # [s] gap acceptance: look this long ahead of moving vehicles
GAP_MARGIN = 5.0  # [m] plus this much
OFFSET_RAMP = 1.5  # [m]
P_UTURN = 0.05  # chance to turn back at a walkway end with other ways on
TURN_RATE = 6.0  # [rad/s] yaw follows the walking direction this fast
REJOIN_TOL = 0.1  # [m]

_PED = int(semantics.SemanticClass.PEDESTRIAN)
_BITS = semantics.OBSTACLE_BIT
CLOTHES = (
    (0.15, 0.2, 0.45, 1.0),
    (0.55, 0.1, 0.1, 1.0),
    (0.2, 0.2, 0.22, 1.0),
    (0.8, 0.75, 0.6, 1.0),
    (0.2, 0.45, 0.25, 1.0),
    (0.85, 0.55, 0.1, 1.0),
    (0.45, 0.3, 0.55, 1.0),
    (0.9, 0.9, 0.9, 1.0),
    (0.35, 0.22, 0.12, 1.0),
    (0.3, 0.55, 0.75, 1.0),
)
SKIN = ((0.96, 0.8, 0.69, 1.0), (0.82, 0.62, 0.48, 1.0), (0.55, 0.38, 0.26, 1.0))


def add_pedestrian_bodies(
    root: mjcf.RootElement, n: int, rng: np.random.Generator
) -> tuple[str, ...]:
    """Add ``n`` pedestrian mocap bodies to a PyMJCF root (before compiling).

    Args:
        root: the world's root.
        n: number of pedestrians (>= 0).
        rng: picks the clothing and skin colours.

    Returns:
        The body names ``("ped_0", ..., f"ped_{n-1}")``; bodies start parked at
        z = -50 with their origin at the feet.

    Raises:
        ValueError: a negative ``n``.
    """
    if n < 0:
        raise ValueError(f"expected n >= 0 pedestrians: got {n!r}")
    cloth = rng.integers(0, len(CLOTHES), size=n)
    skin = rng.integers(0, len(SKIN), size=n)
    names = []
    common = dict(
        group=semantics.GROUP_DYNAMIC,
        contype=_BITS,
        conaffinity=_BITS,
        user=[_PED],
    )
    for i in range(n):
        body = root.worldbody.add(
            "body", name=f"ped_{i}", mocap="true", pos=[0.0, 0.0, PARK_Z]
        )
        r = BODY_RADIUS
        body.add(
            "geom",
            type="capsule",
            fromto=[0.0, 0.0, r, 0.0, 0.0, BODY_HEIGHT - r],
            size=[r],
            rgba=CLOTHES[int(cloth[i])],
            **common,
        )
        body.add(
            "geom",
            type="sphere",
            pos=[0.0, 0.0, BODY_HEIGHT + HEAD_RADIUS * 0.9],
            size=[HEAD_RADIUS],
            rgba=SKIN[int(skin[i])],
            **common,
        )
        names.append(f"ped_{i}")
    return tuple(names)


def _wrap(a: np.ndarray) -> np.ndarray:
    return (a + np.pi) % (2.0 * np.pi) - np.pi


def _obstacle_boxes(vehicles, egos) -> tuple[np.ndarray, ...]:
    """Footprints of active vehicles and egos: centre, yaw, half sizes, speed, z."""
    xy, yaw, hl, hw, v, z = [], [], [], [], [], []
    if vehicles is not None and len(getattr(vehicles, "pos", ())):
        pos = np.asarray(vehicles.pos, dtype=np.float64)
        act = np.asarray(getattr(vehicles, "active", pos[:, 2] > PARK_Z + 10.0))
        n = int(act.sum())
        if n:
            xy.append(pos[act, :2])
            z.append(pos[act, 2])
            yaw.append(np.asarray(vehicles.yaw, dtype=np.float64)[act])
            v.append(np.asarray(vehicles.speed, dtype=np.float64)[act])
            ln = np.asarray(getattr(vehicles, "length", np.full(len(pos), 4.5)))
            wd = np.asarray(getattr(vehicles, "width", np.full(len(pos), 1.9)))
            hl.append(0.5 * ln[act])
            hw.append(0.5 * wd[act])
    for e in egos or ():
        p = np.asarray(e.position, dtype=np.float64)
        xy.append(p[None, :2])
        z.append(p[2:3])
        yaw.append(np.array([e.yaw]))
        v.append(np.array([e.speed]))
        hl.append(np.array([0.5 * cc.LENGTH]))
        hw.append(np.array([0.5 * cc.WIDTH]))
    if not xy:
        e0 = np.zeros(0)
        return np.zeros((0, 2)), e0, e0, e0, e0, e0
    if len(xy) == 1:
        return xy[0], yaw[0], hl[0], hw[0], v[0], z[0]
    return tuple(np.concatenate(a) for a in (xy, yaw, hl, hw, v, z))


class Pedestrians:
    """Pedestrians walking the walkway graph (see the module docstring).

    Args:
        model, data: the compiled world holding the ``ped_{i}`` mocap bodies.
        road_map: the town (its ``walkways``, ``junctions``, ``crosswalks``).
        names: the pedestrian body names (``add_pedestrian_bodies``).
        config: the ``TrafficConfig`` (only ``allow_jaywalk`` is read, if present).
        allow_jaywalk: chance [0, 1] that a pedestrian leaving a sidewalk walkway
            crosses the road straight ahead instead, outside any crosswalk;
            None = ``config.allow_jaywalk`` or 0.

    Attributes:
        names: body names; n: their number M.
        pos: ``(M, 3)`` feet positions [m]; vel: ``(M, 2)`` velocity [m/s].
        yaw: ``(M,)`` heading [rad]; speed: ``(M,)`` walking speed of each [m/s].
        walkway: ``(M,)`` current walkway id (-1 off the graph or parked).
        s: ``(M,)`` arc length along it [m].
        on_crosswalk: ``(M,)`` between the kerbs of a crossing.
        waiting: ``(M,)`` held at a crossing's kerb this step.
        active: ``(M,)`` placed in the town (False: parked at z = -50).
        radius: footprint radius for other actors [m].

    Raises:
        KeyError: a name that is not a mocap body of the model.
    """

    radius = RADIUS

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        road_map: RoadMap,
        names,
        config=None,
        allow_jaywalk: float | None = None,
    ) -> None:
        self.model, self.data, self.road_map = model, data, road_map
        self.names = tuple(names)
        self.n = m = len(self.names)
        self.name_index = {nm: i for i, nm in enumerate(self.names)}
        mids = []
        for nm in self.names:
            b = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm)
            mid = int(model.body_mocapid[b]) if b >= 0 else -1
            if mid < 0:
                raise KeyError(
                    f"expected a mocap body named {nm!r}: got none; to fix, add the "
                    "bodies with add_pedestrian_bodies before compiling"
                )
            mids.append(mid)
        self._mocap = np.array(mids, dtype=np.int64)
        if allow_jaywalk is None:
            allow_jaywalk = getattr(config, "allow_jaywalk", 0.0)
        if not 0.0 <= float(allow_jaywalk) <= 1.0:
            raise ValueError(f"expected allow_jaywalk in [0, 1]: got {allow_jaywalk!r}")
        self.allow_jaywalk = float(allow_jaywalk)
        self.graph = WalkGraph(road_map) if road_map.walkways else None
        self.pos = np.zeros((m, 3))
        self.pos[:, 2] = PARK_Z
        self.vel = np.zeros((m, 2))
        self.yaw = np.zeros(m)
        self.speed = np.zeros(m)
        self.lateral = np.zeros(m)
        self.walkway = np.full(m, -1, dtype=np.int64)
        self.s = np.zeros(m)
        self.on_crosswalk = np.zeros(m, dtype=bool)
        self.waiting = np.zeros(m, dtype=bool)
        self.active = np.zeros(m, dtype=bool)
        self.free = np.zeros(m, dtype=bool)  # off the graph (action, return, jaywalk)
        self.target = np.zeros((m, 3))  # where a free pedestrian walks to
        self._has_target = np.zeros(m, dtype=bool)
        self._jay = np.zeros(m, dtype=bool)
        self._tw = np.zeros(m, dtype=np.int64)  # walkway and s to rejoin at
        self._ts = np.zeros(m)
        self._dir = np.tile([1.0, 0.0], (m, 1))  # walking direction (K, 2)
        self._rng = np.random.default_rng(0)
        self._write()

    # ------------------------------------------------------------------ episode
    def reset(self, rng: np.random.Generator) -> None:
        """Place every pedestrian on a sidewalk, spread over the town.

        Positions are stratified along the total sidewalk length (one stratum per
        pedestrian, a random point in each, a random direction); speeds and
        lateral offsets are drawn per person. Deterministic for the generator.
        """
        r_place, r_attr, self._rng = rng.spawn(3)
        m, g = self.n, self.graph
        self.free[:] = False
        self._jay[:] = False
        self._has_target[:] = False
        self.waiting[:] = False
        self.vel[:] = 0.0
        if g is None or m == 0 or len(g.sidewalk_ids) == 0:
            self.active[:] = False
            self.walkway[:] = -1
            self._write()
            return
        fwd = g.sidewalk_ids[g.sidewalk_ids % 2 == 0]
        cum = np.concatenate([[0.0], np.cumsum(g.length[fwd])])
        u = (np.arange(m) + r_place.uniform(0.05, 0.95, m)) / m * cum[-1]
        k = np.clip(np.searchsorted(cum, u, side="right") - 1, 0, len(fwd) - 1)
        w, s = fwd[k], u - cum[k]
        flip = r_place.random(m) < 0.5
        self.walkway = np.where(flip, g.twin[w], w)
        self.s = np.where(flip, g.length[w] - s, s)
        self.speed = r_attr.uniform(*SPEED_RANGE, m)
        self.lateral = r_attr.uniform(*LATERAL_RANGE, m)
        self.active[:] = True
        self._pose(np.arange(m), init=True)
        self.vel = self.speed[:, None] * self._dir
        self._write()

    def place(self, i: int, walkway: int, s: float) -> None:
        """Put pedestrian ``i`` on a walkway at arc length ``s`` [m] (for scenarios)."""
        g = self.graph
        if g is None or not 0 <= walkway < g.n:
            raise ValueError(
                f"expected a walkway id in [0, {0 if g is None else g.n}): got "
                f"{walkway!r}"
            )
        self.walkway[i] = walkway
        self.s[i] = float(np.clip(s, 0.0, g.length[walkway]))
        self.free[i] = False
        self.active[i] = True
        if self.speed[i] <= 0.0:
            self.speed[i] = 0.5 * sum(SPEED_RANGE)
        self._pose(np.array([i]), init=True)
        self._write()

    def park(self, i: int) -> None:
        """Take pedestrian ``i`` out of the town (parked at z = -50)."""
        self.active[i] = False
        self.walkway[i] = -1
        self.on_crosswalk[i] = False
        self.vel[i] = 0.0
        self._write()

    # ------------------------------------------------------------------ step
    def step(self, t: float, dt: float, signals, vehicles, egos, actions=None) -> None:
        """Move every pedestrian by one control step and write the mocap poses.

        Args:
            t: simulated time at the start of the step [s] (unused: the script is
                driven by ``dt`` and the signals).
            dt: control period [s].
            signals: the ``SignalController`` (``walk_open (J,)``) or None (every
                crossing open).
            vehicles: NPC vehicles with ``pos (N, 3)``, ``yaw``, ``speed`` and
                optionally ``length``, ``width``, ``active`` (N,) arrays, or None.
            egos: ``VehicleState`` of every ego.
            actions: ``{"ped_i": (vx, vy)}`` world-frame velocities [m/s] that
                override the script for this step (clipped to 2.5 m/s).
        """
        g = self.graph
        if g is None or not self.active.any():
            return
        m = self.n
        old = self.pos.copy()
        drive, vact = self._actions(actions)
        boxes = _obstacle_boxes(vehicles, egos)
        walk_open = None if signals is None else np.asarray(signals.walk_open)
        u = self._rng.random((m, 3))

        # Scripted pedestrians on the graph.
        rows = np.flatnonzero(self.active & ~self.free & ~drive)
        self.waiting[:] = False
        if len(rows):
            self._walk(rows, dt, boxes, walk_open, u[rows])
        # Off the graph: driven by an action, walking back, or jaywalking.
        free = np.flatnonzero(self.active & (self.free | drive))
        if len(free):
            self._free_step(free, drive[free], vact[free], dt, boxes)
        self.vel = np.where(self.active[:, None], (self.pos - old)[:, :2] / dt, 0.0)
        self._write()

    def _actions(self, actions) -> tuple[np.ndarray, np.ndarray]:
        drive = np.zeros(self.n, dtype=bool)
        vact = np.zeros((self.n, 2))
        for name, a in (actions or {}).items():
            i = self.name_index.get(name)
            if i is None or not self.active[i]:
                continue
            v = np.asarray(a, dtype=np.float64).reshape(-1)[:2]
            v = np.where(np.isfinite(v), v, 0.0)
            sp = float(np.hypot(v[0], v[1]))
            if sp > MAX_ACTION_SPEED:
                v = v * (MAX_ACTION_SPEED / sp)
            vact[i], drive[i] = v, True
        if drive.any():
            self.free |= drive
            self._jay &= ~drive
            self.walkway[drive] = -1
            self.on_crosswalk[drive] = False
        return drive, vact

    def _blocked(self, p: np.ndarray, d: np.ndarray, boxes) -> np.ndarray:
        """Which points ``p (K, 3)`` walking along ``d (K, 2)`` must stop.

        True where a vehicle or ego footprint is less than ``STOP_DISTANCE`` ahead
        (within the pedestrian's width) or overlaps the point.
        """
        xy, yaw, hl, hw, _, z = boxes
        out = np.zeros(len(p), dtype=bool)
        if len(xy) == 0:
            return out
        dx = p[:, None, 0] - xy[None, :, 0]  # (K, N)
        dy = p[:, None, 1] - xy[None, :, 1]
        reach = hl + hw + STOP_DISTANCE
        ii, jj = np.nonzero(dx * dx + dy * dy < (reach * reach)[None])
        if len(ii) == 0:
            return out
        dx, dy = dx[ii, jj], dy[ii, jj]
        c, s = np.cos(yaw[jj]), np.sin(yaw[jj])
        lx, ly = c * dx + s * dy, c * dy - s * dx  # in the box frame
        ex = np.minimum(np.maximum(lx, -hl[jj]), hl[jj]) - lx
        ey = np.minimum(np.maximum(ly, -hw[jj]), hw[jj]) - ly
        wx, wy = c * ex - s * ey, s * ex + c * ey  # to the nearest box point, world
        dd = d[ii]
        along = wx * dd[:, 0] + wy * dd[:, 1]
        lat = np.abs(wy * dd[:, 0] - wx * dd[:, 1])
        hit = ((along > 0.0) & (along < STOP_DISTANCE) & (lat < RADIUS + 0.2)) | (
            wx * wx + wy * wy < 1e-6
        )
        hit &= np.abs(p[ii, 2] - z[jj]) < 2.5
        out[ii[hit]] = True
        return out

    def _gap_ok(self, w: np.ndarray, boxes) -> np.ndarray:
        """Gap acceptance at the crossings ``w (K,)``: True where it is clear.

        Clear: no vehicle or ego footprint, stretched ``GAP_TIME`` x speed +
        ``GAP_MARGIN`` ahead when moving, reaches the crosswalk.
        """
        g = self.graph
        xy, yaw, hl, hw, v, z = boxes
        if len(xy) == 0:
            return np.ones(len(w), dtype=bool)
        ext = np.where(v > 0.3, v * GAP_TIME + GAP_MARGIN, 0.3)
        c, s = np.cos(yaw), np.sin(yaw)
        fx = np.stack([hl + ext, hl + ext, -hl, -hl], 1)  # (N, 4) local corners
        fy = np.stack([hw, -hw, hw, -hw], 1)
        cx = xy[:, None, 0] + c[:, None] * fx - s[:, None] * fy
        cy = xy[:, None, 1] + s[:, None] * fx + c[:, None] * fy
        o, uu, box = g.cw_origin[w], g.cw_u[w], g.cw_box[w]  # (K, 2), (K, 2), (K, 4)
        rx = cx[None] - o[:, None, None, 0]  # (K, N, 4)
        ry = cy[None] - o[:, None, None, 1]
        pu = rx * uu[:, None, None, 0] + ry * uu[:, None, None, 1]
        pv = rx * uu[:, None, None, 1] - ry * uu[:, None, None, 0]
        mg = 0.3
        hit = (
            (pu.max(-1) > box[:, None, 0] - mg)
            & (pu.min(-1) < box[:, None, 1] + mg)
            & (pv.max(-1) > box[:, None, 2] - mg)
            & (pv.min(-1) < box[:, None, 3] + mg)
        )
        ze = g.xyz[g.start[w] + 2, 2]
        hit &= np.abs(z[None] - ze[:, None]) < 3.0
        return ~hit.any(1)

    def _walk(self, rows, dt, boxes, walk_open, u) -> None:
        g = self.graph
        w, s = self.walkway[rows].copy(), self.s[rows].copy()
        p, d = self.pos[rows], self._dir[rows]
        ds = self.speed[rows] * dt
        ds = np.where(self._blocked(p, d, boxes), 0.0, ds)
        ds = self._follow(rows, ds, dt)
        gate = g.is_cross[w] & (s <= g.s_wait[w] + 1e-9) & (s + ds > g.s_wait[w])
        if gate.any():
            gi = np.flatnonzero(gate)
            wg = w[gi]
            ok = np.ones(len(gi), dtype=bool)
            sig = g.signalised[wg]
            if walk_open is not None and sig.any():
                ok[sig] = walk_open[g.junction[wg[sig]]]
            if (~sig).any():
                ok[~sig] = self._gap_ok(wg[~sig], boxes)
            hold = gi[~ok]
            ds[hold] = np.maximum(g.s_wait[w[hold]] - s[hold], 0.0)
            self.waiting[rows[hold]] = True
        s = s + ds
        jay = np.zeros(len(rows), dtype=bool)
        for it in range(4):
            over = np.flatnonzero(s > g.length[w])
            if len(over) == 0:
                break
            rem = s[over] - g.length[w[over]]
            if self.allow_jaywalk > 0.0 and it == 0:
                jw = over[(~g.is_cross[w[over]]) & (u[over, 2] < self.allow_jaywalk)]
                jay[jw] = self._start_jaywalk(rows[jw], w[jw])
            pick = self._rng.random((len(over), 2)) if it else u[over, :2]
            w[over] = self._choose(w[over], pick)
            s[over] = rem
        self.walkway[rows], self.s[rows] = w, s
        self._pose(rows[~jay], dt)

    def _follow(self, rows, ds, dt) -> np.ndarray:
        """Slow or stop behind a pedestrian walking the same way just ahead."""
        if len(rows) < 2:
            return ds
        p, d = self.pos[rows], self._dir[rows]
        dx = p[None, :, 0] - p[:, None, 0]  # (K, K) from i to j
        dy = p[None, :, 1] - p[:, None, 1]
        near = (dx * dx + dy * dy) < FOLLOW_GAP * FOLLOW_GAP
        np.fill_diagonal(near, False)
        ii, jj = np.nonzero(near)
        if len(ii) == 0:
            return ds
        along = dx[ii, jj] * d[ii, 0] + dy[ii, jj] * d[ii, 1]
        lat = np.abs(d[ii, 0] * dy[ii, jj] - d[ii, 1] * dx[ii, jj])
        same = d[ii, 0] * d[jj, 0] + d[ii, 1] * d[jj, 1] > 0.5
        lead = (along > 1e-3) & (lat < SAME_LANE) & same
        lead &= np.abs(p[jj, 2] - p[ii, 2]) < 1.0
        if not lead.any():
            return ds
        ii, jj, along = ii[lead], jj[lead], along[lead]
        # two converging walkers that both see the other ahead: the lower index goes
        mat = np.zeros((len(rows), len(rows)), dtype=bool)
        mat[ii, jj] = True
        keep = ~(mat[jj, ii] & (ii < jj))
        ii, jj, along = ii[keep], jj[keep], along[keep]
        vj = np.hypot(self.vel[rows[jj], 0], self.vel[rows[jj], 1])
        cap = np.full(len(rows), np.inf)
        np.minimum.at(cap, ii, np.where(along < STOP_GAP, 0.0, vj * dt))
        return np.minimum(ds, cap)

    def _choose(self, w: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Random successors of walkways ``w`` (``u``: ``(K, 2)`` uniforms)."""
        g = self.graph
        succ = g.succ[w]
        other = (succ >= 0) & (succ != g.twin[w][:, None])
        n_o = other.sum(1)
        k = np.minimum((u[:, 1] * np.maximum(n_o, 1)).astype(np.int64), n_o - 1)
        col = np.argmax(np.cumsum(other, 1) > k[:, None], axis=1)
        back = (n_o == 0) | (u[:, 0] < P_UTURN)
        return np.where(back, g.twin[w], succ[np.arange(len(w)), col])

    def _pose(self, rows, dt: float | None = None, init: bool = False) -> None:
        """Positions and headings of scripted pedestrians from (walkway, s)."""
        if len(rows) == 0:
            return
        g = self.graph
        w, s = self.walkway[rows], self.s[rows]
        i, f, xyz, d = g.locate(w, s)
        f1 = f[:, None]
        r = g.vright[i] * (1.0 - f1) + g.vright[i + 1] * f1
        r /= np.sqrt((r * r).sum(1, keepdims=True)) + 1e-12
        ramp = np.minimum(s - g.off_a[w], g.off_b[w] - s) * (1.0 / OFFSET_RAMP)
        ramp = np.minimum(np.maximum(ramp, 0.0), 1.0)
        xyz[:, :2] += r * (g.room[w] * self.lateral[rows] * ramp)[:, None]
        h = np.arctan2(d[:, 1], d[:, 0])
        if init or dt is None:
            self.yaw[rows] = h
        else:
            lim = TURN_RATE * dt
            turn = np.minimum(np.maximum(_wrap(h - self.yaw[rows]), -lim), lim)
            self.yaw[rows] = _wrap(self.yaw[rows] + turn)
        self.pos[rows] = xyz
        self._dir[rows] = d
        self.on_crosswalk[rows] = g.is_cross[w] & (s > g.s_wait[w]) & (s < g.s_exit[w])

    def _free_step(self, rows, drive, vact, dt, boxes) -> None:
        """Pedestrians off the graph: follow actions, else walk back (or across)."""
        g = self.graph
        jay = self._jay[rows]
        p = self.pos[rows]
        # driven: integrate the commanded velocity
        dr = np.flatnonzero(drive)
        if len(dr):
            v = vact[dr]
            self.pos[rows[dr], :2] += v * dt
            moving = np.hypot(v[:, 0], v[:, 1]) > 0.05
            yaw = np.arctan2(v[:, 1], v[:, 0])
            self.yaw[rows[dr]] = np.where(moving, yaw, self.yaw[rows[dr]])
            self._dir[rows[dr]] = np.stack(
                [np.cos(self.yaw[rows[dr]]), np.sin(self.yaw[rows[dr]])], 1
            )
            self._has_target[rows[dr]] = False
        back = np.flatnonzero(~drive)
        if len(back) == 0:
            return
        br = rows[back]
        need = br[~self._has_target[br] & ~jay[back]]
        if len(need):  # nearest sidewalk point to rejoin
            tw, ts = g.nearest_sidewalk(self.pos[need, :2])
            _, _, xyz, _ = g.locate(tw, ts)
            self._tw[need], self._ts[need] = tw, ts
            self.target[need] = xyz
            self._has_target[need] = True
        vec = self.target[br] - self.pos[br]
        dist = np.hypot(vec[:, 0], vec[:, 1])
        d = vec[:, :2] / np.maximum(dist, 1e-9)[:, None]
        step = self.speed[br] * dt
        step = np.where(self._blocked(p[back], d, boxes), 0.0, step)
        arrive = dist <= np.maximum(step, REJOIN_TOL)
        frac = np.where(arrive, 1.0, step / np.maximum(dist, 1e-9))
        self.pos[br] += vec * frac[:, None]
        moving = dist > 1e-3
        h = np.arctan2(d[:, 1], d[:, 0])
        turn = np.clip(_wrap(h - self.yaw[br]), -TURN_RATE * dt, TURN_RATE * dt)
        self.yaw[br] = np.where(moving, _wrap(self.yaw[br] + turn), self.yaw[br])
        self._dir[br] = np.where(moving[:, None], d, self._dir[br])
        done = br[arrive]
        if len(done):
            was_jay = self._jay[done]
            self._jay[done] = False
            self._has_target[done] = False
            rejoin = done[~was_jay]  # jaywalkers first look for their new sidewalk
            self.free[rejoin] = False
            self.walkway[rejoin] = self._tw[rejoin]
            self.s[rejoin] = self._ts[rejoin]

    # ------------------------------------------------------------------ jaywalk
    def _start_jaywalk(self, rows: np.ndarray, w: np.ndarray) -> np.ndarray:
        """Send pedestrians straight across the road; ``(K,)`` True where started."""
        target, ok = self.graph.across(w, self.road_map)
        r = rows[ok]
        self.free[r] = True
        self._jay[r] = True
        self._has_target[r] = True
        self.target[r] = target[ok]
        self.walkway[r] = -1
        self.on_crosswalk[r] = False
        return ok

    # ------------------------------------------------------------------ mocap
    def _write(self) -> None:
        pos = self.pos.copy()
        pos[~self.active, 2] = PARK_Z
        if not self.active.all():
            self.pos[~self.active, 2] = PARK_Z
        self.data.mocap_pos[self._mocap] = pos
        half = 0.5 * self.yaw
        q = np.zeros((self.n, 4))
        q[:, 0], q[:, 3] = np.cos(half), np.sin(half)
        self.data.mocap_quat[self._mocap] = q
