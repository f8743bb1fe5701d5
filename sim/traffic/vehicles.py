"""NPC vehicles: kinematic lane followers with IDM, signals, stop signs and yielding.

Each vehicle lives at ``(lane, s)`` on a lane centre line and follows a planned path
of ``PATH_LANES`` lanes (current + 4 ahead), extended with seeded random successors
as it goes. Every step, all in numpy over all vehicles:

1. leaders: the nearest vehicle ahead on the path lanes (``_leaders``), including
   the rear of vehicles still leaving a lane and vehicles on a diverging sibling
   connector that has not yet separated from ours;
2. rules (``sim.traffic.rules``): red and yellow lights, stop signs, and the
   junction admission test (a vehicle may enter a connector only when it holds a
   grant, given first-come first-served among conflicting connectors);
3. obstacles: egos and pedestrians on or stepping onto the path ahead, and the
   static props of the world (``set_static_obstacles``, fed by ``World``);
4. IDM acceleration against the most restrictive of those, integration, and a hard
   clamp so that no step carries a front past a leader, a closed stop line or an
   obstacle;
5. lane advance, lane changes (``sim.traffic.lane_change``: MOBIL, signalled,
   a smooth lateral path), stuck detection and out-of-view respawns; poses to the
   mocap bodies (heading from the chord between points ahead and behind on the
   path, shifted onto the lateral path during a lane change), together with the
   poses the traffic manager draws ahead before the next step (``poses``).

Multi-rate, for speed (every number of steps staggered): the leader search runs
every ``LEADER_EVERY`` steps and the ego/pedestrian look-ups every
``OBSTACLE_EVERY``; in between, gaps follow the odometers (leaders exactly, egos
assumed to approach head-on at their speed). The rules run every ``RULE_EVERY``
steps; their stop points are kept as odometer readings, and a vehicle reaching a
lane into a junction holds at its stop point until they next run. Egos and
pedestrians block centre-line points of a (class, lane) table
(``geometry.HW_CLASS``) found through a 4 m grid (``LaneGraph.points_near``).
Lanes under an ego parked for ``ego_block_time`` are avoided by new path lanes and
planned paths are redrawn around them (once per second, with the stuck timers).
"""

from __future__ import annotations

import mujoco
import numpy as np

from sim.traffic import (
    geometry,
    lane_change,
    obstacles,
    poses,
    routing,
    rules,
    spawning,
)
from sim.traffic.actors import PARK_Z, ActorLayout
from sim.traffic.config import VEHICLE_TYPES, TrafficConfig
from sim.traffic.geometry import box_corners
from sim.traffic.lanegraph import LaneGraph
from worlds.roadmap import RoadMap

PATH_LANES = 5  # current lane + 4 planned ahead
RULE_EVERY = 4  # right-of-way rules run every this many control steps (phase 1)
LEADER_EVERY = 4  # leader search every this many steps (phase 0; odometers between)
# Ego and pedestrian look-ups run every this many steps (phase 2; between, the gap
# shrinks by our travel and by every ego's speed x dt, conservatively).
OBSTACLE_EVERY = 4
PED_RADIUS = 0.3
_LAT_ACCEL = 3.0  # comfortable lateral acceleration on connectors [m/s^2]
_HARD_MARGIN = 0.3  # a front never gets closer than this to what it follows [m]
_BIG = 1.0e4  # key stride per lane in the sorted leader table [m]
_SENTINEL = np.array([np.inf])  # last entry of the leader table
_SENTINEL_OWN = np.array([-1])  # owned by nobody


def _curve_speed(road_map: RoadMap) -> np.ndarray:
    out = np.full(len(road_map.lanes), np.inf)
    for ln in road_map.lanes:
        if ln.junction_id < 0 or ln.length < 1.0:
            continue
        d = np.diff(ln.centerline[:, :2], axis=0)
        h = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        kappa = abs(h[-1] - h[0]) / ln.length
        if kappa > 1e-4:
            out[ln.id] = np.sqrt(_LAT_ACCEL / kappa)
    return out


class Vehicles:
    """The NPC vehicles of a world.

    Args:
        model, data: the compiled world (mocap bodies ``layout.vehicle_names``).
        road_map: the town.
        layout: what ``add_actors`` built.
        config: traffic settings.

    Attributes:
        pos: ``(N, 3)`` [m] body origins (bounding-box centre at road level).
        yaw: ``(N,)`` [rad]; ``pitch``: ``(N,)`` [rad], nose up positive.
        speed: ``(N,)`` [m/s] along the lane.
        lane: ``(N,)`` int lane id; ``s``: ``(N,)`` arc length on it [m].
        path: ``(N, PATH_LANES)`` planned lanes, ``path[:, 0] == lane``.
        length, width, height: ``(N,)`` [m]; ``kind``: ``(N,)`` int (0 car, 1 van,
            2 truck, 3 motorbike, 4 bicycle).
        active: ``(N,)`` bool; inactive vehicles are parked at z = -50.
        law_abiding: ``(N,)`` bool; False ignores lights and stop signs.
        names: mocap body names ``npc_{i}``.
        respawns: vehicles respawned since reset.
        blinker: ``(N,)`` int8 turn signal: +1 left, -1 right, 0 off.
        lane_offset: ``(N,)`` [m] lateral offset of the drawn pose from the lane
            centre line, left positive (non-zero during a lane change).
        lc: ``lane_change.LaneChangeState`` (moves, signals, planned turns;
            ``lc.count`` moves since reset); ``lc_params``: its parameters.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        road_map: RoadMap,
        layout: ActorLayout,
        config: TrafficConfig,
    ) -> None:
        self.model, self.data = model, data
        self.road_map = road_map
        self.config = config
        self.graph = LaneGraph(
            road_map, config.conflict_distance, config.idm.stop_margin
        )
        self.curve_speed = _curve_speed(road_map)
        self.lc_params = lane_change.LaneChangeParams()
        # Desired speed per lane before the per-vehicle factor [m/s].
        self.v0_lane = np.minimum(self.graph.speed_limit, self.curve_speed)
        p = config.idm
        self._inv_sq = 1.0 / (2.0 * np.sqrt(p.accel * p.comfort_decel))
        self.names = tuple(layout.vehicle_names)
        self.name_index = {n: i for i, n in enumerate(self.names)}
        self.n = n = len(self.names)
        dims = np.array(layout.dims, dtype=np.float64).reshape(n, 3)
        self.length, self.width, self.height = dims[:, 0], dims[:, 1], dims[:, 2]
        self.kind = np.array(layout.kind, dtype=np.int64)
        caps = np.array([t.max_speed for t in VEHICLE_TYPES])
        self.max_speed = caps[self.kind] if n else np.zeros(0)
        ids = [
            mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm) for nm in self.names
        ]
        if any(i < 0 for i in ids):
            raise ValueError(
                "expected mocap bodies npc_{i} in the model: got missing ones; to fix, "
                "call add_actors(root, road_map, config) before compiling"
            )
        self.mocap = model.body_mocapid[np.array(ids, dtype=np.int64)] if n else ids
        # Mocap rows as a slice when they are consecutive (one block copy).
        m0 = int(self.mocap[0]) if n else 0
        contiguous = n and np.array_equal(self.mocap, np.arange(m0, m0 + n))
        self._rows = slice(m0, m0 + n) if contiguous else self.mocap
        self._half = 0.5 * self.length
        self._dw = np.maximum(0.3 * self.length, 0.5)  # chord half-span [m]
        hw = 0.5 * self.width - 1e-9
        cls = np.minimum(np.searchsorted(geometry.HW_CLASS, hw), 2)
        self._cls_row = (cls * self.graph.n)[:, None]  # obstacle table rows
        g = self.graph
        self._sib_reach = np.where(g.siblings >= 0, g.split, -np.inf).max(1)
        self.respawns = 0
        self.on_place = None  # callable(i) after place(i) (Traffic's collision cull)
        self._static_hits = None  # lane points under static obstacles (kept on reset)
        self._alloc(n)

    def _alloc(self, n: int) -> None:
        g = self.graph
        self.lane = np.zeros(n, dtype=np.int64)
        self.s = np.zeros(n)
        self.speed = np.zeros(n)
        self.accel = np.zeros(n)
        self.path = np.zeros((n, PATH_LANES), dtype=np.int64)
        self.prev = np.zeros(n, dtype=np.int64)
        self.factor = np.ones(n)
        self.active = np.zeros(n, dtype=bool)
        self.law_abiding = np.ones(n, dtype=bool)
        self.pos = np.zeros((n, 3))
        self.pos[:, 2] = PARK_Z
        self.yaw = np.zeros(n)
        self.pitch = np.zeros(n)
        self.stuck = np.zeros(n)
        self.odo = np.zeros(n)  # distance driven since reset [m]
        self.anchor = np.zeros(n)  # odometer when progress was last made [m]
        self.stop_abs = np.full(n, np.inf)  # odometer at the rule stop point [m]
        self.state = rules.RuleState(n)
        self.lc = lane_change.LaneChangeState(n)
        self.blinker = np.zeros(n, dtype=np.int8)
        self.lane_offset = np.zeros(n)
        self._offset_drawn = False
        # Poses prepared for draw_ahead (sim.traffic.poses): the tau values of the
        # last period, those seen in this one, and the lane-state generation.
        self._drawn = None
        self._taus: tuple[float, ...] = ()
        self._taus_seen: list[float] = []
        self._pose_gen = 0
        self.rng = np.random.default_rng(0)
        self.respawn_slot = -1
        self.route_slot = -1
        self._route_t = 0.0
        self._ar = np.arange(n)
        self._cum_cache = None
        self._tick = 0
        self._ego_key = None
        self._ego_hits = self._ped_hits = self._ped_pos = self._table = None
        # Junction connectors under an ego's box or about to be entered by it:
        # held for the grant rule (obstacles.table).
        self.ego_connectors = np.zeros(0, dtype=np.int64)
        self._ego_still: list[float] = []
        self.blocked = np.zeros(g.n, dtype=bool)  # lanes held by a parked ego
        self._succ_pick, self._n_pick = g.succ, g.n_succ
        self._lane_len = np.zeros(n)
        self._prev_len = np.zeros(n)
        self._lane_key = np.full(n, -2.0 * _BIG)
        self._prev_key = np.zeros(n)
        self._row0 = np.arange(n) * PATH_LANES
        nrow = len(geometry.HW_CLASS) * g.n  # obstacle rows (class, lane)
        self._first = np.full(nrow, np.inf)
        self._last = np.full(nrow, -np.inf)
        self._owner = np.full(nrow, -2, dtype=np.int64)
        self._rows_set = np.zeros(0, dtype=np.int64)
        self._cls_base = (np.arange(len(geometry.HW_CLASS)) * g.n)[:, None]
        self._n_active = 0
        self._lead = None
        self._obs = None
        self._lead_j = np.zeros(n, dtype=np.int64)
        self._n_parked = n
        self._v0_far = self._v0_near = np.ones(n)
        self._zeros = np.zeros(n)
        self._gaps = np.zeros((3, n))
        self._dv = np.zeros((3, n))

    # ------------------------------------------------------------------ episode
    def reset(self, rng: np.random.Generator, egos) -> None:
        """Place every vehicle at a free spawn point away from the egos.

        Args:
            rng: the episode generator for traffic (routes, spawns, speeds).
            egos: ``VehicleState`` of every ego.
        """
        self._alloc(self.n)
        self.rng = rng
        self.respawns = 0
        lo, hi = self.config.idm.speed_factor
        self.factor = rng.uniform(lo, hi, self.n)
        self.law_abiding[:] = self.config.law_abiding
        placed = spawning.initial_placement(self, rng, egos)
        for i, (lane, s) in enumerate(placed):
            if lane >= 0:
                self._place(i, lane, s)
        self._write_poses()

    def place(
        self,
        i: int,
        lane: int,
        s: float,
        speed: float = 0.0,
        path: tuple[int, ...] | None = None,
    ) -> None:
        """Put vehicle ``i`` at ``(lane, s)`` (scenarios, adversarial events).

        Args:
            i: vehicle index.
            lane: lane id.
            s: arc length on it [m].
            speed: initial speed [m/s].
            path: the lanes ahead to follow (after ``lane``, each a successor of
                the one before); random successors complete it.

        Raises:
            ValueError: a path lane that does not follow its predecessor.
        """
        self._place(i, lane, s, speed, tuple(path or ()))
        self.lc.allowed[i] = False  # scenario-driven: no lane changes of its own
        self.lc.want[i] = -1
        self._write_poses()
        if self.on_place is not None:
            self.on_place(i)

    def _place(self, i: int, lane: int, s: float, speed=0.0, ahead=()) -> None:
        """Put vehicle ``i`` at ``(lane, s)`` with a fresh random path."""
        g = self.graph
        self._pose_gen += 1
        self.active[i] = True
        self._n_parked = self.n - int(np.count_nonzero(self.active))
        self.lane[i], self.s[i], self.speed[i] = lane, s, speed
        path = [int(lane)]
        for nxt in ahead[: PATH_LANES - 1]:
            if nxt not in g.succ[path[-1], : g.n_succ[path[-1]]]:
                raise ValueError(
                    f"expected lane {nxt} to be a successor of lane {path[-1]}: got "
                    f"successors {tuple(g.succ[path[-1], : g.n_succ[path[-1]]])}"
                )
            path.append(int(nxt))
        while len(path) < PATH_LANES:
            last = path[-1]
            path.append(int(g.succ[last, self.rng.integers(g.n_succ[last])]))
        self.path[i] = path
        self._cum_cache = None
        self._lead = self._obs = None  # leaders change: search again next step
        np_ = max(1, int(g.n_pred[lane]))
        p = int(g.pred[lane, self.rng.integers(np_)])
        self.prev[i] = p if p >= 0 else lane
        self.stuck[i] = 0.0
        self.anchor[i] = self.odo[i]
        self.state.clear(np.array([i]))
        self.lc.allowed[i] = True
        lane_change.clear(self, np.array([i]))
        self._new_lane(np.array([i]))
        lane_change.entered_lane(self, np.array([i]))
        self._refresh_v0()

    def _new_lane(self, i: np.ndarray) -> None:
        """Per-lane caches of vehicles ``i``, and a stop before the junction ahead.

        Until the rules next run (every ``RULE_EVERY`` steps), a vehicle that has
        just reached a lane into a junction holds at its stop point.
        """
        g, p = self.graph, self.config.idm
        lane = self.lane[i]
        self._lane_len[i] = g.length[lane]
        self._prev_len[i] = g.length[self.prev[i]]
        # Leader-table keys: inactive vehicles sit on lane -2 (never matched).
        self._lane_key[i] = np.where(self.active[i], lane, -2) * _BIG
        self._prev_key[i] = self.prev[i] * _BIG + self._prev_len[i]
        d = g.length[lane] - self.s[i] - self._half[i]
        v = self.speed[i]
        need = 0.5 * v * v / np.maximum(d - g.setback[lane], 0.05)
        at = np.where(need <= p.max_decel, d - g.setback[lane] + p.stop_margin, d)
        hold = g.enters_junction[lane] & (d > 0.0)
        self.stop_abs[i] = self.odo[i] + np.where(hold, at, np.inf)

    def set_static_obstacles(self, xyz, yaw, length, width) -> None:
        """Static boxes that block lanes (``obstacles.set_static``; kept on reset).

        Args:
            xyz: ``(K, 3)`` box centres at road level [m].
            yaw: ``(K,)`` headings [rad].
            length: ``(K,)`` box lengths [m].
            width: ``(K,)`` box widths [m].
        """
        obstacles.set_static(self, xyz, yaw, length, width)

    @property
    def pose_generation(self) -> int:
        """A counter bumped by every ``place`` and ``park`` (cache keys of poses)."""
        return self._pose_gen

    def park(self, i: int) -> None:
        """Deactivate vehicle ``i`` (parked out of sight at z = -50)."""
        self._pose_gen += 1
        self.active[i] = False
        self._n_parked = self.n - int(np.count_nonzero(self.active))
        self.speed[i] = 0.0
        self._lane_key[i] = -2.0 * _BIG
        self._lead = None
        self.state.clear(np.array([i]))
        lane_change.clear(self, np.array([i]))

    # ------------------------------------------------------------------ geometry
    def _cum(self) -> tuple[np.ndarray, np.ndarray]:
        """Start and end arc length [m] of each path lane, ``(N, P)`` each.

        Measured from the current lane's start; cached until a path changes.
        """
        if self._cum_cache is None:
            plen = self.graph.length[self.path]  # (N, P)
            cum = np.zeros_like(plen)
            np.cumsum(plen[:, :-1], axis=1, out=cum[:, 1:])
            self._cum_cache = (cum, cum + plen)
        return self._cum_cache

    def corners(self) -> np.ndarray:
        """``(N, 4, 2)`` footprint corners [m] (counter-clockwise from front-left)."""
        return box_corners(self.pos[:, :2], self.yaw, self.length, self.width)

    # ------------------------------------------------------------------ leaders
    def _leaders(self, cum: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Gap [m] (front to rear) and speed of the nearest vehicle on the path.

        A sorted table holds every vehicle's body, the tail of vehicles still
        leaving their previous lane, and shadows on diverging sibling connectors
        that have not yet separated; one ``searchsorted`` per path lane finds the
        first entry ahead.
        """
        g, ar = self.graph, self._ar
        half, s, lane, act = self._half, self.s, self.lane, self.active
        n_act = int(np.count_nonzero(act))
        if n_act != self._n_active:  # activated or parked from outside
            self._n_active = n_act
            self._n_parked = self.n - n_act
            self._lane_key = np.where(act, lane, -2) * _BIG
        tail = s - half
        rear = (act & (tail < 1.0)).nonzero()[0]
        sib = (act & (tail < self._sib_reach[lane])).nonzero()[0]
        parts = [self._lane_key + s, self._prev_key[rear] + s[rear]]
        owns = [ar, rear]
        if self.lc.n_changing:  # shadows in the lanes being left
            ch = lane_change.changing(self)
            parts.append(self.lc.from_lane[ch] * _BIG + s[ch] * self.lc.ratio[ch])
            owns.append(ch)
        if len(sib):
            sl = lane[sib]
            sb = g.siblings[sl]
            ok = (sb >= 0) & (tail[sib, None] < g.split[sl])
            r = np.broadcast_to(sib[:, None], sb.shape)[ok]
            parts.append(sb[ok] * _BIG + s[r])
            owns.append(r)
        parts.append(_SENTINEL)
        owns.append(_SENTINEL_OWN)
        key = np.concatenate(parts)
        order = key.argsort()
        key = key[order]
        e_own = np.concatenate(owns)[order]
        base = self.path * _BIG
        thr = base.copy()
        thr[:, 0] += s  # the own body entry has exactly this key: skipped
        thr[:, 1:] -= 1.0
        idx = key.searchsorted(thr.ravel(), side="right").reshape(thr.shape)
        j = e_own[idx]
        mine = j == ar[:, None]  # own entries (looping paths): take the next one
        if np.count_nonzero(mine):
            idx += mine
            j = e_own[idx]
        rel = key[idx] - base  # arc length on the path lane, >= _BIG: not on it
        rel[rel >= _BIG] = np.inf
        rel += cum
        rel -= half[j]
        k = rel.argmin(1) + self._row0
        gap = rel.ravel()[k] - (s + half)
        self._lead_j = j.ravel()[k]
        if self.lc.n_changing:
            lane_change.old_lane_leaders(self, key, e_own, gap, self._lead_j)
        return gap, self.speed[self._lead_j]

    # ------------------------------------------------------------------ step
    def step(self, t: float, dt: float, signals, egos, peds=None, actions=None) -> None:
        """Advance every vehicle by ``dt`` [s] and write the mocap poses.

        Args:
            t: simulated time at the start of the step [s].
            dt: control period [s].
            signals: the ``SignalController`` (already stepped to ``t``).
            egos: ``VehicleState`` of every ego (obstacles).
            peds: the pedestrians (``pos``, ``vel`` arrays) or None.
            actions: ``{"npc_i": np.array([accel])}`` overrides [m/s^2].
        """
        if self.n == 0:
            return
        p = self.config.idm
        v = self.speed
        cum = self._cum()[0]
        if self._tick % LEADER_EVERY == 0 or self._lead is None:
            gap_lead, v_lead = self._leaders(cum)
            self._lead = (gap_lead + self.odo, self._lead_j, self.odo[self._lead_j])
        else:  # the same leaders, moved on by their odometers
            g0, j, oj = self._lead
            gap_lead = g0 - self.odo + (self.odo[j] - oj)
            v_lead = self.speed[j]
        if self._tick % OBSTACLE_EVERY == 2 or self._obs is None:
            gap_obs, v_obs = obstacles.find(self, egos, peds, cum)
            close = max((abs(float(e.speed)) for e in egos), default=0.0) * dt
            self._obs = (gap_obs + self.odo, v_obs, close)
        else:  # moved on by our odometer; egos assumed to come at us head-on
            g0, v_obs, close = self._obs
            gap_obs = g0 - self.odo - close
            np.maximum(gap_obs, 0.0, out=gap_obs)
            self._obs = (g0 - close, v_obs, close)
        if self._tick % RULE_EVERY == 1 or self._tick == 0:
            d_line = self._lane_len - self.s - self._half  # front to the lane end
            # Junction room: the nearest of leader and obstacle counts.
            obs_first = gap_obs < gap_lead
            gap_any = np.where(obs_first, gap_obs, gap_lead)
            v_any = np.where(obs_first, v_obs, v_lead)
            stop = rules.apply(self, t, signals, d_line, gap_any, v_any)
            self.stop_abs = self.odo + stop
        else:  # between rule updates: the same stop points, come closer
            stop = self.stop_abs - self.odo
            d_line = None
        self._tick += 1
        # IDM: free-road term with the speed limits of this and the next lane.
        v0 = self._v0
        x = v / v0
        x = x * x * x * x if p.delta == 4.0 else x**p.delta
        a_free = np.maximum(p.accel * (1.0 - x), -p.comfort_decel)
        # Going through on yellow: no slowing for the turn before the line.
        go = self.state.yellow == rules.GO
        if np.count_nonzero(go):
            a_free[go] = np.maximum(a_free[go], 0.0)
        # Interaction with the leader, the stop line (stop `stop_margin` before it)
        # and the nearest obstacle, as one (3, N) pass.
        gaps, dv = self._gaps, self._dv
        gaps[0], gaps[2] = gap_lead, gap_obs
        np.add(stop, p.min_gap - p.stop_margin, out=gaps[1])
        np.subtract(v, v_lead, out=dv[0])
        dv[1] = v
        np.subtract(v, v_obs, out=dv[2])
        dv *= self._inv_sq
        dv += p.headway
        dv *= v
        np.maximum(dv, 0.0, out=dv)
        dv += p.min_gap  # s* of IDM, (3, N) [m]
        np.maximum(gaps, 0.05, out=gaps)
        dv /= gaps
        a_int = dv.max(0)
        acc = a_free - p.accel * a_int * a_int
        np.minimum(np.maximum(acc, -p.max_decel, out=acc), p.accel, out=acc)
        driven = None
        if actions:
            driven = np.zeros(self.n, dtype=bool)
            for name, a in actions.items():
                i = self.name_index.get(name)
                if i is not None:
                    acc[i] = float(np.clip(np.asarray(a).reshape(-1)[0], -8.0, 3.0))
                    driven[i] = True
                    self.lc.hold_until[i] = t + 2.0  # no lane changes while driven
        v_new = np.maximum(v + acc * dt, 0.0)
        dist = 0.5 * (v + v_new) * dt
        allowed = np.minimum(np.minimum(gap_lead, gap_obs) - _HARD_MARGIN, stop - 0.05)
        np.maximum(allowed, 0.0, out=allowed)
        clamp = dist > allowed
        # Settle at a stop line: a creeping stop becomes a full stop.
        settle = (stop - p.stop_margin < 0.3) & (v_new < 0.5)
        if driven is not None:
            clamp &= ~driven
            settle &= ~driven
        if np.count_nonzero(clamp):
            dist = np.where(clamp, allowed, dist)
            v_new = np.where(clamp, np.minimum(v_new, allowed / dt), v_new)
        v_new[settle] = 0.0
        if self._n_parked:
            act = self.active
            v_new *= act
            acc *= act
            dist *= act
        self.speed = v_new
        self.accel = acc
        self.s += dist
        self.odo += dist
        if np.count_nonzero(self.s > self._lane_len):
            self._advance_lanes()
        lane_change.step(self, t + dt, (gap_lead, v_lead), (gap_obs, v_obs), egos)
        routing.update(self, t + dt, egos, dt)
        spawning.maybe_respawn(self, t + dt, egos)
        self._write_poses(predict=True)

    @property
    def _v0(self) -> np.ndarray:
        """``(N,)`` desired speed [m/s].

        The limit of this lane and, near its end, the next, times the vehicle's
        factor, capped by its type.
        """
        return np.where(self.s > self._s_near, self._v0_near, self._v0_far)

    def _refresh_v0(self) -> None:
        g = self.graph
        v0 = self.v0_lane[self.lane]
        v1 = np.minimum(v0, self.v0_lane[self.path[:, 1]])
        cap = self.max_speed
        self._s_near = self._lane_len - self._half - 25.0  # next lane's limit from
        self._v0_far = np.maximum(np.minimum(v0 * self.factor, cap), 0.5)
        self._v0_near = np.maximum(np.minimum(v1 * self.factor, cap), 0.5)
        del g

    def _advance_lanes(self) -> None:
        for _ in range(3):
            over = self.s > self._lane_len
            if not np.count_nonzero(over):
                break
            i = over.nonzero()[0]
            self.s[i] -= self._lane_len[i]
            self.prev[i] = self.lane[i]
            self.path[i, :-1] = self.path[i, 1:]
            last = self.path[i, -2]
            pick = (self.rng.random(len(i)) * self._n_pick[last]).astype(np.int64)
            self.path[i, -1] = self._succ_pick[last, pick]
            self.lane[i] = self.path[i, 0]
            self._cum_cache = None
            rules.entered_lane(self, i)
            self._new_lane(i)
            lane_change.entered_lane(self, i)
        self._refresh_v0()

    def draw_ahead(self, tau: float) -> None:
        """Draw every vehicle ``speed * tau`` further along its path (between steps).

        ``pos``, ``yaw``, ``pitch`` and the mocap poses become those of ``s +
        speed * tau``; the lane state is untouched (``poses.draw_ahead``). The
        caller keeps the previous ``pos``/``yaw``/``pitch`` to restore them.

        Args:
            tau: time since the last vehicle step [s].
        """
        poses.draw_ahead(self, tau)

    def _write_poses(self, predict: bool = False) -> None:
        poses.write(self, predict)
