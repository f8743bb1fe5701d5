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
  (``LaneGraph.conflict``);
* no eligible vehicle that arrived earlier (first come, first served; ties by
  index) wants a conflicting connector;
* there is room beyond the connector (do not block the box), or the leader moves.

A grant is revoked if the light turns against a vehicle that can still stop, and
after 8 s if the vehicle still has not reached the line (anti-deadlock timeout).
Vehicles without a grant get a virtual stop at the lane end.
"""

from __future__ import annotations

import numpy as np

from sim.traffic.signals import GREEN, RED, YELLOW

_GO, _STOP = 1, 2
GRANT_TIMEOUT = 8.0  # [s]
STOP_SIGN_REACH = 3.0  # the front must be this close to the line when stopped [m]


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

    Returns:
        ``(lanes, owners)``, both ``(C,)`` int.
    """
    g, st = veh.graph, veh.state
    act = veh.active
    on = np.nonzero(act & g.is_conn[veh.lane])[0]
    tail = np.nonzero(act & g.is_conn[veh.prev] & (veh.s < 0.5 * veh.length + 1.0))[0]
    nx = np.nonzero(act & (st.claim >= 0))[0]
    lanes = np.concatenate([veh.lane[on], veh.prev[tail], st.claim[nx]])
    return lanes, np.concatenate([on, tail, nx])


def apply(veh, t: float, signals, d: np.ndarray, gap_lead, v_lead) -> np.ndarray:
    """Update grants; return where each vehicle must stop.

    Args:
        veh: the ``Vehicles``.
        t: time [s].
        signals: the ``SignalController``.
        d: ``(N,)`` distance from each front to its lane end [m].
        gap_lead, v_lead: ``(N,)`` gap [m] and speed [m/s] of the leader.

    Returns:
        ``(N,)`` distance [m] from the front to a line it must stop at (inf: none).
    """
    g, st, p = veh.graph, veh.state, veh.config.idm
    lane, v, nxt = veh.lane, veh.speed, veh.path[:, 1]
    at_app = veh.active & ~g.is_conn[lane] & g.is_conn[nxt]
    law = veh.law_abiding
    v2 = 0.5 * v * v
    need_line = v2 / np.maximum(d, 0.05)  # deceleration to stop at the line
    setback = g.setback[lane]  # where the front stops before the line [m]
    need = v2 / np.maximum(d - setback, 0.05)  # ... to stop there
    light = signals.lane_light[lane]
    has_light = light >= 0
    if signals.n_lights:
        ls = np.where(has_light, signals.states[np.maximum(light, 0)], GREEN)
    else:
        ls = np.full(veh.n, GREEN)
    st.red = has_light & (ls != GREEN)
    ruled = at_app & has_light & law & (d > 0.0)
    yl = ruled & (ls == YELLOW)
    undecided = yl & (st.yellow == 0)
    if undecided.any():
        ttc = signals.times_to_change()[np.maximum(light, 0)]
        go = (need > p.comfort_decel) & ((d < v * ttc) | (need_line > p.max_decel))
        st.yellow[undecided] = np.where(go[undecided], _GO, _STOP)
    st.yellow[~yl] = 0
    light_stop = ruled & (
        ((ls == RED) & (need_line <= p.max_decel)) | (yl & (st.yellow == _STOP))
    )
    sign = at_app & (g.stop_sign[lane] >= 0) & law & ~st.stop_done & (d > -0.1)
    done = sign & (v < 0.05) & (d < setback + STOP_SIGN_REACH)
    st.stop_done |= done
    rule_stop = light_stop | (sign & ~done)
    # Revoke grants the light now forbids, and stale ones (anti-deadlock timeout).
    held = (st.claim >= 0) & at_app
    stale = held & (t - st.grant_t > GRANT_TIMEOUT) & (v < 0.5) & (d > 0.5)
    st.claim[(held & rule_stop) | stale] = -1
    d_req = np.maximum(20.0, v * v / (2.0 * p.comfort_decel) + 15.0)
    want = at_app & (st.claim < 0) & (d < d_req)
    st.arrival[want & ~np.isfinite(st.arrival)] = t
    e = np.nonzero(want & ~rule_stop)[0]
    if len(e):
        ce = nxt[e]
        cl_lane, cl_own = claims(veh)
        conf = g.conflict[ce]  # (E, n)
        blocked = (conf[:, cl_lane] & (cl_own[None, :] != e[:, None])).any(1)
        room = (gap_lead[e] >= d[e] + g.length[ce] + veh.length[e] + 1.0) | (
            v_lead[e] > 1.0
        )
        arr = st.arrival[e]
        earlier = (arr[None, :] < arr[:, None]) | (
            (arr[None, :] == arr[:, None]) & (e[None, :] < e[:, None])
        )
        outranked = (conf[:, ce] & earlier).any(1)
        won = e[~blocked & room & ~outranked]
        st.claim[won] = nxt[won]
        st.grant_t[won] = t
    # A front already past the line without a grant (spawned there) just goes.
    past = at_app & (st.claim < 0) & (d <= 0.0)
    st.claim[past] = nxt[past]
    st.grant_t[past] = t
    hold = at_app & (st.claim < 0) & ((d < d_req) | rule_stop)
    # Stop `setback` before the lane end (more where crossing traffic passes
    # close), or right at the line when braking that early is impossible.
    at = np.where(need <= p.max_decel, d - setback + p.stop_margin, d)
    return np.where(hold, at, np.inf)


def entered_lane(veh, i: np.ndarray) -> None:
    """Vehicles ``i`` just moved onto a new lane: reset their per-lane state."""
    veh.state.clear(i)


def after_move(veh, dt: float, signals) -> None:
    """Stuck timers: stopped vehicles not held by a red/yellow light count up."""
    moving = veh.speed > 0.3
    keep = moving | veh.state.red | ~veh.active
    veh.stuck = np.where(keep, 0.0, veh.stuck + dt)
