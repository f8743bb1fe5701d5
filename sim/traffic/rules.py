"""Right-of-way rules of the NPC vehicles: lights, stop signs, junction admission.

A vehicle on an incoming lane (its next path lane is a junction connector) may
cross the lane's end only while it holds a *grant* for that connector. A request
opens within ``max(20 m, v^2 / (2 b) + 15 m)`` of the line; it is granted when

* the light (if any) lets it go: green, or yellow while it cannot stop comfortably
  (``v^2 / 2d > comfort_decel``) yet reaches the line before red; red stops it
  unless it cannot stop even at ``max_decel``;
* a stop sign (if any) has been obeyed: the vehicle stood still (< 0.05 m/s) with
  its front within 3 m of the line;
* no other vehicle occupies or holds a grant for a conflicting connector
  (``LaneGraph.conflict``; for trucks also ``LaneGraph.swing``: neighbouring
  lanes turning differently);
* no eligible vehicle that arrived earlier (first come, first served; ties by
  index) wants a conflicting connector;
* there is room beyond the connector for the whole vehicle (do not block the
  box), now (``ROOM_AHEAD`` = 0 s of a moving leader's travel counted: a leader
  that merely moved let vehicles stop with their tails in the box on Town05's
  16 m links, closing gridlock cycles around blocks).

A grant is revoked if the light turns against a vehicle that can still stop, and
after 8 s if the vehicle still has not reached the line (anti-deadlock timeout).
Vehicles without a grant get a virtual stop at the lane end.
"""

from __future__ import annotations

import numpy as np

from sim.traffic.signals import GREEN, RED, YELLOW

GO, STOP = 1, 2  # yellow decisions
GRANT_TIMEOUT = 8.0  # [s]
LONG_VEHICLE = 6.0  # vehicles longer than this swing their tails in turns [m]
YELLOW_MARGIN = 0.5  # go on yellow only if the line is reached this long before red [s]
STOP_SIGN_REACH = 3.0  # the front must be this close to the line when stopped [m]
ROOM_AHEAD = 0.0  # a moving leader's travel counted as room [s] (none)


class RuleState:
    """Per-vehicle right-of-way bookkeeping.

    Attributes:
        claim: ``(N,)`` connector lane the vehicle is granted, -1 if none.
        grant_t: ``(N,)`` when the grant was given [s].
        arrival: ``(N,)`` when the request opened [s] (inf: none).
        yellow: ``(N,)`` int8 decision at the current yellow (0 none, 1 go, 2 stop).
        stop_done: ``(N,)`` bool, stopped at this lane's stop sign.
        red: ``(N,)`` bool, the vehicle's current lane has a non-green light.
    """

    def __init__(self, n: int) -> None:
        self.claim = np.full(n, -1, dtype=np.int64)
        self.grant_t = np.zeros(n)
        self.arrival = np.full(n, np.inf)
        self.yellow = np.zeros(n, dtype=np.int8)
        self.stop_done = np.zeros(n, dtype=bool)
        self.red = np.zeros(n, dtype=bool)

    def clear(self, i: np.ndarray) -> None:
        """Forget everything about vehicles ``i`` (entered a new lane, respawned)."""
        self.claim[i] = -1
        self.arrival[i] = np.inf
        self.yellow[i] = 0
        self.stop_done[i] = False


def claims(veh) -> tuple[np.ndarray, np.ndarray]:
    """Connector lanes held by vehicles (occupied by body or tail, or granted).

    The connectors under an ego's box count as held too (owner -1), and those
    after its lane once it is about to enter (``obstacles._entering``: faster
    than 1 m/s, front within its braking distance of the line), so no NPC is
    granted a connector that crosses the path of an ego in or entering the
    junction.

    Returns:
        ``(lanes, owners)``, both ``(C,)`` int.
    """
    g, st = veh.graph, veh.state
    act = veh.active
    on = (act & g.is_conn[veh.lane]).nonzero()[0]
    tail = (act & g.is_conn[veh.prev] & (veh.s < 0.5 * veh.length + 1.0)).nonzero()[0]
    nx = (act & (st.claim >= 0)).nonzero()[0]
    ego = np.asarray(getattr(veh, "ego_connectors", ()), dtype=np.int64)
    lanes = np.concatenate([veh.lane[on], veh.prev[tail], st.claim[nx], ego])
    owners = np.concatenate([on, tail, nx, np.full(len(ego), -1, dtype=np.int64)])
    return lanes, owners


def apply(veh, t: float, signals, d: np.ndarray, gap_lead, v_lead) -> np.ndarray:
    """Update grants; return where each vehicle must stop.

    Args:
        veh: the ``Vehicles``.
        t: time [s].
        signals: the ``SignalController``.
        d: ``(N,)`` distance from each front to its lane end [m].
        gap_lead: ``(N,)`` gap to the nearest leader or obstacle ahead [m].
        v_lead: ``(N,)`` its speed [m/s].

    Returns:
        ``(N,)`` distance [m] from the front to a line it must stop at (inf: none).
    """
    g, st, p = veh.graph, veh.state, veh.config.idm
    ls_all = signals.lane_state[veh.lane]
    st.red = ls_all != GREEN
    out = np.full(veh.n, np.inf)
    a = (veh.active & g.enters_junction[veh.lane]).nonzero()[0]  # approaching
    if len(a) == 0:
        return out
    la, v, da, c = veh.lane[a], veh.speed[a], d[a], veh.path[a, 1]
    law = veh.law_abiding[a]
    v2 = 0.5 * v * v
    setback = g.setback[la]  # where the front stops before the line [m]
    need_line = v2 / np.maximum(da, 0.05)  # deceleration to stop at the line
    need = v2 / np.maximum(da - setback, 0.05)  # ... to stop at the setback
    ls = ls_all[a]
    lit = (ls != GREEN) & (da > 0.0) & law
    yd = st.yellow[a]
    rule_stop = np.zeros(len(a), dtype=bool)
    if np.count_nonzero(lit):
        yl = lit & (ls == YELLOW)
        undecided = yl & (yd == 0)
        if np.count_nonzero(undecided):
            ttc = signals.times_to_change()[signals.lane_light[la]]
            reach = da < v * (ttc - YELLOW_MARGIN)
            go = (need > p.comfort_decel) & (reach | (need_line > p.max_decel))
            yd[undecided] = np.where(go[undecided], GO, STOP)
        red = ls == RED
        rule_stop = lit & ((red & (need_line <= p.max_decel)) | (yl & (yd == STOP)))
        yd[~lit] = 0  # a go decision holds into red until the line
    else:
        yd[:] = 0
    st.yellow[a] = yd
    signed = g.stop_sign[la] >= 0
    if np.count_nonzero(signed):
        sign = signed & law & ~st.stop_done[a] & (da > -0.1)
        done = sign & (v < 0.05) & (da < setback + STOP_SIGN_REACH)
        st.stop_done[a[done]] = True
        rule_stop |= sign & ~done
    # Revoke grants the light now forbids, and stale ones (anti-deadlock timeout).
    cl = st.claim[a]
    stale = (t - st.grant_t[a] > GRANT_TIMEOUT) & (v < 0.5) & (da > 0.5)
    cl[(cl >= 0) & (rule_stop | stale)] = -1
    d_req = np.maximum(20.0, v2 / p.comfort_decel + 15.0)
    want = (cl < 0) & (da < d_req)
    arr = st.arrival[a]
    arr[want & (arr == np.inf)] = t
    st.arrival[a] = arr
    st.claim[a] = cl
    el = (want & ~rule_stop).nonzero()[0]
    if len(el):
        e, ce = a[el], c[el]
        cl_lane, cl_own = claims(veh)
        own_len = np.where(cl_own >= 0, veh.length[np.maximum(cl_own, 0)], 0.0)
        long_e = veh.length[e] > LONG_VEHICLE
        conf = g.conflict[ce]  # (E, n_lanes)
        sw = g.swing[ce]
        c_cl = conf[:, cl_lane] | (
            sw[:, cl_lane] & (long_e[:, None] | (own_len > LONG_VEHICLE))
        )
        blocked = (c_cl & (cl_own[None, :] != e[:, None])).any(1)
        span = da[el] + g.length[ce] + veh.length[e] + 1.0  # room needed [m]
        room = gap_lead[e] >= span
        # A moving leader: room once it has driven on for ROOM_AHEAD s.
        room |= (v_lead[e] > 1.0) & (gap_lead[e] + ROOM_AHEAD * v_lead[e] >= span)
        ae = arr[el]
        earlier = (ae[None, :] < ae[:, None]) | (
            (ae[None, :] == ae[:, None]) & (e[None, :] < e[:, None])
        )
        c_e = conf[:, ce] | (sw[:, ce] & (long_e[:, None] | long_e[None, :]))
        outranked = (c_e & earlier).any(1)
        won = el[~blocked & room & ~outranked]
        cl[won] = c[won]
        st.grant_t[a[won]] = t
    # A front already past the line without a grant (spawned there) just goes.
    past = (cl < 0) & (da <= 0.0)
    if np.count_nonzero(past):
        cl[past] = c[past]
        st.grant_t[a[past]] = t
    st.claim[a] = cl
    hold = (cl < 0) & ((da < d_req) | rule_stop)
    # Stop `setback` before the lane end (more where crossing traffic passes
    # close), or right at the line when braking that early is impossible.
    at = np.where(need <= p.max_decel, da - setback + p.stop_margin, da)
    out[a] = np.where(hold, at, np.inf)
    return out


def entered_lane(veh, i: np.ndarray) -> None:
    """Vehicles ``i`` just moved onto a new lane: reset their per-lane state."""
    veh.state.clear(i)


def after_move(veh, dt: float) -> None:
    """Stuck timers: progress-based, paused while a red or yellow light holds.

    A vehicle that has driven ``config.stuck_progress`` since its timer last
    reset starts again from zero; otherwise its timer counts up (creeping in a
    jam does not reset it), except while its lane's light is not green.
    """
    prog = (veh.odo - veh.anchor > veh.config.stuck_progress) | ~veh.active
    if np.count_nonzero(prog):
        veh.anchor[prog] = veh.odo[prog]
        veh.stuck[prog] = 0.0
    veh.stuck[~(prog | veh.state.red)] += dt
