"""``Pedestrians``: mocap walkers on the road map's walkway graph.

``Pedestrians`` moves every pedestrian each time it is stepped, in numpy over all
of them:

1. obstacles: a pedestrian stops while a vehicle or an ego is less than
   ``STOP_DISTANCE`` in front of it, and follows (at most at the speed of) a
   pedestrian walking the same way less than ``FOLLOW_GAP`` ahead in its lane
   (``behaviour``; the pairs come from ``neighbours``);
2. crossings: at the kerb of a crosswalk a pedestrian waits for the walk phase
   (``signals.walk_open``) at signalised junctions, or for a gap elsewhere
   (``behaviour.gap_ok``). Once off the kerb it finishes the crossing;
3. walking: ``s += speed x dt`` along the walkway, at the end a seeded random
   successor (``behaviour.choose``); the pose is the walkway point plus a
   per-person lateral offset (``poses``);
4. props: around a static prop on the sidewalk (``set_props``) a walker steps
   sideways, or waits where there is no way around (``props``);
5. overrides: ``actions["ped_i"] = (vx, vy)`` drives a pedestrian off the graph for
   that step (world-frame velocity, clipped to ``MAX_ACTION_SPEED``); without an
   action it walks back to the nearest walkway point and resumes its script. The
   same off-graph mode carries jaywalkers (``allow_jaywalk``, off by default);
6. stand-offs: a walker stopped ``TURN_BACK_TIME`` for a vehicle or ego (one that
   in turn waits for it: face to face on a crossing) turns back, in the same
   off-graph mode: it walks ``TURN_BACK_STEP`` back onto its walkway's twin
   (the reverse direction) and goes on from there.

Unused bodies park at ``PARK_Z``.

Cost (Town05, 40 pedestrians, 120 vehicles: ~0.1 ms a step on one core): every
step a few dozen 1-D numpy calls over all pedestrians (poses from the flat pose
pieces of ``WalkGraph.seg_tab``, kerb gates, walkway ends); who may stop for whom
comes from candidate pairs (``neighbours.Candidates``, one distance matrix, kept
until a pedestrian moved ``PED_MARGIN`` or an obstacle ``OBSTACLE_MARGIN``);
stopping and queueing are decided every ``DECISION_INTERVAL`` (staggered, held in
between), gaps at unsignalised crossings with the stop decisions (a pedestrian
waits at the kerb until then), headings turn every ``TURN_INTERVAL``.
"""

from __future__ import annotations

import mujoco
import numpy as np

from sim.traffic.actors import PARK_Z
from sim.traffic.pedestrians.behaviour import blocked, choose, follow_cap, gap_ok
from sim.traffic.pedestrians.neighbours import Candidates, Obstacles
from sim.traffic.pedestrians.params import (
    DECISION_INTERVAL,
    LATERAL_RANGE,
    MAX_ACTION_SPEED,
    RADIUS,
    REJOIN_TOL,
    SPEED_RANGE,
    TURN_BACK_STEP,
    TURN_BACK_TIME,
    TURN_INTERVAL,
    TURN_RATE,
)
from sim.traffic.pedestrians.poses import MocapWriter, pose, wrap
from sim.traffic.pedestrians.props import PropBlocks
from sim.traffic.walkgraph import (
    WALK_GATE_LO,
    WALK_LENGTH,
    WALK_S_WAIT,
    WalkGraph,
)
from worlds.roadmap import RoadMap

__all__ = ["Pedestrians"]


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
        active: ``(M,)`` placed in the town (False: parked at z = ``PARK_Z``).
        direction: ``(M, 2)`` unit walking direction.
        candidates: the cached interaction pairs (``neighbours.Candidates``) or
            None (recomputed on the next step).
        props: the ``props.PropBlocks`` of the static props walkers step around
            (``set_props``), or None.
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
        self.writer = MocapWriter(model, data, self.names)
        if allow_jaywalk is None:
            allow_jaywalk = getattr(config, "allow_jaywalk", 0.0)
        if not 0.0 <= float(allow_jaywalk) <= 1.0:
            raise ValueError(f"expected allow_jaywalk in [0, 1]: got {allow_jaywalk!r}")
        self.allow_jaywalk = float(allow_jaywalk)
        self.graph = WalkGraph(road_map) if road_map.walkways else None
        self.on_place = None  # callable(i) after place(i) (Traffic's collision cull)
        self.props: PropBlocks | None = None  # static props on the sidewalks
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
        self.direction = np.tile([1.0, 0.0], (m, 1))  # walking direction (K, 2)
        self._rng = np.random.default_rng(0)
        # step buffers
        self._old = np.zeros((m, 3))
        self.pair_mask = np.zeros((m, m), dtype=bool)
        self.candidates: Candidates | None = None
        self._tick = 0  # steps since reset (decision schedule)
        self._periods: dict = {}  # dt -> steps per decision, per heading turn
        self._turned = False
        self._blk: np.ndarray | None = None  # held decisions, (M,) each
        self._stood = np.zeros(m)  # how long each has stopped for a vehicle [s]
        self._cap: np.ndarray | None = None
        self._obuf: dict = {}
        nj = len(road_map.junctions)
        self._walk_open = np.ones(nj + 1, dtype=bool)  # + "no signal" (always)
        self.writer.write(self)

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
        self.candidates = None
        self._tick, self._blk, self._cap = 0, None, None
        self._stood[:] = 0.0
        self.vel[:] = 0.0
        if g is None or m == 0 or len(g.sidewalk_ids) == 0:
            self.active[:] = False
            self.walkway[:] = -1
            self.writer.write(self)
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
        pose(self, np.arange(m), init=True)
        self.vel = self.speed[:, None] * self.direction
        self.writer.write(self)

    def place(self, i: int, walkway: int, s: float) -> None:
        """Put pedestrian ``i`` on a walkway at arc length ``s`` [m] (for scenarios)."""
        g = self.graph
        if g is None or not 0 <= walkway < g.n:
            raise ValueError(
                f"expected a walkway id in [0, {0 if g is None else g.n}): got "
                f"{walkway!r}"
            )
        self.candidates = None
        self.walkway[i] = walkway
        self.s[i] = float(np.clip(s, 0.0, g.length[walkway]))
        self.free[i] = False
        self.active[i] = True
        if self.speed[i] <= 0.0:
            self.speed[i] = 0.5 * sum(SPEED_RANGE)
        pose(self, np.array([i]), init=True)
        self.writer.write(self)
        if self.on_place is not None:
            self.on_place(i)

    def park(self, i: int) -> None:
        """Take pedestrian ``i`` out of the town (parked at z = ``PARK_Z``)."""
        self.candidates = None
        self.active[i] = False
        self.walkway[i] = -1
        self.on_crosswalk[i] = False
        self.vel[i] = 0.0
        self.writer.write(self)

    def set_props(self, pos, yaw, half_extent) -> int:
        """Static props (oriented boxes) the walkers step around (``props``).

        Replaces the previous set; an empty set (or props off the sidewalks)
        leaves the walkers as they are without props.

        Args:
            pos: ``(K, 3)`` footprint centres [m] (z: the bottom of the prop).
            yaw: ``(K,)`` box headings [rad].
            half_extent: ``(K, 2)`` half length (along yaw) and half width [m].

        Returns:
            The number of walkway blocks the props make.
        """
        self.props = None
        if self.graph is None or len(pos) == 0:
            return 0
        blocks = PropBlocks(self.graph, pos, yaw, half_extent)
        self.props = blocks if blocks.n else None
        return blocks.n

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
        ob = Obstacles(vehicles, egos, self._obuf)
        self.waiting[:] = False
        back = self._stood >= TURN_BACK_TIME
        if np.count_nonzero(back):
            self._turn_back((back & self.active & ~self.free).nonzero()[0])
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
        self.writer.write(self, n_act == m, self._turned)

    def _walk(self, rows, mask, dt: float, ob: Obstacles, signals) -> None:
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
            self._blk = blk = blocked(self, ob)
            stood = self._stood
            if blk is None:
                stood[rows] = 0.0
            else:
                el = dt * (1 if first else period)
                stood[rows] = np.where(blk[rows], stood[rows] + el, 0.0)
        if phase == period // 2 or first:
            self._cap = follow_cap(self, mask, dt, ob)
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
                ok[ui] = gap_ok(self, w[ui], ob) if judge_gaps else False
            hold = gate & ~ok
            if np.count_nonzero(hold):
                hv = wt[:, WALK_S_WAIT] - s
                np.copyto(ds, np.maximum(hv, 0.0, out=hv), where=hold)
                self.waiting[rows] = hold
                s_new = s + ds
        if self.props is not None:  # no way around a prop: wait before it
            s_new, _ = self.props.hold(w, s, s_new, self.lateral[rows])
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
                w[over] = choose(self.graph, w[over], u[:, :2])
                s[over] = rem
            wt = None
            self.walkway[rows] = w
        self.s[rows] = s
        if jay is not None and jay.any():
            self.walkway[idx[jay]] = -1  # jaywalkers are off the graph
            pose(self, idx[~jay], turn_dt)
        else:
            pose(self, rows, turn_dt, w=w, s=s, wt=wt)
        self._turned |= turn_dt is not None

    def _idx(self, rows) -> np.ndarray:
        """Indices of ``rows`` (a slice of everybody or indices)."""
        return np.arange(self.n) if isinstance(rows, slice) else rows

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

    def _free_step(self, rows, drive, vact, dt, ob: Obstacles) -> None:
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
            self.direction[rows[dr]] = np.stack(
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
        dirs = self.direction.copy()
        dirs[br] = d
        blk = blocked(self, ob, dirs)
        if blk is not None:
            step[blk[br]] = 0.0
        arrive = dist <= np.maximum(step, REJOIN_TOL)
        frac = np.where(arrive, 1.0, step / np.maximum(dist, 1e-9))
        self.pos[br] += vec * frac[:, None]
        moving = dist > 1e-3
        h = np.arctan2(d[:, 1], d[:, 0])
        turn = np.clip(wrap(h - self.yaw[br]), -TURN_RATE * dt, TURN_RATE * dt)
        self.yaw[br] = np.where(moving, wrap(self.yaw[br] + turn), self.yaw[br])
        self.direction[br] = np.where(moving[:, None], d, self.direction[br])
        done = br[arrive]
        if len(done):
            was_jay = self._jay[done]
            self._jay[done] = False
            self._has_target[done] = False
            rejoin = done[~was_jay]  # jaywalkers first look for their new sidewalk
            self.free[rejoin] = False
            self.walkway[rejoin] = self._tw[rejoin]
            self.s[rejoin] = self._ts[rejoin]

    def _turn_back(self, rows: np.ndarray) -> None:
        """Send scripted walkers ``rows`` back the way they came (off the graph).

        Each walks to the point ``TURN_BACK_STEP`` behind it on its walkway's twin
        (with its lateral offset there, so the rejoin is seamless) and resumes
        its script on the twin.
        """
        self._stood[rows] = 0.0
        if len(rows) == 0:
            return
        g = self.graph
        tw = g.twin[self.walkway[rows]]
        ts = np.minimum(g.length[tw] - self.s[rows] + TURN_BACK_STEP, g.length[tw])
        keep = self.pos[rows].copy(), self.direction[rows].copy()
        pose(self, rows, w=tw, s=ts)  # the rejoin point (pos only kept as target)
        self.target[rows] = self.pos[rows]
        self.pos[rows], self.direction[rows] = keep
        self._tw[rows], self._ts[rows] = tw, ts
        self._has_target[rows] = True
        self._jay[rows] = False
        self.free[rows] = True
        self.walkway[rows] = -1
        self.on_crosswalk[rows] = False
        self._turned = True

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
