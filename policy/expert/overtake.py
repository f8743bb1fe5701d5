"""The expert passes a lane-blocking obstacle by the neighbour or the opposite lane.

The obstacle is any actor of the world's snapshot the expert brakes for (an NPC
vehicle, a scenario event's car, an authored prop or broken-down van; indices are
snapshot rows). It counts as blocking when it is the expert's obstacle hazard,
slower than ``blocker_speed`` (or, as a slow leader, than ``slow_speed``: then only a
same-direction lane is tried, after ``slow_wait`` s following it), not waiting at
a junction (its front more than ``junction_clear`` before a lane end into a
junction, not on a connector; for an obstacle that is not an NPC vehicle, by
the route's lanes and junction entries) and not queueing (no other vehicle
within ``queue_gap`` ahead of it). Once the ego has stood (slower than 1 m/s) behind the
same blocker for ``wait`` s, the expert tries, in order, the same-direction lane
to its left, the one to its right, and the opposite lane (left of the leftmost
lane, where a lane of the other direction lies there), taking the first that is
clear:

* the manoeuvre: the route is shifted sideways by the distance between lane
  centres, ramping in from the ego over ``ramp`` m (quintic smooth step), held
  until ``past`` m beyond the blocker's front, ramping back over ``ramp`` m; the
  route ahead over the manoeuvre plus ``junction_clear`` must stay off
  junctions, the manoeuvre (+ 5 m) nearly straight (< 20 deg of heading
  change), and the shifted path must run on a lane centre (within 1 m) of the
  right direction;
* clear (same direction): no vehicle in the target lane from ``rear_min`` (or
  ``rear_time`` s at its speed, found along the lane graph) behind the ego to
  ``ahead_clear`` beyond the return, except vehicles ahead faster than the
  expert's cruise speed; no other obstacle (props, event cars) reaching the
  target lane over that window; no pedestrian within ``walker_gap`` of the
  ego's side along the shifted path;
* clear long enough (opposite lane, as CARLA 2.0's reference drivers): no
  vehicle in the lane over the manoeuvre, and every oncoming vehicle (found
  along the lane graph, around bends and out of junctions) reaches the return
  point no sooner than the manoeuvre takes at ``pass_speed`` plus
  ``oncoming_time`` s.

A static blocker (an obstacle that cannot move: an authored broken-down truck,
a barrier, a cone) is passed as a closure (``policy.expert.closure``): with every
static obstacle chained to it in the ego's lane (a taper of cones, a barrier, a
works truck), without the junction and queue tests; the offset is the lane
centres' distance or, if less, what keeps ``side_gap`` between the ego's side and
the closure's widest member; it is held until ``static_past`` beyond the
closure's front, the route is off junctions up to ``return_clear`` beyond that
(the return may end on a straight junction lane), the closure's own members do
not count as obstacles in the target lane, and the ego's footprint along the
shifted path keeps ``clearance`` from every static obstacle.

A moving blocker pushes the return ramp ahead (``past`` beyond its front) while
the road allows. Until the return ramp the blocker itself is not a vehicle
hazard (the shifted corridor keeps every other rule: vehicles, walkers,
lights); before the ego is alongside the blocker, a hazard on the shifted path
or a lane that is no longer clear aborts the manoeuvre (the route is restored
and the wait starts again). The route is restored once the ego has passed the
return ramp.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from policy.expert import closure as C
from policy.expert.hazards import geometry as G
from policy.expert.hazards.scene import box_distance
from sim import car_constants as cc

IDLE, PASSING = 0, 1
_SIDES = ("left", "right", "opposite")


@dataclass(frozen=True)
class OvertakeConfig:
    """Tunables of the overtaking rule (module docstring).

    Attributes:
        enabled: False: never pass (TF's expert waits, then creeps).
        wait: stood behind the same blocker this long first [s].
        blocker_speed: a hazard vehicle slower than this blocks [m/s].
        slow_speed: a moving hazard vehicle slower than this is a slow leader,
            passed by a same-direction lane only [m/s] ...
        slow_wait: ... after following it (at most 1.5 m/s faster) this long [s].
        ramp: lateral transition length out and back [m].
        past: held offset beyond the blocker's front [m].
        ahead_clear: the target lane is free this far beyond the return [m].
        rear_min, rear_time: vehicles behind in a same-direction target lane are
            farther than ``rear_min`` [m] and ``rear_time`` [s] at their speed.
        oncoming_time: margin on the oncoming vehicles' arrival [s].
        pass_speed: mean speed assumed over the manoeuvre [m/s].
        junction_clear: no junction within the manoeuvre plus this [m].
        queue_gap: a blocker with another vehicle this close ahead queues [m].
        cooldown: after an abort, wait this long again [s].
        static_past: a static closure's held offset beyond its front [m] ...
        return_clear: ... and the route is off junctions this far beyond the
            start of the return (instead of ``junction_clear`` beyond its end;
            the rest of the return may run on a straight junction lane) [m].
        closure_gap: static obstacles closer than this along the route form
            one closure (``policy.expert.closure``) [m].
        clearance: the passing path keeps this from every static obstacle [m].
        side_gap: a static closure is passed with the ego's side this far from
            its widest member, or by the lane centres' distance if less [m].
        walker_gap: no pedestrian (now or in 2 s at its velocity) this close to
            the ego's side along the shifted path (the ego overshoots the
            offset by up to ~0.9 m) [m].
    """

    enabled: bool = True
    wait: float = 3.0
    blocker_speed: float = 1.0
    slow_speed: float = 5.25
    slow_wait: float = 5.0
    ramp: float = 10.0
    past: float = 6.0
    ahead_clear: float = 15.0
    rear_min: float = 15.0
    rear_time: float = 4.0
    oncoming_time: float = 4.0
    pass_speed: float = 4.0
    junction_clear: float = 25.0
    queue_gap: float = 12.0
    cooldown: float = 2.0
    static_past: float = 2.0
    return_clear: float = 3.0
    closure_gap: float = 12.0
    clearance: float = 0.3
    side_gap: float = 0.8
    walker_gap: float = 1.3


def _smooth(u: np.ndarray) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u)


class Overtaker:
    """Per-route state of the overtaking rule (held by ``ExpertAgent.overtake``).

    Attributes:
        phase: ``IDLE`` or ``PASSING``.
        blocker: snapshot row of the obstacle waited for or passed, -1 if none.
        side: "left", "right" or "opposite" while passing, else "".
        passes: manoeuvres started on this route; aborts: of them abandoned.
    """

    def __init__(self, config: OvertakeConfig | None = None) -> None:
        self.config = config or OvertakeConfig()
        self.reset()

    def reset(self) -> None:
        """Forget everything (a new route)."""
        self.phase = IDLE
        self.blocker = -1
        self.side = ""
        self.passes = 0
        self.aborts = 0
        self._wait = 0.0
        self._base = None
        self._span = (0.0, 0.0, 0.0)  # (start, blocker rear, end) route arc [m]
        self._offset = 0.0  # [m] left positive
        self._t_ok = -math.inf
        self._closure = None  # (rows, s_rear, s_front) of a static blocker

    # ------------------------------------------------------------------ step
    def step(self, agent, x, y, yaw, speed, s_ego, s1, veh: int, t: float, dt: float):
        """Update the rule; return the vehicle hazard the expert brakes for.

        Args:
            agent: the ``ExpertAgent`` (world, route, points, hazard tests).
            x: ego position east [m].
            y: ego position north [m].
            yaw: ego heading [rad].
            speed: ego speed [m/s].
            s_ego: its route arc length [m].
            s1: the vehicle hazard range [m].
            veh: the vehicle hazard found on the route (-1: none).
            t: time [s].
            dt: control step [s].
        """
        cfg = self.config
        if not cfg.enabled or agent.world.traffic is None:
            return veh
        if self.phase == PASSING:
            return self._passing(agent, x, y, yaw, s_ego, s1, t)
        cand = veh
        if cand < 0 and self.blocker >= 0:  # following: the hazard comes and goes
            s_blk = _route_s(agent, self.blocker)
            if s_blk is not None and 0.0 < s_blk - s_ego < s1 + 10.0:
                cand = self.blocker
        kind = 0 if cand < 0 or t < self._t_ok else self._blocks(agent, cand)
        if not kind:
            self._wait, self.blocker, self._closure = 0.0, -1, None
            return veh
        if cand != self.blocker:
            self._wait, self.blocker = 0.0, cand
        v_blk = agent.scene.speed(cand, agent.world.traffic)
        if speed < (1.0 if kind == 1 else v_blk + 1.5):
            self._wait += dt
        if self._wait < (cfg.wait if kind == 1 else cfg.slow_wait):
            return veh
        for side in _SIDES if kind == 1 else _SIDES[:2]:
            plan = self._plan(agent, side, s_ego, cand)
            if plan is not None:
                plan["side"] = side
                if self._clear(agent, plan, s_ego, cand):
                    self._start(agent, plan, side)
                    return agent.vehicle_rule.hazard(
                        agent, x, y, yaw, s1, s_ego, ignore=self._ignored(cand)
                    )
        return veh

    def _blocks(self, agent, i: int) -> int:
        """1: obstacle ``i`` (a snapshot row) blocks, 2: a slow leader, 0: neither.

        Either way off junctions and not in a queue: an NPC vehicle by its lane
        (not on a connector, not within ``junction_clear`` of a lane end into a
        junction, no other NPC within ``queue_gap`` ahead on its lane); any other
        obstacle by the route (not on a junction lane of the route, no junction
        entry of the route within ``junction_clear`` of its front, no other
        obstacle in the corridor within ``queue_gap`` of its front).
        """
        cfg, scene = self.config, agent.scene
        k = int(scene.traffic_k[i])
        if k < 0:
            return self._blocks_other(agent, i)
        v = agent.world.traffic.vehicles
        g = v.graph
        if not v.active[k] or float(v.speed[k]) >= cfg.slow_speed:
            return 0
        lane = int(v.lane[k])
        if g.is_conn[lane]:
            return False
        to_end = float(g.length[lane] - v.s[k] - 0.5 * v.length[k])
        if g.enters_junction[lane] and to_end < cfg.junction_clear:
            return False
        ahead = v.active & (v.lane == lane) & (v.s > v.s[k])
        gap = v.s[ahead] - 0.5 * v.length[ahead] - (v.s[k] + 0.5 * v.length[k])
        if (gap < cfg.queue_gap).any():
            return 0
        return 1 if float(v.speed[k]) < cfg.blocker_speed else 2

    def _blocks_other(self, agent, i: int) -> int:
        """``_blocks`` for an obstacle that is not an NPC vehicle (props, events)."""
        cfg, scene = self.config, agent.scene
        snap, rm, r = scene.snap, agent.world.road_map, agent.route
        spd = scene.speed(i)
        if not snap.active[i] or spd >= cfg.slow_speed:
            return 0
        s_blk = _route_s(agent, i)
        if s_blk is None:
            return 0
        j = min(int(np.searchsorted(r.s_cum, s_blk)), len(r.lanes) - 1)
        if rm.lanes[int(r.lanes[j])].junction_id >= 0:
            return 0
        self._closure = None
        if C.is_static(agent, i):
            # A static closure waits for nothing: no junction or queue test (the
            # plan keeps the manoeuvre off junctions).
            g = agent.world.traffic.vehicles.graph
            lane_half = 0.5 * float(g.width[int(r.lanes[agent._idx])])
            base = self._base if self._base is not None else agent._pts
            found = C.closure(agent, i, base, lane_half, cfg.closure_gap)
            if found is None:
                return 0
            self._closure = found
            return 1
        front = s_blk + float(snap.half_extent[i, 0])
        ent = agent._events.entry_s
        if ((ent >= s_blk) & (ent < front + cfg.junction_clear)).any():
            return 0
        others = scene.obstacles[scene.obstacles != i]
        path = agent.corridor_path(front, front + cfg.queue_gap)
        if len(others) and len(path):
            half = 0.5 * cc.WIDTH + 0.5
            d = box_distance(
                path, snap.pos[others], snap.yaw[others], snap.half_extent[others]
            )
            if (d <= half).any():
                return 0
        return 1 if spd < cfg.blocker_speed else 2

    # ------------------------------------------------------------------ plan
    def _plan(self, agent, side, s_ego, i):
        """The shifted span for ``side``, or None where no such lane is there."""
        cfg, rm, r = self.config, agent.world.road_map, agent.route
        g = agent.world.traffic.vehicles.graph
        idx = agent._idx
        lane = int(r.lanes[idx])
        if rm.lanes[lane].junction_id >= 0:
            return None
        if side == "left":
            other = int(g.left[lane])
        elif side == "right":
            other = int(g.right[lane])
        else:
            other = -1 if g.left[lane] >= 0 else lane
        if other < 0:
            return None
        w = 0.5 * float(g.width[lane] + g.width[other])
        if side == "right":
            w = -w
        s_blk = _route_s(agent, i)
        if s_blk is None:
            return None
        half = float(agent.scene.snap.half_extent[i, 0])
        s_a = s_ego
        s_rear, s_front, past = s_blk - half, s_blk + half, cfg.past
        if self._closure is not None:
            _, s_rear, s_front = self._closure
            past = cfg.static_past
        s_b = s_front + past
        s_end = s_b + cfg.ramp
        # Off junctions (a static closure: up to return_clear beyond the start of
        # the return, which may end on a straight junction lane) and nearly
        # straight over the span (+ junction_clear).
        off_to = s_end + cfg.junction_clear
        if self._closure is not None:
            off_to = s_b + cfg.return_clear
        sel = (r.s_cum >= s_a) & (r.s_cum <= off_to)
        lanes = np.unique(r.lanes[sel])
        if any(rm.lanes[int(ln)].junction_id >= 0 for ln in lanes):
            return None
        bend = (r.s_cum >= s_a) & (r.s_cum <= s_end + 5.0)
        h = np.unwrap(r.yaw[bend])
        if len(h) < 2 or np.ptp(h) > math.radians(20.0):
            return None
        # The shifted centre lies on a lane of the right direction.
        want = -1.0 if side == "opposite" else 1.0
        probe = np.flatnonzero(sel & (r.s_cum >= s_a + cfg.ramp) & (r.s_cum <= s_b))
        if not len(probe):
            return None
        hits = []
        for j in np.r_[probe[:: max(1, len(probe) // 4)], probe[-1]]:
            hj = float(r.yaw[j])
            p = agent._pts[j] + w * np.array([-math.sin(hj), math.cos(hj)])
            hit = _on_lane(rm, p, hj, want)
            if hit is None:
                return None
            hits.append(hit)
        # Where traffic in the target lane enters the manoeuvre's region: for the
        # opposite lane its point beside the return, else beside the ego.
        ref = hits[-1] if side == "opposite" else hits[0]
        if side != "opposite":
            x0, y0 = agent._pts[idx]
            s_o, _ = rm.lanes[ref[0]].local_coordinates(np.array([x0, y0]))
            ref = (ref[0], float(s_o))
        lane_w = w
        if self._closure is not None:
            base = self._base if self._base is not None else agent._pts
            _, lat, _, e_lat, _ = C.route_frame(agent, self._closure[0], base)
            sgn = 1.0 if w > 0 else -1.0
            need = float((sgn * lat + e_lat).max()) + 0.5 * cc.WIDTH + cfg.side_gap
            w = sgn * min(abs(w), max(need, 0.0))
        return dict(
            s_a=s_a, s_rear=s_rear, s_b=s_b, s_end=s_end, w=w, lane_w=lane_w, ref=ref
        )

    def _shifted(self, agent, plan) -> np.ndarray:
        r = agent.route
        s = r.s_cum
        up = _smooth((s - plan["s_a"]) / self.config.ramp)
        down = 1.0 - _smooth((s - plan["s_b"]) / self.config.ramp)
        f = np.minimum(up, down) * plan["w"]
        base = self._base if self._base is not None else agent._pts
        nrm = np.stack([-np.sin(r.yaw), np.cos(r.yaw)], axis=1)
        return base + f[:, None] * nrm

    def _clear(self, agent, plan, s_ego, i) -> bool:
        """No obstacle in the target lane's window and no walker on the path.

        NPC vehicles as described in the module docstring (the lane graph for
        those coming); any other obstacle (props, event cars; not the blocker
        ``i``, a snapshot row) whose footprint reaches the target lane's band
        over the window. Positions are taken in the frame of the unshifted route
        point nearest the ego (x along the route, y to its left).
        """
        cfg, scene = self.config, agent.scene
        snap = scene.snap
        k_blk = int(scene.traffic_k[i])
        v = agent.world.traffic.vehicles  # its lane graph: the ones coming
        vr = scene.index.vehicle_row  # NPC k -> its snapshot row
        v_pos, v_yaw, v_speed = snap.pos[vr], snap.yaw[vr], snap.speed[vr]
        base = self._base if self._base is not None else agent._pts
        x, y = float(base[agent._idx, 0]), float(base[agent._idx, 1])
        yaw = float(agent.route.yaw[agent._idx])
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = v_pos[:, 0] - x, v_pos[:, 1] - y
        along = dx * c + dy * s
        lat = -dx * s + dy * c
        w = plan["lane_w"]
        in_lane = snap.active[vr] & (np.abs(lat - w) < 0.5 * abs(w) + 0.6)
        if k_blk >= 0:
            in_lane[k_blk] = False
        head = np.cos(v_yaw - yaw)
        span = plan["s_end"] - s_ego
        if plan["side"] == "opposite":
            t_man = span / cfg.pass_speed
            if (in_lane & (along > -cfg.rear_min) & (along < span)).any():
                return False  # something in the lane over the manoeuvre
            # Oncoming along the lane graph (around bends and out of junctions).
            reach = _upstream(v, *plan["ref"], 200.0)
            if k_blk >= 0:
                reach[k_blk] = np.inf
            if (reach < v_speed * (t_man + cfg.oncoming_time) + 5.0).any():
                return False
        else:
            same = in_lane & (head > 0.5)
            ahead = same & (along > -cc.LENGTH) & (along < span + cfg.ahead_clear)
            ahead &= ~((along > cc.LENGTH) & (v_speed > agent.config.cruise_speed))
            if ahead.any():
                return False
            dist = _upstream(v, *plan["ref"], 150.0) - cc.LENGTH
            if k_blk >= 0:
                dist[k_blk] = np.inf
            if ((dist < cfg.rear_min) | (dist < v_speed * cfg.rear_time)).any():
                return False
        # Other obstacles (not NPC vehicles) reaching the target lane's band.
        o = scene.obstacles[~scene.is_traffic[scene.obstacles]]
        o = o[~np.isin(o, self._ignored(i))]
        if len(o):
            odx, ody = snap.pos[o, 0] - x, snap.pos[o, 1] - y
            o_along = odx * c + ody * s
            o_lat = -odx * s + ody * c
            rel = snap.yaw[o] - yaw
            he = snap.half_extent[o]
            e_lat = np.abs(np.sin(rel)) * he[:, 0] + np.abs(np.cos(rel)) * he[:, 1]
            e_lon = np.abs(np.cos(rel)) * he[:, 0] + np.abs(np.sin(rel)) * he[:, 1]
            band = np.abs(o_lat - w) - e_lat < 0.5 * abs(w) + 0.6
            lo = -cfg.rear_min if plan["side"] == "opposite" else -cc.LENGTH
            hi = span if plan["side"] == "opposite" else span + cfg.ahead_clear
            if (band & (o_along + e_lon > lo) & (o_along - e_lon < hi)).any():
                return False
        # Walkers on the shifted path; the ego's footprint along it clear of
        # every static obstacle (a closure's own members included).
        pts = self._shifted(agent, plan)
        r = agent.route
        sel = (r.s_cum >= s_ego) & (r.s_cum <= plan["s_end"] + 5.0)
        if self._closure is not None and sel.any():
            p = pts[sel]
            if not C.path_clear(agent, p, C.heading_of(p), cfg.clearance):
                return False
        k = scene.walkers
        if len(k) and sel.any():
            pos, vel = snap.pos[k], snap.vel[k, :2]
            samples = np.stack([pos[:, :2], pos[:, :2] + 2.0 * vel], axis=1)
            half = 0.5 * cc.WIDTH + cfg.walker_gap
            if G.in_corridor(samples, pts[sel], half).any():
                return False
        return True

    def _start(self, agent, plan, side) -> None:
        pts = self._shifted(agent, plan)
        self._base = agent._pts.copy()
        self._plan_now = plan
        self.phase, self.side = PASSING, side
        self.passes += 1
        set_points(agent, pts)

    def _restore(self, agent) -> None:
        if self._base is not None:
            set_points(agent, self._base)
        self._base = None
        self.phase, self.side = IDLE, ""
        self._wait, self.blocker, self._closure = 0.0, -1, None

    def _ignored(self, i: int):
        """The rows not braked for while passing: the closure's members, or ``i``."""
        return self._closure[0] if self._closure is not None else i

    def _passing(self, agent, x, y, yaw, s_ego, s1, t):
        plan = self._plan_now
        i = self.blocker
        if s_ego - 0.5 * cc.LENGTH > plan["s_end"]:
            self._restore(agent)
            return agent.vehicle_rule.hazard(agent, x, y, yaw, s1, s_ego)
        if s_ego < plan["s_b"]:
            self._follow(agent, plan, i)
        ign = self._ignored(i) if s_ego < plan["s_b"] else -1  # then behind
        hz = agent.vehicle_rule.hazard(agent, x, y, yaw, s1, s_ego, ignore=ign)
        front = s_ego + 0.5 * cc.LENGTH
        if front < plan["s_rear"] - 1.0:
            if hz >= 0 or not self._clear(agent, plan, s_ego, i):
                self.aborts += 1
                self._restore(agent)
                self._t_ok = t + self.config.cooldown
                return agent.vehicle_rule.hazard(agent, x, y, yaw, s1, s_ego)
        return hz

    def _follow(self, agent, plan, i) -> None:
        """A moving blocker: hold the offset until ``past`` beyond its front."""
        cfg, r, rm = self.config, agent.route, agent.world.road_map
        scene = agent.scene
        if i < 0 or not scene.snap.active[i]:
            return
        if scene.speed(i, agent.world.traffic) < 0.1:
            return
        s_blk = _route_s(agent, i)
        if s_blk is None:
            return
        half = float(scene.snap.half_extent[i, 0])
        s_b = s_blk + half + cfg.past
        if s_b < plan["s_b"] + 0.5:
            return
        end = s_b + cfg.ramp + cfg.junction_clear
        sel = (r.s_cum >= plan["s_b"]) & (r.s_cum <= end)
        if any(rm.lanes[int(ln)].junction_id >= 0 for ln in np.unique(r.lanes[sel])):
            return  # no room further on: return as planned
        plan.update(s_rear=s_blk - half, s_b=s_b, s_end=s_b + cfg.ramp)
        set_points(agent, self._shifted(agent, plan))


def _route_s(agent, i: int):
    """Route arc length [m] of snapshot row ``i``, or None off this stretch.

    The nearest unshifted route point from 30 behind the ego to 120 ahead, if
    within 5 m of the vehicle.
    """
    lo = max(agent._idx - 30, 0)
    base = agent.overtake._base
    pts = (base if base is not None else agent._pts)[lo : agent._idx + 120]
    if not len(pts):
        return None
    p = agent.scene.snap.pos[i]
    d2 = (pts[:, 0] - p[0]) ** 2 + (pts[:, 1] - p[1]) ** 2
    k = int(np.argmin(d2))
    if d2[k] > 25.0:
        return None
    return float(agent.route.s_cum[lo + k])


def set_points(agent, pts: np.ndarray) -> None:
    """Give the expert new dense route points (same count; planners keep heads)."""
    agent._pts = pts
    agent.near_planner.replace_points(pts)


def _on_lane(rm, p: np.ndarray, heading: float, want: float):
    """Find a lane centre near ``p`` running along ``want`` x ``heading``.

    Returns:
        ``(lane, s)`` of a non-junction lane whose centre line passes within 1 m
        of ``p``, or None.
    """
    for lid in rm.nearest_lanes(p, k=3):
        ln = rm.lanes[lid]
        if ln.junction_id >= 0:
            continue
        s, r = ln.local_coordinates(np.asarray(p, dtype=np.float64))
        if abs(float(r)) > 1.0 or not 0.0 < float(s) < ln.length:
            continue
        if math.cos(float(ln.heading_at(float(s))) - heading) * want > 0.7:
            return lid, float(s)
    return None


def _upstream(v, lane: int, s_ref: float, reach: float) -> np.ndarray:
    """Distance along the lane graph from each vehicle's front to a lane point.

    Returns:
        ``(N,)`` [m] to ``s_ref`` on ``lane`` for vehicles upstream of it within
        ``reach`` [m] (0 beside it), inf for the others.
    """
    g = v.graph
    off = {int(lane): float(s_ref)}  # distance from each lane's start to s_ref
    todo = [int(lane)]
    while todo:
        q = todo.pop()
        for p in g.pred[q, : g.n_pred[q]]:
            p = int(p)
            o = off[q] + float(g.length[p])
            if p in off or o - float(g.length[p]) > reach:
                continue
            off[p] = o
            todo.append(p)
    out = np.full(v.n, np.inf)
    lanes = np.fromiter(off, dtype=np.int64)
    k = np.flatnonzero(v.active & np.isin(v.lane, lanes))
    if len(k):
        o = np.array([off[int(x)] for x in v.lane[k]])
        d = o - v.s[k] - 0.5 * v.length[k]
        out[k] = np.where(d >= -0.5 * v.length[k], np.maximum(d, 0.0), np.inf)
    return out
