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
3. obstacles: egos and pedestrians on or stepping onto the path ahead;
4. IDM acceleration against the most restrictive of those, integration, and a hard
   clamp so that no step carries a front past a leader, a closed stop line or an
   obstacle;
5. lane advance, stuck detection and out-of-view respawns; poses to the mocap bodies
   (heading from the chord between points ahead and behind on the path).
"""

from __future__ import annotations

import mujoco
import numpy as np

from sim.traffic import rules, spawning
from sim.traffic.actors import PARK_Z, ActorLayout
from sim.traffic.config import VEHICLE_TYPES, TrafficConfig
from sim.traffic.geometry import box_corners
from sim.traffic.lanegraph import LaneGraph
from worlds.roadmap import RoadMap

PATH_LANES = 5  # current lane + 4 planned ahead
# Look-ahead sample offsets from the front for egos and pedestrians [m].
OBSTACLE_OFFSETS = np.array(
    [
        0.0,
        1.0,
        2.0,
        3.0,
        4.5,
        6.0,
        8.0,
        10.0,
        13.0,
        16.0,
        20.0,
        25.0,
        32.0,
        40.0,
        50.0,
        60.0,
    ]
)
EGO_LENGTH, EGO_WIDTH = 4.9, 2.1  # sim.car_constants
PED_RADIUS = 0.3
_LAT_ACCEL = 3.0  # comfortable lateral acceleration on connectors [m/s^2]
_HARD_MARGIN = 0.3  # a front never gets closer than this to what it follows [m]
_BIG = 1.0e4  # key stride per lane in the sorted leader table [m]
_PARKED = np.array([0.0, 0.0, PARK_Z])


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
        self.respawns = 0
        self._alloc(n)

    def _alloc(self, n: int) -> None:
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
        self.state = rules.RuleState(n)
        self.rng = np.random.default_rng(0)
        self.respawn_slot = -1
        self._ar = np.arange(n)
        self._cum_cache = None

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
        self._write_poses()

    def _place(self, i: int, lane: int, s: float, speed=0.0, ahead=()) -> None:
        """Put vehicle ``i`` at ``(lane, s)`` with a fresh random path."""
        g = self.graph
        self.active[i] = True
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
        np_ = max(1, int(g.n_pred[lane]))
        p = int(g.pred[lane, self.rng.integers(np_)])
        self.prev[i] = p if p >= 0 else lane
        self.stuck[i] = 0.0
        self.state.clear(np.array([i]))

    def park(self, i: int) -> None:
        """Deactivate vehicle ``i`` (parked out of sight at z = -50)."""
        self.active[i] = False
        self.speed[i] = 0.0
        self.state.clear(np.array([i]))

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

    def _resolve(self, ds, cum, cum_end, rows=None):
        """Lane and local arc length of points along the paths.

        ``ds`` ``(R, K)`` [m] ahead (negative: behind) of vehicles ``rows``
        (default all).
        """
        if rows is None:
            rows = self._ar
        target = self.s[rows, None] + ds
        k = (target[..., None] >= cum_end[rows, None, :-1]).sum(-1)  # (R, K)
        r = rows[:, None]
        lane = self.path[r, k]
        local = target - cum[r, k]
        back = target < 0.0
        if back.any():
            prev = np.broadcast_to(self.prev[rows, None], lane.shape)
            lane = np.where(back, prev, lane)
            local = np.where(back, target + self.graph.length[prev], local)
        return lane, local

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
        g, n, ar = self.graph, self.n, self._ar
        L, s, lane, act = self.length, self.s, self.lane, self.active
        n_sib = g.siblings.shape[1]
        rear = act & (s < 0.5 * L + 1.0)
        sib = g.siblings[lane]  # (N, S)
        sib_ok = act[:, None] & (sib >= 0) & ((s - 0.5 * L)[:, None] < g.split[lane])
        e_lane = np.concatenate(
            [
                np.where(act, lane, -1),
                np.where(rear, self.prev, -1),
                np.where(sib_ok, sib, -1).ravel(),
            ]
        )
        e_s = np.concatenate([s, s + g.length[self.prev], np.repeat(s, n_sib)])
        e_own = np.concatenate([ar, ar, np.repeat(ar, n_sib)])
        key = e_lane * _BIG + e_s
        order = np.argsort(key)
        key, e_lane, e_s, e_own = key[order], e_lane[order], e_s[order], e_own[order]
        ne = len(key)
        thr = self.path * _BIG
        thr[:, 0] += s
        thr[:, 1:] -= 1.0
        idx = np.searchsorted(key, thr.ravel(), side="right").reshape(n, PATH_LANES)
        for _ in range(3):  # skip this vehicle's own entries (looping paths)
            ic = np.minimum(idx, ne - 1)
            mine = (e_own[ic] == ar[:, None]) & (e_lane[ic] == self.path) & (idx < ne)
            if not mine.any():
                break
            idx = idx + mine
        ic = np.minimum(idx, ne - 1)
        ok = (idx < ne) & (e_lane[ic] == self.path) & act[:, None]
        j = e_own[ic]  # (N, P)
        gk = np.where(ok, cum + e_s[ic] - (s + 0.5 * L)[:, None] - 0.5 * L[j], np.inf)
        k = np.argmin(gk, axis=1)
        gap = gk[ar, k]
        vlead = np.where(np.isfinite(gap), self.speed[j[ar, k]], 0.0)
        return gap, vlead

    # ------------------------------------------------------------------ obstacles
    def _obstacles(self, egos, peds, cum, cum_end) -> tuple[np.ndarray, np.ndarray]:
        """Gap [m] and speed [m/s] of the first ego or pedestrian on the path.

        The gap is from the front; the speed is along our heading.

        Only vehicles with an ego or a pedestrian within reach get look-ahead
        samples (at ``OBSTACLE_OFFSETS`` from the front along the path).
        """
        n = self.n
        gap = np.full(n, np.inf)
        vobs = np.zeros(n)
        reach = 0.5 * self.length + OBSTACLE_OFFSETS[-1] + 5.0
        pts = [np.asarray(e.position, dtype=np.float64)[:2] for e in egos]
        n_ego = len(pts)
        pp = pv = None
        if peds is not None and len(getattr(peds, "pos", ())):
            pp = np.asarray(peds.pos, dtype=np.float64)
            pv = np.asarray(getattr(peds, "vel", np.zeros((len(pp), 2))), float)
            # Only pedestrians on a lane now or within 2 s can be in the way.
            m = len(pp)
            q3 = np.concatenate([pp[:, :2], pp[:, :2] + pv, pp[:, :2] + 2.0 * pv])
            on = self.graph.on_road(q3).reshape(3, m).any(0)
            pp, pv = pp[on], pv[on]
            if len(pp) == 0:
                pp = pv = None
            else:
                pts.extend(pp[:, :2])
        if not pts:
            return gap, vobs
        q = np.asarray(pts)
        dxy = self.pos[:, None, :2] - q[None]
        near = (dxy[..., 0] ** 2 + dxy[..., 1] ** 2) < (reach**2)[:, None]  # (N, Q)
        near &= self.active[:, None]
        rows = np.nonzero(near.any(1))[0]
        if len(rows) == 0:
            return gap, vobs
        ds = 0.5 * self.length[rows, None] + OBSTACLE_OFFSETS[None, :]
        xyz = self.graph.xyz(*self._resolve(ds, cum, cum_end, rows))  # (R, K, 3)
        half = 0.5 * self.width[rows, None]
        back = np.concatenate([[0.0], OBSTACLE_OFFSETS[:-1]])  # conservative gap
        g_r = np.full(len(rows), np.inf)
        v_r = np.zeros(len(rows))
        for k, e in enumerate(egos):
            if not near[rows, k].any():
                continue
            p = np.asarray(e.position, dtype=np.float64)
            c, s = np.cos(e.yaw), np.sin(e.yaw)
            dx, dy = xyz[..., 0] - p[0], xyz[..., 1] - p[1]
            lx = np.abs(c * dx + s * dy) - 0.5 * EGO_LENGTH
            ly = np.abs(-s * dx + c * dy) - 0.5 * EGO_WIDTH
            d2 = np.maximum(lx, 0.0) ** 2 + np.maximum(ly, 0.0) ** 2
            hit = (d2 < (half + 0.3) ** 2) & (np.abs(xyz[..., 2] - p[2]) < 2.5)
            any_hit = hit.any(1)
            if not any_hit.any():
                continue
            ge = np.where(any_hit, back[np.argmax(hit, axis=1)], np.inf)
            v = np.asarray(e.velocity, dtype=np.float64)
            yaw = self.yaw[rows]
            ve = np.maximum(v[0] * np.cos(yaw) + v[1] * np.sin(yaw), 0.0)
            closer = ge < g_r
            g_r = np.where(closer, ge, g_r)
            v_r = np.where(closer, ve, v_r)
        if pp is not None:
            sub = near[rows, n_ego:]  # (R, M)
            ri, pi = np.nonzero(sub)
            if len(ri):
                smp = xyz[ri]  # (Q, K, 3)
                hit = np.zeros(smp.shape[:2], dtype=bool)
                r = 0.5 * self.width[rows[ri], None] + PED_RADIUS + 0.3
                for dt_ in (0.0, 1.0, 2.0):  # where it is, in 1 s and in 2 s
                    qp = pp[pi, :2] + pv[pi, :2] * dt_
                    d2 = ((smp[..., :2] - qp[:, None]) ** 2).sum(-1)
                    hit |= d2 < r**2
                hit &= np.abs(smp[..., 2] - pp[pi, 2:3]) < 2.0
                any_hit = hit.any(1)
                gq = np.where(any_hit, back[np.argmax(hit, axis=1)], np.inf)
                gped = np.full(len(rows), np.inf)
                np.minimum.at(gped, ri, gq)
                closer = gped < g_r
                g_r = np.where(closer, gped, g_r)
                v_r = np.where(closer, 0.0, v_r)
        gap[rows] = g_r
        vobs[rows] = v_r
        return gap, vobs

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
        g, p = self.graph, self.config.idm
        L, v = self.length, self.speed
        cum, cum_end = self._cum()
        gap_lead, v_lead = self._leaders(cum)
        d_line = g.length[self.lane] - self.s - 0.5 * L  # front to the lane end
        gap_obs, v_obs = self._obstacles(egos, peds, cum, cum_end)
        # Junction room: the nearest of leader and obstacle counts.
        obs_first = gap_obs < gap_lead
        gap_any = np.where(obs_first, gap_obs, gap_lead)
        v_any = np.where(obs_first, v_obs, v_lead)
        stop = rules.apply(self, t, signals, d_line, gap_any, v_any)
        # IDM: free-road term with the speed limits of this and the next lane.
        v0 = self.v0_lane[self.lane]
        near_end = d_line < 25.0
        v0 = np.where(near_end, np.minimum(v0, self.v0_lane[self.path[:, 1]]), v0)
        v0 = np.maximum(np.minimum(v0 * self.factor, self.max_speed), 0.5)
        a_free = np.maximum(p.accel * (1.0 - (v / v0) ** p.delta), -p.comfort_decel)
        # Going through on yellow: no slowing for the turn before the line.
        a_free = np.where(
            self.state.yellow == rules.GO, np.maximum(a_free, 0.0), a_free
        )
        # Interaction with the leader, the stop line (stop `stop_margin` before it)
        # and the nearest obstacle, as one (3, N) pass.
        gaps = np.stack([gap_lead, stop + (p.min_gap - p.stop_margin), gap_obs])
        dv = v - np.stack([v_lead, np.zeros(self.n), v_obs])
        star = p.min_gap + np.maximum(0.0, v * (p.headway + dv * self._inv_sq))
        a_int = (star / np.maximum(gaps, 0.05)).max(0)
        acc = np.clip(a_free - p.accel * a_int * a_int, -p.max_decel, p.accel)
        driven = np.zeros(self.n, dtype=bool)
        if actions:
            for name, a in actions.items():
                i = self.name_index.get(name)
                if i is not None:
                    acc[i] = float(np.clip(np.asarray(a).reshape(-1)[0], -8.0, 3.0))
                    driven[i] = True
        v_new = np.maximum(v + acc * dt, 0.0)
        dist = 0.5 * (v + v_new) * dt
        allowed = np.minimum(np.minimum(gap_lead, gap_obs) - _HARD_MARGIN, stop - 0.05)
        allowed = np.maximum(allowed, 0.0)
        clamp = (dist > allowed) & ~driven
        dist = np.where(clamp, allowed, dist)
        v_new = np.where(clamp, np.minimum(v_new, allowed / dt), v_new)
        # Settle at a stop line: a creeping stop becomes a full stop.
        settle = np.isfinite(stop) & (stop - p.stop_margin < 0.3) & (v_new < 0.5)
        v_new = np.where(settle & ~driven, 0.0, v_new)
        act = self.active
        self.speed = v_new * act
        self.accel = acc * act
        self.s = self.s + dist * act
        self._advance_lanes()
        rules.after_move(self, dt, signals)
        spawning.maybe_respawn(self, t + dt, egos)
        self._write_poses()

    def _advance_lanes(self) -> None:
        g = self.graph
        for _ in range(3):
            over = self.s > g.length[self.lane]
            if not over.any():
                return
            i = np.nonzero(over)[0]
            self.s[i] -= g.length[self.lane[i]]
            self.prev[i] = self.lane[i]
            self.path[i, :-1] = self.path[i, 1:]
            last = self.path[i, -2]
            pick = (self.rng.random(len(i)) * g.n_succ[last]).astype(np.int64)
            self.path[i, -1] = g.succ[last, pick]
            self.lane[i] = self.path[i, 0]
            self._cum_cache = None
            rules.entered_lane(self, i)

    def _write_poses(self) -> None:
        """Poses from the lane positions to the mocap bodies.

        The heading (and pitch) is the chord between the path points ``0.3 L``
        ahead and behind, as a car's body spans its axles: entering a curve the
        rear still follows the lane behind.
        """
        if self.n == 0:
            return
        g, s, lane = self.graph, self.s, self.lane
        dw = np.maximum(0.3 * self.length, 0.5)
        sf, sr = s + dw, s - dw
        ahead = sf > g.length[lane]
        behind = sr < 0.0
        lf = np.where(ahead, self.path[:, 1], lane)
        sf = np.where(ahead, sf - g.length[lane], sf)
        lr = np.where(behind, self.prev, lane)
        sr = np.where(behind, sr + g.length[self.prev], sr)
        xyz = g.xyz(np.concatenate([lane, lf, lr]), np.concatenate([s, sf, sr]))
        n = self.n
        centre, d = xyz[:n], xyz[n : 2 * n] - xyz[2 * n :]
        self.yaw = np.arctan2(d[:, 1], d[:, 0])
        self.pitch = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
        self.pos = np.where(self.active[:, None], centre, _PARKED)
        hy, hp = 0.5 * self.yaw, -0.5 * self.pitch
        cy, sy, cp, sp = np.cos(hy), np.sin(hy), np.cos(hp), np.sin(hp)
        quat = np.stack([cy * cp, -sy * sp, cy * sp, sy * cp], axis=1)
        self.data.mocap_pos[self.mocap] = self.pos
        self.data.mocap_quat[self.mocap] = quat
