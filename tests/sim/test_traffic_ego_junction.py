"""NPC junction grants treat an ego already inside the junction as a user."""

import numpy as np

from sim.traffic import TrafficConfig
from sim.traffic.rules import claims
from sim.types import VehicleState
from sim.world import World

DT = 0.05


def _state(pos, yaw):
    z = np.zeros(3)
    return VehicleState(np.asarray(pos, float), float(yaw), 0.0, 0.0, z, z, z, 0.0, 0.0)


def _drive_to_stop_sign(ego_in_junction: bool):
    """An NPC approaches the Tiny stop-sign junction; optionally an ego stands on a
    connector that crosses the NPC's, away from the NPC's own path."""
    w = World("Tiny", traffic=TrafficConfig(n_vehicles=1, n_pedestrians=0))
    try:
        rm, tr = w.road_map, w.traffic
        v, g = tr.vehicles, tr.vehicles.graph
        lane = rm.stop_signs[0].lanes[0]
        tr.reset(np.random.default_rng(0), [])
        v.place(0, lane, g.length[lane] - 40.0, speed=8.0)
        conn = int(v.path[0, 1])  # the connector the NPC will take
        egos = []
        if ego_in_junction:
            cand = np.nonzero(g.conflict[conn] & g.is_conn)[0]
            own = g.xyz(np.full(64, conn), np.linspace(0, g.length[conn], 64))
            best, far = None, -1.0
            for j in cand:  # the conflicting connector point farthest from ours
                s = np.linspace(0.0, g.length[j], 32)
                p = g.xyz(np.full(32, j), s)
                d = np.min(np.hypot(*(p[:, None, :2] - own[None, :, :2]).T), axis=0)
                k = int(np.argmax(d))
                if d[k] > far:
                    far, best = float(d[k]), (int(j), float(s[k]))
            j, s = best
            p0 = g.xyz(np.array([j]), np.array([s]))[0]
            p1 = g.xyz(np.array([j]), np.array([min(s + 0.5, g.length[j])]))[0]
            yaw = float(np.arctan2(p1[1] - p0[1], p1[0] - p0[0]))
            egos = [_state(p0, yaw)]
        entered, held = None, []
        t = 0.0
        for _ in range(int(30.0 / DT)):
            tr.step(t, DT, egos)
            t += DT
            lanes, owners = claims(v)
            held.append(set(lanes[owners < 0].tolist()))
            if v.lane[0] != lane:
                entered = t
                break
        return entered, held, egos
    finally:
        w.close()


def test_npc_waits_at_its_line_while_an_ego_is_in_the_junction():
    free, _, _ = _drive_to_stop_sign(ego_in_junction=False)
    assert free is not None and free < 25.0  # without the ego it enters in time
    blocked, held, egos = _drive_to_stop_sign(ego_in_junction=True)
    assert egos  # the ego stands on a connector crossing the NPC's connector
    assert any(h for h in held)  # its connector counts as held (owner -1)
    assert blocked is None  # the NPC never takes its grant in 30 s
