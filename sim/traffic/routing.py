"""Routing of NPC vehicles around lanes held by a parked ego.

Functions of the ``Vehicles`` (``veh``), split out of ``sim.traffic.vehicles``.
"""

from __future__ import annotations

import numpy as np

from sim.traffic import rules

ROUTE_EVERY = 1.0  # blocked-lane routing updates per simulated second


def update(veh, t: float, egos, dt: float) -> None:
    """Keep paths off lanes held by an ego parked for ``ego_block_time``.

    Once per ``ROUTE_EVERY`` s: the lanes under a parked ego are blocked; new
    path lanes are drawn among successors that do not lead into a blocked
    lane (when there is a choice), and planned paths through one are redrawn
    from the last branch before it (not through a connector already granted).
    """
    cfg = veh.config
    if len(veh._ego_still) != len(egos):
        veh._ego_still = [0.0] * len(egos)
    for k, e in enumerate(egos):
        still = abs(float(e.speed)) < 0.3
        veh._ego_still[k] = veh._ego_still[k] + dt if still else 0.0
    slot = int(t / ROUTE_EVERY)
    if slot == veh.route_slot:
        return
    veh.route_slot = slot
    rules.after_move(veh, t - veh._route_t)  # stuck timers
    veh._route_t = t
    g = veh.graph
    blocked = np.zeros(g.n, dtype=bool)
    parked = [k for k, x in enumerate(veh._ego_still) if x >= cfg.ego_block_time]
    if parked and veh._ego_hits is not None:
        pt, d, q = veh._ego_hits
        on = np.isin(q, parked) & (d < 1.0)
        blocked[g.pt_lane[pt[on]]] = True
    if not np.array_equal(blocked, veh.blocked):
        veh.blocked = blocked
        veh._succ_pick, veh._n_pick = route_table(g, blocked)
    if np.count_nonzero(blocked):
        replan(veh)


def replan(veh) -> None:
    """Redraw planned paths through blocked lanes from the last branch before."""
    g = veh.graph
    bad = _bad_lanes(veh)
    hit = veh.active[:, None] & bad[veh.path]
    hit[:, 0] = False
    rows = (hit.any(1)).nonzero()[0]
    for i in rows:
        k = int(np.argmax(hit[i]))
        if k == 1 and veh.state.claim[i] >= 0:
            continue  # granted: committed to the junction
        base = int(veh.path[i, k - 1])
        opts = veh._succ_pick[base, : veh._n_pick[base]]
        if bad[opts].all():
            continue
        path = list(veh.path[i, :k])
        path.append(int(opts[veh.rng.integers(len(opts))]))
        while len(path) < veh.path.shape[1]:
            last = path[-1]
            j = veh.rng.integers(veh._n_pick[last])
            path.append(int(veh._succ_pick[last, j]))
        veh.path[i] = path
        veh._cum_cache = None
    if len(rows):
        veh._refresh_v0()
    del g


def _bad_lanes(veh) -> np.ndarray:
    """``(n_lanes,)`` lanes blocked, or connectors that only lead into one."""
    g = veh.graph
    nxt = g.succ
    into = (veh.blocked[np.maximum(nxt, 0)] | (nxt < 0)).all(1)
    return veh.blocked | (g.is_conn & into)


def route_table(g, blocked: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Successor choices avoiding ``blocked`` lanes where possible: ``(n, S)``, n."""
    nxt = g.succ
    into = (blocked[np.maximum(nxt, 0)] | (nxt < 0)).all(1)
    bad = blocked | (g.is_conn & into)
    pick = np.full_like(nxt, -1)
    n_pick = np.zeros(g.n, dtype=np.int64)
    for lane in range(g.n):
        opts = [int(x) for x in nxt[lane, : g.n_succ[lane]]]
        good = [x for x in opts if not bad[x]] or opts
        pick[lane, : len(good)] = good
        n_pick[lane] = len(good)
    return pick, n_pick
