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

Cost (Town05, 40 pedestrians, 120 vehicles: ~0.1 ms a step on one core): every
step a few dozen 1-D numpy calls over all pedestrians (poses from the flat pose
pieces of ``WalkGraph.seg_tab``, kerb gates, walkway ends); who may stop for whom
comes from candidate pairs (``_Candidates``, one distance matrix, kept until a
pedestrian moved ``PED_MARGIN`` or an obstacle ``OBSTACLE_MARGIN``); stopping and
queueing are decided every ``DECISION_INTERVAL`` (staggered, held in between),
gaps at unsignalised crossings with the stop decisions (a pedestrian waits at
the kerb until then), headings turn every ``TURN_INTERVAL``.
"""

from __future__ import annotations

import mujoco
import numpy as np
from dm_control import mjcf

from sim import car_constants as cc
from sim.traffic.walkgraph import (
    SEG_CUM,
    SEG_DIR,
    SEG_DP,
    SEG_DR,
    SEG_DRR,
    SEG_HEADING,
    SEG_INV,
    SEG_P0,
    SEG_R0,
    SEG_RR0,
    WALK_BASE,
    WALK_GATE_LO,
    WALK_LENGTH,
    WALK_S_EXIT,
    WALK_S_WAIT,
    WalkGraph,
)
from worlds import semantics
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
P_UTURN = 0.05  # chance to turn back at a walkway end with other ways on
TURN_RATE = 6.0  # [rad/s] yaw follows the walking direction this fast
REJOIN_TOL = 0.1  # [m]
# Interaction candidates are recomputed once a pedestrian moved this much or an
# obstacle (vehicle, ego) this much (see ``_Candidates``).
PED_MARGIN = 1.5  # [m]
OBSTACLE_MARGIN = 10.0  # [m]
# [s] stopping for vehicles and queueing are decided this often (a pedestrian
# walks at most 0.32 m on an old decision), headings turn this often; every step
# for steps this long or longer.
DECISION_INTERVAL = 0.2
TURN_INTERVAL = 0.1
# A stop needs the nearest footprint point within this of the feet [m].
_HIT_REACH = float(np.hypot(STOP_DISTANCE, RADIUS + 0.2)) + 1e-3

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
            name=f"ped_{i}_torso",  # named: PyMJCF names unnamed ones quadratically
            type="capsule",
            fromto=[0.0, 0.0, r, 0.0, 0.0, BODY_HEIGHT - r],
            size=[r],
            rgba=CLOTHES[int(cloth[i])],
            **common,
        )
        body.add(
            "geom",
            name=f"ped_{i}_head",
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


def _wrap_(a: np.ndarray) -> np.ndarray:
    """``_wrap`` in place (``a`` is a float array)."""
    a += np.pi
    np.remainder(a, 2.0 * np.pi, out=a)
    a -= np.pi
    return a


class _Obstacles:
    """This step's vehicles then egos, each array built on first use.

    ``pos() (Q, 3)``, ``yaw() (Q,)``, ``active() (Q,)`` (None: all), ``speed()
    (Q,)``: views of the vehicle arrays when there is no ego, else ``buf``'s
    arrays filled in.
    """

    __slots__ = (
        "vehicles", "egos", "n", "nv", "_buf", "_pos", "_yaw", "_act", "_speed",
    )  # fmt: skip

    def __init__(self, vehicles, egos, buf: dict) -> None:
        self.vehicles, self.egos, self._buf = vehicles, egos or (), buf
        vp = getattr(vehicles, "pos", None) if vehicles is not None else None
        self.nv = 0 if vp is None else len(vp)
        self.n = self.nv + len(self.egos)
        self._pos = self._yaw = self._act = self._speed = None

    def _fill(self, key: str, shape: tuple, vals, ego_vals) -> np.ndarray:
        """``vals`` (vehicles) then ``ego_vals`` in ``buf[key]``."""
        b = self._buf.get(key)
        if b is None or b.shape != shape:
            b = self._buf[key] = np.zeros(shape, dtype=np.asarray(ego_vals[0]).dtype)
        if self.nv:
            b[: self.nv] = vals
        for k, e in enumerate(ego_vals):
            b[self.nv + k] = e
        return b

    def pos(self) -> np.ndarray:
        if self._pos is None:
            vp = None
            if self.nv:
                vp = np.asarray(self.vehicles.pos, dtype=np.float64)
            if not self.egos:
                self._pos = vp if self.nv else np.zeros((0, 3))
            else:
                ego = [np.asarray(e.position, dtype=np.float64) for e in self.egos]
                self._pos = self._fill("pos", (self.n, 3), vp, ego)
        return self._pos

    def yaw(self) -> np.ndarray:
        if self._yaw is None:
            vy = None
            if self.nv:
                vy = np.asarray(self.vehicles.yaw, dtype=np.float64)
            if not self.egos:
                self._yaw = vy if self.nv else np.zeros(0)
            else:
                ego = [float(e.yaw) for e in self.egos]
                self._yaw = self._fill("yaw", (self.n,), vy, np.array(ego))
        return self._yaw

    def active(self) -> np.ndarray | None:
        if self._act is None and self.nv:
            act = getattr(self.vehicles, "active", None)
            if act is None:
                act = self.pos()[: self.nv, 2] > PARK_Z + 10.0
            act = np.asarray(act, dtype=bool)
            if self.egos:
                act = self._fill("act", (self.n,), act, np.ones(len(self.egos), bool))
            self._act = act
        return self._act

    def speed(self) -> np.ndarray:
        """``(Q,)`` forward speeds [m/s]."""
        if self._speed is None:
            sp = [np.array([e.speed for e in self.egos], dtype=np.float64)]
            if self.nv:
                sp.insert(0, np.asarray(self.vehicles.speed, dtype=np.float64))
            self._speed = np.concatenate(sp)
        return self._speed


class _Candidates:
    """Pairs that may interact before anybody moves more than the margins.

    Pedestrian pairs closer than ``FOLLOW_GAP + 2 PED_MARGIN`` and pedestrian -
    obstacle pairs closer than the footprint's circumradius ``+ _HIT_REACH +
    PED_MARGIN + OBSTACLE_MARGIN`` when computed: a superset of the pairs that can
    queue or stop while no pedestrian moved more than ``PED_MARGIN`` and no
    obstacle more than ``OBSTACLE_MARGIN`` since (``valid``, checked every step).
    Inactive obstacles are kept (they may come back where they are).
    """

    __slots__ = (
        "vehicles", "length", "width", "q", "hl", "hw", "thr2",
        "snap_p", "snap_o", "dp", "do", "pi", "pj", "vi", "vj", "vhl", "vhw",
        "vlim_l", "vlim_w",
    )  # fmt: skip

    def __init__(self, peds: Pedestrians, ob: _Obstacles) -> None:
        v = ob.vehicles
        self.vehicles = v
        self.length = getattr(v, "length", None)
        self.width = getattr(v, "width", None)
        self.q = q = ob.n
        nv = q - (len(ob.egos) if ob.egos else 0)
        hl, hw = np.full(q, 0.5 * cc.LENGTH), np.full(q, 0.5 * cc.WIDTH)
        if nv:
            hl[:nv] = 0.5 * np.broadcast_to(
                np.asarray(4.5 if self.length is None else self.length), (nv,)
            )
            hw[:nv] = 0.5 * np.broadcast_to(
                np.asarray(1.9 if self.width is None else self.width), (nv,)
            )
        self.hl, self.hw = hl, hw
        reach = np.hypot(hl, hw) + _HIT_REACH
        m = peds.n
        self.thr2 = np.concatenate(
            [
                np.full(m, (FOLLOW_GAP + 2.0 * PED_MARGIN) ** 2),
                (reach + PED_MARGIN + OBSTACLE_MARGIN) ** 2,
            ]
        )
        self.dp, self.do = np.zeros((m, 2)), np.zeros((q, 2))
        self.refresh(peds, ob)

    def same_obstacles(self, ob: _Obstacles) -> bool:
        """The same obstacle set (object, count, sizes) as at construction."""
        v = ob.vehicles
        return (
            v is self.vehicles
            and ob.n == self.q
            and getattr(v, "length", None) is self.length
            and getattr(v, "width", None) is self.width
        )

    def valid(self, peds: Pedestrians, ob: _Obstacles, obstacles: bool) -> bool:
        """Still a superset: nobody moved too far since ``refresh``.

        The obstacles are only checked if ``obstacles`` (for their pairs).
        """
        dp = np.subtract(peds.pos[:, :2], self.snap_p, out=self.dp)
        dp *= dp
        if (dp[:, 0] + dp[:, 1]).max(initial=0.0) > PED_MARGIN * PED_MARGIN:
            return False
        if obstacles and self.q:
            do = np.subtract(ob.pos()[:, :2], self.snap_o, out=self.do)
            do *= do
            if (do[:, 0] + do[:, 1]).max() > OBSTACLE_MARGIN * OBSTACLE_MARGIN:
                return False
        return True

    def refresh(self, peds: Pedestrians, ob: _Obstacles) -> None:
        """Recompute the pairs from the current positions (one distance matrix)."""
        m = peds.n
        self.snap_p = peds.pos[:, :2].copy()
        self.snap_o = ob.pos()[:, :2].copy()
        allxy = np.concatenate([self.snap_p, self.snap_o])  # (M + Q, 2)
        d2 = np.subtract.outer(self.snap_p[:, 0], allxy[:, 0])
        d2 *= d2
        dy = np.subtract.outer(self.snap_p[:, 1], allxy[:, 1])
        dy *= dy
        d2 += dy
        k = (d2 < self.thr2).ravel().nonzero()[0]
        ii = k // (m + self.q)
        jj = k - ii * (m + self.q)
        ped = jj < m
        sel = ped & (ii != jj)
        self.pi, self.pj = ii[sel], jj[sel]
        sel = ~ped
        self.vi, self.vj = ii[sel], jj[sel] - m
        self.vhl, self.vhw = self.hl[self.vj], self.hw[self.vj]
        self.vlim_l = self.vhl + _HIT_REACH
        self.vlim_w = self.vhw + _HIT_REACH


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
        self.on_place = None  # callable(i) after place(i) (Traffic's collision cull)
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
        # step buffers
        self._old = np.zeros((m, 3))
        self._quat = np.zeros((m, 4))
        self._half = np.zeros(m)
        self._mat = np.zeros((m, m), dtype=bool)
        self._cand: _Candidates | None = None
        self._tick = 0  # steps since reset (decision schedule)
        self._periods: dict = {}  # dt -> steps per decision, per heading turn
        self._turned = False
        self._blk: np.ndarray | None = None  # held decisions, (M,) each
        self._cap: np.ndarray | None = None
        self._obuf: dict = {}
        nj = len(road_map.junctions)
        self._walk_open = np.ones(nj + 1, dtype=bool)  # + "no signal" (always)
        ok = m > 0 and bool(np.all(np.diff(self._mocap) == 1))
        a = int(self._mocap[0]) if m else 0
        self._mpos = data.mocap_pos[a : a + m] if ok else None
        self._mquat = data.mocap_quat[a : a + m] if ok else None
        if self._mquat is not None:
            self._mquat[:, 1:3] = 0.0  # turns about z only: x, y stay 0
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
        self._cand = None
        self._tick, self._blk, self._cap = 0, None, None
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
        self._cand = None
        self.walkway[i] = walkway
        self.s[i] = float(np.clip(s, 0.0, g.length[walkway]))
        self.free[i] = False
        self.active[i] = True
        if self.speed[i] <= 0.0:
            self.speed[i] = 0.5 * sum(SPEED_RANGE)
        self._pose(np.array([i]), init=True)
        self._write()
        if self.on_place is not None:
            self.on_place(i)

    def park(self, i: int) -> None:
        """Take pedestrian ``i`` out of the town (parked at z = -50)."""
        self._cand = None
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
        m = self.n
        n_act = np.count_nonzero(self.active)
        if self.graph is None or n_act == 0:
            return
        np.copyto(self._old, self.pos)
        self._turned = False  # any heading changed (quaternions to write)
        drive, vact = self._actions(actions) if actions else (None, None)
        ob = _Obstacles(vehicles, egos, self._obuf)
        self.waiting[:] = False
        # Scripted pedestrians on the graph (a slice when that is all of them).
        n_free = np.count_nonzero(self.free)
        if n_act == m and n_free == 0 and drive is None:
            self._walk(slice(None), None, dt, ob, signals)
        else:
            mask = self.active & ~self.free
            if drive is not None:
                mask &= ~drive
            rows = mask.nonzero()[0]
            if len(rows):
                self._walk(rows, mask, dt, ob, signals)
            # Off the graph: driven by an action, walking back, or jaywalking.
            fm = self.active & ~mask
            free = fm.nonzero()[0]
            if len(free):
                if drive is None:
                    drive, vact = np.zeros(m, dtype=bool), np.zeros((m, 2))
                self._free_step(free, drive[free], vact[free], dt, ob)
                self._turned = True
        vel = np.subtract(self.pos[:, :2], self._old[:, :2], out=self.vel)
        vel /= dt
        if n_act < m:
            vel[~self.active] = 0.0
        self._write(n_act == m, self._turned)

    def _walk(self, rows, mask, dt: float, ob: _Obstacles, signals) -> None:
        """Scripted pedestrians ``rows`` (slice or indices; ``mask (M,)`` or None)."""
        g = self.graph
        w = self.walkway[rows]  # a view for a slice: copied before it changes
        s = self.s[rows]
        wt = g.walk_tab.take(w, 0)
        ds = self.speed[rows] * dt
        # Stopping for vehicles and queueing are decided every DECISION_INTERVAL,
        # staggered (half an interval apart), and hold until decided again; the
        # headings (visual only) turn every TURN_INTERVAL.
        period, tp = self._periods.get(dt) or self._periods.setdefault(
            dt,
            (
                max(1, int(round(DECISION_INTERVAL / dt))),
                max(1, int(round(TURN_INTERVAL / dt))),
            ),
        )
        tick = self._tick = self._tick + 1
        first = tick == 1
        phase = tick % period
        judge_gaps = phase == 0 or first
        if judge_gaps:
            self._blk = self._blocked_pairs(ob)
        if phase == period // 2 or first:
            self._cap = self._follow_cap(mask, dt, ob)
        turn_dt = tp * dt if tick % tp == 0 or first else None
        if self._blk is not None:
            ds[self._blk[rows]] = 0.0
        if self._cap is not None:
            np.minimum(ds, self._cap[rows], out=ds)
        s_new = s + ds
        gate = s <= wt[:, WALK_GATE_LO]
        gate &= s_new > wt[:, WALK_S_WAIT]
        if np.count_nonzero(gate):
            wo = self._walk_open
            if signals is not None:
                wo[:-1] = signals.walk_open
            ok = wo.take(g.walk_junction.take(w))  # True but at closed signals
            un = gate & g.unsignalised.take(w)
            if np.count_nonzero(un):  # gaps: judged with the stop decisions
                ui = un.nonzero()[0]
                ok[ui] = self._gap_ok(w[ui], ob) if judge_gaps else False
            hold = gate & ~ok
            if np.count_nonzero(hold):
                hv = wt[:, WALK_S_WAIT] - s
                np.copyto(ds, np.maximum(hv, 0.0, out=hv), where=hold)
                self.waiting[rows] = hold
                s_new = s + ds
        s = s_new
        jay = None
        if np.count_nonzero(s > wt[:, WALK_LENGTH]):
            w = w.copy()
            jay = np.zeros(len(s), dtype=bool)
            idx = self._idx(rows)
            for it in range(4):
                over = (s > g.length[w]).nonzero()[0]
                if len(over) == 0:
                    break
                rem = s[over] - g.length[w[over]]
                u = self._rng.random((len(over), 3))
                if self.allow_jaywalk > 0.0 and it == 0:
                    cross = g.is_cross[w[over]]
                    jw = over[~cross & (u[:, 2] < self.allow_jaywalk)]
                    jay[jw] = self._start_jaywalk(idx[jw], w[jw])
                w[over] = self._choose(w[over], u[:, :2])
                s[over] = rem
            wt = None
            self.walkway[rows] = w
        self.s[rows] = s
        if jay is not None and jay.any():
            self.walkway[idx[jay]] = -1  # jaywalkers are off the graph
            self._pose(idx[~jay], turn_dt)
        else:
            self._pose(rows, turn_dt, w=w, s=s, wt=wt)
        self._turned |= turn_dt is not None

    def _idx(self, rows) -> np.ndarray:
        """Indices of ``rows`` (a slice of everybody or indices)."""
        return np.arange(self.n) if isinstance(rows, slice) else rows

    def _blocked_pairs(self, ob: _Obstacles, dirs=None) -> np.ndarray | None:
        """Who must stop for a vehicle or ego: ``(M,)`` bool, or None for nobody.

        True where a footprint is less than ``STOP_DISTANCE`` ahead (along
        ``dirs (M, 2)``, default the walking directions, within the pedestrian's
        width) or overlaps the feet; only candidate pairs are tested, all of them
        once one is within ``_HIT_REACH`` of its footprint's box.
        """
        c = self._pairs(ob, True)
        if len(c.vi) == 0:
            return None
        rel = self.pos.take(c.vi, 0)
        rel -= ob.pos().take(c.vj, 0)  # (K, 3) from the obstacle
        dx, dy = rel[:, 0], rel[:, 1]
        yaw = ob.yaw().take(c.vj)
        co, si = np.cos(yaw), np.sin(yaw)
        lx = co * dx
        lx += si * dy  # in the box frame
        ly = co * dy
        ly -= si * dx
        near = np.abs(lx) < c.vlim_l
        near &= np.abs(ly) < c.vlim_w
        if not np.count_nonzero(near):
            return None
        hl, hw = c.vhl, c.vhw
        ex = np.minimum(np.maximum(lx, -hl), hl)
        ex -= lx
        ey = np.minimum(np.maximum(ly, -hw), hw)
        ey -= ly
        wx = co * ex
        wx -= si * ey  # to the nearest box point, world frame
        wy = si * ex
        wy += co * ey
        d = (self._dir if dirs is None else dirs).take(c.vi, 0)
        d0, d1 = d[:, 0], d[:, 1]
        along = wx * d0
        along += wy * d1
        lat = wy * d0
        lat -= wx * d1
        hit = along > 0.0
        hit &= along < STOP_DISTANCE
        hit &= np.abs(lat, out=lat) < RADIUS + 0.2
        wx *= wx
        wy *= wy
        wx += wy
        hit |= wx < 1e-6
        hit &= near
        hit &= np.abs(rel[:, 2]) < 2.5
        act = ob.active()
        if act is not None:
            hit &= act.take(c.vj)
        if not np.count_nonzero(hit):
            return None
        out = np.zeros(self.n, dtype=bool)
        out[c.vi[hit]] = True
        return out

    def _pairs(self, ob: _Obstacles, obstacles: bool) -> _Candidates:
        """The candidate pairs, valid for this step (``obstacles``: those too)."""
        c = self._cand
        if c is None or not c.same_obstacles(ob):
            c = self._cand = _Candidates(self, ob)
        elif not c.valid(self, ob, obstacles):
            c.refresh(self, ob)
        return c

    def _follow_cap(self, mask, dt: float, ob: _Obstacles) -> np.ndarray | None:
        """Largest step [m] behind a pedestrian walking the same way just ahead.

        ``(M,)``, inf where free, or None for nobody; among the scripted ``mask``
        (None: everybody).
        """
        c = self._pairs(ob, False)
        if len(c.pi) == 0:
            return None
        p = self.pos
        rel = p.take(c.pj, 0)
        rel -= p.take(c.pi, 0)  # (K, 3) from i to j
        dx, dy = rel[:, 0], rel[:, 1]
        d2 = dx * dx
        d2 += dy * dy
        near = d2 < FOLLOW_GAP * FOLLOW_GAP
        if mask is not None:
            near &= mask.take(c.pi)
            near &= mask.take(c.pj)
        if not np.count_nonzero(near):
            return None
        di, dj = self._dir.take(c.pi, 0), self._dir.take(c.pj, 0)
        along = dx * di[:, 0]
        along += dy * di[:, 1]
        lat = di[:, 0] * dy
        lat -= di[:, 1] * dx
        same = di[:, 0] * dj[:, 0]
        same += di[:, 1] * dj[:, 1]
        near &= along > 1e-3
        near &= np.abs(lat, out=lat) < SAME_LANE
        near &= same > 0.5
        near &= np.abs(rel[:, 2]) < 1.0
        k = near.nonzero()[0]
        if len(k) == 0:
            return None
        ii, jj, along = c.pi.take(k), c.pj.take(k), along.take(k)
        if len(k) > 1:
            # converging walkers that both see the other ahead: the lower index goes
            mat = self._mat
            mat[ii, jj] = True
            keep = ~(mat[jj, ii] & (ii < jj))
            mat[ii, jj] = False
            ii, jj, along = ii[keep], jj[keep], along[keep]
        v = self.vel.take(jj, 0)
        vj = np.hypot(v[:, 0], v[:, 1])
        vj *= dt
        vj[along < STOP_GAP] = 0.0
        cap = np.full(self.n, np.inf)
        np.minimum.at(cap, ii, vj)
        return cap

    def _actions(self, actions) -> tuple[np.ndarray | None, np.ndarray | None]:
        """Drive mask ``(M,)`` and velocities ``(M, 2)``; None, None: no action."""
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
        if not drive.any():
            return None, None
        self.free |= drive
        self._jay &= ~drive
        self.walkway[drive] = -1
        self.on_crosswalk[drive] = False
        return drive, vact

    def _gap_ok(self, w: np.ndarray, ob: _Obstacles) -> np.ndarray:
        """Gap acceptance at the crossings ``w (K,)``: True where it is clear.

        Clear: no vehicle or ego footprint, stretched ``GAP_TIME`` x speed +
        ``GAP_MARGIN`` ahead when moving, reaches the crosswalk (its box in the
        crosswalk's frame, grown by 0.3 m). Only obstacles whose centre is close
        enough for that are tested.
        """
        g, c = self.graph, self._cand
        if ob.n == 0:
            return np.ones(len(w), dtype=bool)
        pos, v = ob.pos(), ob.speed()
        ext = v * GAP_TIME
        ext += GAP_MARGIN
        ext[v <= 0.3] = 0.3
        # The stretched box lies within hl + hw + ext of the centre, its
        # crosswalk-frame bounding box within sqrt(2) times that.
        rr = ext + c.hl
        rr += c.hw
        rr = rr[None] * np.sqrt(2.0) + g.cw_radius[w][:, None]  # (K, Q)
        dx = pos[None, :, 0] - g.cw_centre[w, 0][:, None]
        dy = pos[None, :, 1] - g.cw_centre[w, 1][:, None]
        near = dx * dx + dy * dy < rr * rr
        near &= np.abs(pos[None, :, 2] - g.cw_z[w][:, None]) < 3.0
        act = ob.active()
        if act is not None:
            near &= act[None]
        j = near.any(0).nonzero()[0]
        if len(j) == 0:
            return np.ones(len(w), dtype=bool)
        xy, hl, hw, ext, yaw = pos[j, :2], c.hl[j], c.hw[j], ext[j], ob.yaw()[j]
        co, si = np.cos(yaw), np.sin(yaw)
        fx = np.stack([hl + ext, hl + ext, -hl, -hl], 1)  # (N, 4) local corners
        fy = np.stack([hw, -hw, hw, -hw], 1)
        cx = xy[:, None, 0] + co[:, None] * fx - si[:, None] * fy
        cy = xy[:, None, 1] + si[:, None] * fx + co[:, None] * fy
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
        hit &= near[:, j]
        return ~hit.any(1)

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

    def _pose(self, rows, dt=None, init=False, w=None, s=None, wt=None) -> None:
        """Positions and headings of scripted pedestrians from (walkway, s).

        ``rows``: a slice or indices; ``w``, ``s``, ``wt`` (their walkways, arc
        lengths and ``walk_tab`` rows) when the caller has them; ``dt``: the
        time the heading turns for (None: no turn, ``init``: snap to the path).
        From the pose pieces of ``WalkGraph.seg_tab``, one column at a time (1-D
        numpy calls are the cheapest at a few dozen rows).
        """
        if not isinstance(rows, slice) and len(rows) == 0:
            return
        g = self.graph
        if w is None:
            w, s = self.walkway[rows], self.s[rows]
        if wt is None:
            wt = g.walk_tab.take(w, 0)
        k = g.seg_glob.searchsorted(wt[:, WALK_BASE] + s, side="right")
        seg = g.seg_tab.take(k, 0)
        f = s - seg[:, SEG_CUM]  # the piece holds s: f in [0, 1]
        f *= seg[:, SEG_INV]
        off = seg[:, SEG_DRR] * f
        off += seg[:, SEG_RR0]
        off *= self.lateral[rows]
        full = isinstance(rows, slice)
        pos = self.pos
        for c in range(3):
            x = np.multiply(seg[:, SEG_DP + c], f, out=pos[:, c] if full else None)
            x += seg[:, SEG_P0 + c]
            if c < 2:
                r = seg[:, SEG_DR + c] * f
                r += seg[:, SEG_R0 + c]
                r *= off
                x += r
            if not full:
                pos[rows, c] = x
        hd = seg[:, SEG_HEADING]
        if init:
            self.yaw[rows] = hd
        elif dt is not None:
            self._turn(rows, hd, dt)
        self._dir[rows, 0] = seg[:, SEG_DIR]
        self._dir[rows, 1] = seg[:, SEG_DIR + 1]
        oc = s > wt[:, WALK_S_WAIT]
        oc &= s < wt[:, WALK_S_EXIT]
        self.on_crosswalk[rows] = oc

    def _turn(self, rows, hd: np.ndarray, dt: float) -> None:
        """Turn the headings of ``rows`` towards ``hd`` for ``dt`` [s]."""
        lim = TURN_RATE * dt
        yaw = self.yaw[rows]
        turn = _wrap_(hd - yaw)
        np.minimum(np.maximum(turn, -lim, out=turn), lim, out=turn)
        turn += yaw
        self.yaw[rows] = _wrap_(turn)

    def _free_step(self, rows, drive, vact, dt, ob: _Obstacles) -> None:
        """Pedestrians off the graph: follow actions, else walk back (or across)."""
        g = self.graph
        jay = self._jay[rows]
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
        dirs = self._dir.copy()
        dirs[br] = d
        blk = self._blocked_pairs(ob, dirs)
        if blk is not None:
            step[blk[br]] = 0.0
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
    def _write(self, all_active: bool = False, quat: bool = True) -> None:
        """Write ``pos`` (parked ones at z = -50) and ``yaw`` to the mocap bodies.

        ``quat``: False when no heading changed (the quaternions are kept).
        """
        if not all_active:
            self.pos[~self.active, 2] = PARK_Z
        if self._mpos is not None:
            self._mpos[:] = self.pos
        else:
            self.data.mocap_pos[self._mocap] = self.pos
        if not quat:
            return
        q = self._mquat if self._mquat is not None else self._quat
        half = np.multiply(self.yaw, 0.5, out=self._half)
        np.cos(half, out=q[:, 0])  # about z: (cos, 0, 0, sin) of the half angle
        np.sin(half, out=q[:, 3])
        if self._mquat is None:
            self.data.mocap_quat[self._mocap] = q
