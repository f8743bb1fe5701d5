"""NPC lane changes: MOBIL decisions, a blinker, and a smooth lateral path.

Where a lane has a same-direction neighbour (``LaneGraph.left`` / ``right``,
outside junctions), every ``LaneChangeParams.every`` vehicle steps each vehicle
weighs a move to either side with MOBIL (Kesting, Treiber, Helbing 2007):

* incentive: ``a_new - a_old + p (da_new_follower + da_old_follower) > a_th``,
  accelerations from the IDM against the leader (or a blocking ego, pedestrian
  or static obstacle) in each lane; ``p`` is ``politeness``; a keep-right bias
  lowers the threshold to the right and raises it to the left;
* safety: the new follower would brake at most ``safe_decel``, both bumper gaps
  in the target lane are at least ``min_gap``, no ego, pedestrian or static
  obstacle blocks the target lane from ``ego_rear + 2 s x ego speed`` behind to
  2 m ahead of the body, and the old lane's leader is far enough that the body
  clears the old lane (``CLEAR_U`` of the path) before reaching it;
* a planned turn: a vehicle reaching a lane into a junction picks, with
  probability ``turn_plan``, a connector of any lane of its road; if it leaves a
  neighbour lane, moves towards it get ``mandatory`` extra incentive and moves
  away are refused (the plan is dropped when the lane runs out).

A move is signalled first (``blinker``: +1 left, -1 right) for ``signal_time``;
it starts only if still wanted and safe then, at most one per target lane per
decision. At the start the vehicle's lane state moves to the target lane (arc
length mapped by the lane lengths and projected); its drawn pose keeps a lateral
offset ``d0`` that decays along the path as ``d0 (1 - q(u))`` with the quintic
smooth step ``q(u) = 10u^3 - 15u^4 + 6u^5`` (zero slope and curvature at both
ends), ``u`` = distance since the start over ``max(min_length, v x duration)``
(or time over ``pull_out_time``, whichever is further: a vehicle stopped behind
an obstacle still pulls out), and the heading turns by ``atan(d offset / ds)``.
During the move the vehicle also stays in the old lane as a shadow leader entry
(followers there keep braking for it), and until ``u >= CLEAR_U`` it still
follows the old lane's leader and obstacles. Moves end at least ``end_margin``
before the lane's end, never on a connector or with a junction grant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

_BIG = 1.0e4  # key stride per lane (as sim.traffic.vehicles)
CLEAR_U = 0.65  # path fraction after which the body has left the old lane
_LEFT, _RIGHT = 1, -1


@dataclass(frozen=True)
class LaneChangeParams:
    """Lane-change behaviour of the NPC vehicles.

    Attributes:
        enabled: False: no lane changes.
        politeness: MOBIL's ``p`` (weight of the followers' accelerations).
        threshold: MOBIL's ``a_th`` [m/s^2].
        keep_right: bias [m/s^2]: the threshold is ``a_th - bias`` to the right,
            ``a_th + bias`` to the left.
        safe_decel: the new follower may have to brake at most this hard [m/s^2].
        min_gap: least bumper gap to the new leader and follower [m].
        duration: the path is ``speed x duration`` long [s] ...
        min_length: ... and at least this long [m].
        pull_out_time: the path progresses at least ``1 / pull_out_time`` per s.
        signal_time: the blinker is on this long before the move [s].
        signal_timeout: an unanswered signal is dropped after this long [s].
        cooldown: least time between the starts of two moves of a vehicle [s].
        start_margin: the rear must be this far into the lane [m].
        end_margin: a move ends at least this far before the lane's end [m].
        turn_plan: probability of planning a turn from a neighbour lane.
        mandatory: incentive bonus [m/s^2] of moves towards a planned turn.
        ego_rear: clearance behind the body to egos and obstacles in the target
            lane, plus 2 s of the fastest ego's speed [m].
        every: decisions every this many vehicle steps.
    """

    enabled: bool = True
    politeness: float = 0.3
    threshold: float = 0.3
    keep_right: float = 0.1
    safe_decel: float = 3.0
    min_gap: float = 2.0
    duration: float = 3.0
    min_length: float = 8.0
    pull_out_time: float = 4.0
    signal_time: float = 1.0
    signal_timeout: float = 8.0
    cooldown: float = 6.0
    start_margin: float = 5.0
    end_margin: float = 15.0
    turn_plan: float = 0.5
    mandatory: float = 5.0
    ego_rear: float = 10.0
    every: int = 8


class LaneChangeState:
    """Per-vehicle lane-change bookkeeping (``Vehicles.lc``).

    Attributes:
        from_lane: ``(N,)`` lane being left, -1 when not changing.
        ratio: ``(N,)`` old over new lane length (arc length on the old lane).
        d0: ``(N,)`` lateral offset at the start [m], left positive.
        odo0, t0: ``(N,)`` odometer [m] and time [s] at the start.
        length: ``(N,)`` path length [m].
        target: ``(N,)`` lane signalled for, -1 if none; ``signal_t``: since [s].
        last_t: ``(N,)`` start of the last move [s].
        want, want_conn: ``(N,)`` lane needed for a planned turn and the
            connector from it, -1 if none.
        allowed: ``(N,)`` bool, may change lanes (False for vehicles placed by a
            scenario until traffic respawns them).
        hold_until: ``(N,)`` no decisions before this time (driven by actions) [s].
        count: moves started since reset; ``count_turn``: of them towards a
            planned turn.
    """

    def __init__(self, n: int) -> None:
        self.from_lane = np.full(n, -1, dtype=np.int64)
        self.ratio = np.ones(n)
        self.d0 = np.zeros(n)
        self.odo0 = np.zeros(n)
        self.t0 = np.zeros(n)
        self.length = np.ones(n)
        self.target = np.full(n, -1, dtype=np.int64)
        self.signal_t = np.full(n, np.inf)
        self.last_t = np.full(n, -np.inf)
        self.want = np.full(n, -1, dtype=np.int64)
        self.want_conn = np.full(n, -1, dtype=np.int64)
        self.allowed = np.ones(n, dtype=bool)
        self.hold_until = np.full(n, -np.inf)
        self.count = 0
        self.count_turn = 0
        self.n_changing = 0
        self.idx = np.zeros(0, dtype=np.int64)  # vehicles in a move
        self.moving = (self.d0[:0], self.length[:0], self.odo0[:0], self.t0[:0])
        self.conns: dict[int, list] = {}  # lane -> (lane of its road, connector)
        self.t = 0.0  # time of the last vehicle step [s]


def clear(veh, i: np.ndarray) -> None:
    """Forget the moves, signals and plans of vehicles ``i`` (placed, respawned)."""
    st = veh.lc
    st.from_lane[i] = -1
    st.target[i] = -1
    st.signal_t[i] = np.inf
    st.want[i] = -1
    st.want_conn[i] = -1
    veh.blinker[i] = 0
    veh.lane_offset[i] = 0.0
    _reindex(st)


def _reindex(st) -> None:
    st.idx = i = (st.from_lane >= 0).nonzero()[0]
    st.n_changing = len(i)
    st.moving = (st.d0[i], st.length[i], st.odo0[i], st.t0[i])  # per move, fixed


def changing(veh) -> np.ndarray:
    """Indices of the vehicles in a move."""
    return veh.lc.idx


def _progress(veh, i: np.ndarray, tau: float = 0.0) -> np.ndarray:
    st, p = veh.lc, veh.lc_params
    u_d = (veh.odo[i] + veh.speed[i] * tau - st.odo0[i]) / st.length[i]
    u_t = (st.t + tau - st.t0[i]) / p.pull_out_time
    return np.clip(np.maximum(u_d, u_t), 0.0, 1.0)


def _side_of(g, lane: int, want: int) -> int:
    for side, nxt in ((_LEFT, g.left), (_RIGHT, g.right)):
        x = lane
        for _ in range(8):
            x = int(nxt[x])
            if x < 0:
                break
            if x == want:
                return side
    return 0


def _group(g, lane: int) -> list[int]:
    out, x = [lane], lane
    for _ in range(8):
        x = int(g.left[x])
        if x < 0 or x in out:
            break
        out.append(x)
    x = lane
    for _ in range(8):
        x = int(g.right[x])
        if x < 0 or x in out:
            break
        out.append(x)
    return out


def entered_lane(veh, i: np.ndarray) -> None:
    """Vehicles ``i`` just entered a lane: drop old plans, maybe plan a turn."""
    st, p, g = veh.lc, veh.lc_params, veh.graph
    st.want[i] = -1
    st.want_conn[i] = -1
    if not p.enabled or p.turn_plan <= 0.0:
        return
    lane = veh.lane[i]
    cand = i[
        g.enters_junction[lane]
        & ((g.left[lane] >= 0) | (g.right[lane] >= 0))
        & st.allowed[i]
    ]
    cache = st.conns
    for k in cand:
        if veh.rng.random() >= p.turn_plan:
            continue
        lane_k = int(veh.lane[k])
        every = cache.get(lane_k)
        if every is None:
            every = cache[lane_k] = [
                (w, int(c)) for w in _group(g, lane_k) for c in g.succ[w, : g.n_succ[w]]
            ]
        conns = [wc for wc in every if not veh.blocked[wc[1]]]
        if not conns:
            continue
        w, c = conns[int(veh.rng.integers(len(conns)))]
        if w != lane_k:
            st.want[k], st.want_conn[k] = w, c


def _idm(veh, v, v0, gap, dv):
    """IDM acceleration [m/s^2] of followers at ``v`` behind a gap [m] (inf: free)."""
    q = veh.config.idm
    x = v / v0
    free = q.accel * (1.0 - x * x * x * x)
    s_star = q.min_gap + np.maximum(v * q.headway + v * dv * veh._inv_sq, 0.0)
    inter = np.where(np.isfinite(gap), s_star / np.maximum(gap, 0.05), 0.0)
    return free - q.accel * inter * inter


def _table(veh):
    """Sorted keys ``lane * _BIG + s`` of bodies and shadows, and their owners."""
    act = veh.active
    ar = veh._ar
    parts = [np.where(act, veh.lane, -2) * _BIG + veh.s]
    owns = [ar]
    ch = changing(veh)
    if len(ch):
        parts.append(veh.lc.from_lane[ch] * _BIG + veh.s[ch] * veh.lc.ratio[ch])
        owns.append(ch)
    parts.append(np.array([-np.inf, np.inf]))
    owns.append(np.array([-1, -1]))
    key = np.concatenate(parts)
    order = key.argsort(kind="stable")
    return key[order], np.concatenate(owns)[order]


def old_lane_leaders(veh, key, own, gap: np.ndarray, lead: np.ndarray) -> None:
    """Changing vehicles before ``CLEAR_U`` also follow the old lane's leader.

    Updates ``gap`` [m] and ``lead`` (leader index) in place; ``key``/``own`` are
    the sorted leader table of ``Vehicles._leaders``.
    """
    ch = changing(veh)
    if not len(ch):
        return
    ch = ch[_progress(veh, ch) < CLEAR_U]
    if not len(ch):
        return
    st = veh.lc
    base = st.from_lane[ch] * _BIG
    s_old = veh.s[ch] * st.ratio[ch]
    idx = key.searchsorted(base + s_old, side="right")
    j = own[idx]
    mine = j == ch
    idx = idx + mine
    j = own[idx]
    rel = key[idx] - base
    ok = (rel < _BIG) & (j >= 0)
    g = np.where(ok, rel - veh._half[np.maximum(j, 0)] - s_old - veh._half[ch], np.inf)
    closer = g < gap[ch]
    if np.count_nonzero(closer):
        gap[ch[closer]] = g[closer]
        lead[ch[closer]] = j[closer]


def old_lane_obstacles(veh, first, last, gap: np.ndarray) -> None:
    """Changing vehicles before ``CLEAR_U`` keep their old lane's obstacles."""
    ch = changing(veh)
    if not len(ch):
        return
    ch = ch[_progress(veh, ch) < CLEAR_U]
    if not len(ch):
        return
    row = veh._cls_row[ch, 0] + veh.lc.from_lane[ch]
    front = veh.s[ch] * veh.lc.ratio[ch] + veh._half[ch]
    f, lst = first[row], last[row]
    g = np.where(f >= front - 0.5, f - front, np.where(lst >= front - 0.5, 0.0, np.inf))
    np.minimum(gap[ch], np.maximum(g, 0.0), out=g)
    gap[ch] = g


def offsets(veh, xyz: np.ndarray, yaw: np.ndarray, taus: np.ndarray) -> np.ndarray:
    """Shift the drawn poses of changing vehicles onto their lateral path.

    Args:
        veh: the ``Vehicles``.
        xyz: ``(R, 3, N, 3)`` C-contiguous centre, ahead and behind points [m]
            (``sim.traffic.poses``); the centres are shifted in place.
        yaw: ``(R, N)`` C-contiguous centre-line headings [rad], turned in place.
        taus: ``(R,)`` time of each row since the last vehicle step [s]
            (``draw_ahead``; 0 for the step's own poses).

    Returns:
        ``(R, C)`` lateral offsets [m] of the ``C`` changing vehicles
        (``changing``), left positive.
    """
    st, p = veh.lc, veh.lc_params
    ch = st.idx
    d0, length, odo0, t0 = st.moving
    tau = taus[:, None]
    # _progress, on the per-move values gathered when the moves changed.
    u_d = (veh.odo[ch] + veh.speed[ch] * tau - odo0) / length
    u_t = (st.t + tau - t0) / p.pull_out_time
    u = np.clip(np.maximum(u_d, u_t), 0.0, 1.0)
    uu = u * u
    q = uu * u * (10.0 - 15.0 * u + 6.0 * uu)
    dq = 30.0 * uu * (1.0 - u) * (1.0 - u)
    off = d0 * (1.0 - q)
    slope = -d0 * dq / length
    if not (xyz.flags.c_contiguous and yaw.flags.c_contiguous):
        raise ValueError("expected C-contiguous xyz and yaw (flat views)")
    n = yaw.shape[1]
    rows = np.arange(len(taus))[:, None]
    iy = (rows * n + ch).ravel()  # flat indices of (row, vehicle) in yaw ...
    ix = (rows * (9 * n) + 3 * ch).ravel()  # ... and of the centres' x in xyz
    flat_y, flat_p = yaw.reshape(-1), xyz.reshape(-1)
    h = flat_y[iy]
    o = off.ravel()
    flat_p[ix] = flat_p[ix] - o * np.sin(h)
    flat_p[ix + 1] = flat_p[ix + 1] + o * np.cos(h)
    flat_y[iy] = h + np.arctan(slope.ravel())
    return off


def step(veh, t: float, lead, obs, egos) -> None:
    """End finished moves; every ``every`` steps decide, signal and start moves.

    Args:
        veh: the ``Vehicles`` (after this step's integration and lane advance).
        t: time at the end of the step [s].
        lead: ``(gap, speed)``, ``(N,)`` each: the leader ahead [m], [m/s].
        obs: ``(gap, speed)`` of the nearest ego, pedestrian or static obstacle
            ahead; MOBIL weighs the nearer of the two.
        egos: ``VehicleState`` of every ego.
    """
    st, p = veh.lc, veh.lc_params
    st.t = t
    if st.n_changing:
        ch = changing(veh)
        done = ch[_progress(veh, ch) >= 1.0]
        if len(done):
            st.from_lane[done] = -1
            veh.blinker[done] = 0
            veh.lane_offset[done] = 0.0
            _reindex(st)
    if not p.enabled or veh._tick % p.every != 3:
        return
    obs_first = obs[0] < lead[0]
    gap_cur = np.where(obs_first, obs[0], lead[0])
    v_cur = np.where(obs_first, obs[1], lead[1])
    _decide(veh, t, gap_cur, v_cur, egos)


def _decide(veh, t: float, gap_cur, v_cur, egos) -> None:
    g, st, p = veh.graph, veh.lc, veh.lc_params
    lane, s, v, half = veh.lane, veh.s, veh.speed, veh._half
    length = np.maximum(p.min_length, v * p.duration)
    room = veh._lane_len - s - half - length - p.end_margin
    # A planned turn that can no longer be reached is dropped.
    late = (st.want >= 0) & (room < 0.0)
    st.want[late] = -1
    has = (g.left[lane] >= 0) | (g.right[lane] >= 0)
    cand = veh.active & st.allowed & (st.from_lane < 0) & has & (room > 0.0)
    cand &= (s - half > p.start_margin) & (t - st.last_t > p.cooldown)
    cand &= (veh.state.claim < 0) & (t >= st.hold_until) & (st.want != lane)
    c = cand.nonzero()[0]
    signalling = (st.target >= 0) & (st.from_lane < 0)
    drop = signalling & ~cand
    if np.count_nonzero(drop):
        st.target[drop], st.signal_t[drop], veh.blinker[drop] = -1, np.inf, 0
    if not len(c):
        return
    key, own = _table(veh)
    sides = np.array([_LEFT, _RIGHT])
    ci = np.repeat(c, 2)
    side = np.tile(sides, len(c))
    tgt = np.where(side == _LEFT, g.left[lane[ci]], g.right[lane[ci]])
    ok = tgt >= 0
    ci, side, tgt = ci[ok], side[ok], tgt[ok]
    if not len(ci):
        return
    ok = ~veh.blocked[tgt]
    toward = np.zeros(len(ci))
    wq = (st.want[ci] >= 0).nonzero()[0]
    for k in wq:
        d = _side_of(g, int(lane[ci[k]]), int(st.want[ci[k]]))
        toward[k] = 1.0 if d == side[k] else -1.0
    ok &= toward >= 0.0
    v0 = veh._v0
    vi, hi, li = v[ci], half[ci], length[ci]
    ratio = g.length[tgt] / g.length[lane[ci]]
    s_t = s[ci] * ratio
    inf = np.inf
    # New leader: in the target lane, else on its first successor.
    base = tgt * _BIG
    idx = key.searchsorted(base + s_t, side="right")
    rel, j = key[idx] - base, own[idx]
    in_t = rel < _BIG
    jl = np.maximum(j, 0)
    gap_l = np.where(in_t, rel - half[jl] - s_t - hi, inf)
    nxt = g.succ[tgt, 0]
    idx2 = key.searchsorted(nxt * _BIG, side="left")
    rel2, j2 = key[idx2] - nxt * _BIG, own[idx2]
    in_n = ~in_t & (rel2 < _BIG) & (j2 >= 0)
    jl = np.where(in_n, np.maximum(j2, 0), jl)
    gap_l = np.where(
        in_n, g.length[tgt] - s_t - hi + rel2 - half[np.maximum(j2, 0)], gap_l
    )
    v_l = np.where(in_t | in_n, v[jl], 0.0)
    # New follower: in the target lane, else at the end of its first predecessor.
    idx = key.searchsorted(base + s_t, side="left") - 1
    rel, j = key[idx] - base, own[idx]
    in_t = (rel >= 0.0) & (rel < _BIG) & (j >= 0)
    jf = np.maximum(j, 0)
    gap_f = np.where(in_t, s_t - hi - rel - half[jf], inf)
    prv = g.pred[tgt, 0]
    pb = np.maximum(prv, 0) * _BIG
    idx2 = key.searchsorted(pb + 0.5 * _BIG, side="left") - 1
    rel2, j2 = key[idx2] - pb, own[idx2]
    in_p = ~in_t & (prv >= 0) & (rel2 >= 0.0) & (rel2 < _BIG) & (j2 >= 0)
    jf = np.where(in_p, np.maximum(j2, 0), jf)
    gap_f = np.where(
        in_p,
        s_t - hi + g.length[np.maximum(prv, 0)] - rel2 - half[np.maximum(j2, 0)],
        gap_f,
    )
    has_f = in_t | in_p
    # Old follower, in our own lane.
    ob = lane[ci] * _BIG
    idx = key.searchsorted(ob + s[ci], side="left") - 1
    rel, j = key[idx] - ob, own[idx]
    has_o = (rel >= 0.0) & (rel < _BIG) & (j >= 0) & (j != ci)
    jo = np.maximum(j, 0)
    gap_o = s[ci] - hi - rel - half[jo]
    # Egos, pedestrians and static obstacles in the target lane.
    gap_x = np.full(len(ci), inf)
    tab = veh._table
    if tab is not None:
        first, last = tab[0], tab[1]
        row = veh._cls_row[ci, 0] + tgt
        f, lst = first[row], last[row]
        front = s_t + hi
        fast = max((abs(float(e.speed)) for e in egos), default=0.0)
        rear = s_t - hi - p.ego_rear - 2.0 * fast
        ok &= ~((f <= front + 2.0) & (lst >= rear))
        gap_x = np.where(f >= front, f - front, inf)
    obs_first = gap_x < gap_l
    gap_n = np.where(obs_first, gap_x, gap_l)
    v_n = np.where(obs_first, 0.0, v_l)
    v0i = v0[ci]
    a_old = _idm(veh, vi, v0i, gap_cur[ci], vi - v_cur[ci])
    a_new = _idm(veh, vi, v0i, gap_n, vi - v_n)
    vf = v[jf]
    a_f_new = np.where(has_f, _idm(veh, vf, v0[jf], gap_f, vf - vi), 0.0)
    a_f_old = np.where(has_f, veh.accel[jf], 0.0)
    vo = v[jo]
    gap_o_new = gap_o + 2.0 * hi + gap_cur[ci]
    a_o_new = np.where(has_o, _idm(veh, vo, v0[jo], gap_o_new, vo - v_cur[ci]), 0.0)
    a_o_old = np.where(has_o, veh.accel[jo], 0.0)
    inc = a_new - a_old + p.politeness * (a_f_new - a_f_old + a_o_new - a_o_old)
    inc += p.mandatory * (toward > 0.0)
    thr = np.where(
        side == _RIGHT, p.threshold - p.keep_right, p.threshold + p.keep_right
    )
    wish = ok & (inc > thr)
    # Safety: the new follower's braking, both gaps, and room before the old
    # lane's leader for the body to leave the old lane.
    need_old = (
        np.maximum(vi - v_cur[ci], 0.0) / np.maximum(vi, 0.1) * CLEAR_U * li + 1.0
    )
    safe = (gap_f >= p.min_gap) & (gap_n >= p.min_gap)
    safe &= ~has_f | (a_f_new >= -p.safe_decel)
    safe &= a_new >= -p.safe_decel
    safe &= gap_cur[ci] >= need_old
    score = np.where(wish, inc - thr, -inf)
    # The best side of each vehicle.
    order = np.lexsort((-score, ci))
    first_of = np.r_[True, ci[order][1:] != ci[order][:-1]]
    best = order[first_of]
    best = best[np.isfinite(score[best])]
    wanted = np.zeros(veh.n, dtype=bool)
    wanted[ci[best]] = True
    # Signals that are no longer wanted go off.
    off = signalling & cand & ~wanted
    if np.count_nonzero(off):
        st.target[off], st.signal_t[off], veh.blinker[off] = -1, np.inf, 0
    go = []
    for k in best:
        i, lane_t = int(ci[k]), int(tgt[k])
        if st.target[i] != lane_t:
            st.target[i], st.signal_t[i], veh.blinker[i] = lane_t, t, int(side[k])
            continue
        if t - st.signal_t[i] < p.signal_time - 1e-9:
            continue
        if not safe[k]:
            if t - st.signal_t[i] > p.signal_timeout and toward[k] <= 0.0:
                st.target[i], st.signal_t[i], veh.blinker[i] = -1, np.inf, 0
            continue
        go.append(k)
    taken: set[int] = set()
    for k in go:
        lane_t = int(tgt[k])
        if lane_t in taken:
            continue
        taken.add(lane_t)
        near = (
            int(jl[k]),
            float(gap_l[k]),
            int(jf[k]) if has_f[k] else -1,
            float(gap_x[k]),
        )
        _start(veh, int(ci[k]), lane_t, float(s_t[k]), float(li[k]), t, near)


def _start(veh, i: int, lane_t: int, s_t: float, length: float, t: float, near):
    """Move vehicle ``i``'s lane state onto ``lane_t``; its pose keeps an offset.

    ``near`` is ``(leader, gap [m], follower, obstacle gap [m])`` in the target
    lane (-1 / inf: none): the odometer leader and obstacle tables of
    ``Vehicles`` are updated for the mover and its new follower until their
    next searches.
    """
    g, st = veh.graph, veh.lc
    old, s_old = int(veh.lane[i]), float(veh.s[i])
    p_old = g.xyz(np.array([old]), np.array([s_old]))[0]
    a = g.xyz(np.array([lane_t] * 3), np.array([s_t - 0.5, s_t, s_t + 0.5]))
    tx, ty = a[2, 0] - a[0, 0], a[2, 1] - a[0, 1]
    nrm = math.hypot(tx, ty) or 1.0
    tx, ty = tx / nrm, ty / nrm
    dx, dy = p_old[0] - a[1, 0], p_old[1] - a[1, 1]
    s_t = min(max(s_t + dx * tx + dy * ty, 0.0), float(g.length[lane_t]))
    d0 = -dx * ty + dy * tx  # left of the new lane positive
    st.from_lane[i] = old
    st.ratio[i] = float(g.length[old] / g.length[lane_t])
    st.d0[i] = d0
    st.odo0[i] = veh.odo[i]
    st.t0[i] = t
    st.length[i] = length
    st.last_t[i] = t
    st.target[i] = -1
    st.signal_t[i] = np.inf
    st.count += 1
    st.count_turn += int(st.want[i] >= 0)
    _reindex(st)
    veh.lane[i], veh.s[i] = lane_t, s_t
    path = [lane_t]
    if st.want[i] == lane_t and st.want_conn[i] >= 0:
        path.append(int(st.want_conn[i]))  # the plan reached: stay in this lane
    else:
        st.want[i] = st.want_conn[i] = -1
    pick, n_pick = veh._succ_pick, veh._n_pick
    while len(path) < veh.path.shape[1]:
        last = path[-1]
        path.append(int(pick[last, veh.rng.integers(n_pick[last])]))
    veh.path[i] = path
    veh.state.clear(np.array([i]))
    veh._new_lane(np.array([i]))
    veh._cum_cache = None
    lead, gap, follower, gap_x = near
    if veh._lead is not None:
        g0, j, oj = veh._lead
        odo = veh.odo
        if lead >= 0 and math.isfinite(gap):
            g0[i], j[i], oj[i] = gap - 0.2 + odo[i], lead, odo[lead]
        else:
            g0[i], j[i], oj[i] = np.inf, i, odo[i]
        if follower >= 0:
            now = g0[follower] - odo[follower] + (odo[j[follower]] - oj[follower])
            f_gap = (s_t - veh._half[i]) - (veh.s[follower] + veh._half[follower])
            if veh.lane[follower] != lane_t:  # on the lane before
                f_gap += float(g.length[veh.lane[follower]])
            if f_gap < now:
                g0[follower] = f_gap - 0.2 + odo[follower]
                j[follower], oj[follower] = i, odo[i]
    if veh._obs is not None:
        veh._obs[0][i] = gap_x + veh.odo[i]
        veh._obs[1][i] = 0.0
    veh._refresh_v0()
