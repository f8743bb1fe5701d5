"""Junctions of the road network: areas, connector lanes, stop lines and signals."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from worlds.network import geom as G
from worlds.roadmap import Crosswalk, Junction, StopLine, StopSign, TrafficLight

MIN_RADIUS = 6.5  # [m] design radius of connectors (the car needs >= 6 m)
LIGHT_HEIGHT = 5.0  # [m] signal head above the road
SIGN_HEIGHT = 2.0  # [m]
KERB_GAP = 1.0  # [m] signal pole outside the kerb
TRIGGER_LEN = 4.0  # [m] stop-sign trigger box length
STRAIGHT_DEG = 35.0
UTURN_DEG = 150.0


@dataclass(frozen=True)
class Arm:
    """A road end at a node: road index and which end ("a" or "b")."""

    road: int
    end: str


@dataclass
class JunctionResult:
    """What ``build_junctions`` produces."""

    junctions: list = field(default_factory=list)
    stop_lines: list = field(default_factory=list)
    crosswalks: list = field(default_factory=list)
    lights: list = field(default_factory=list)
    stop_signs: list = field(default_factory=list)
    z: list = field(default_factory=list)  # road height of each junction [m]


def node_arms(spec, roads) -> dict[str, list[Arm]]:
    """Arms per node name, in spec order of the nodes."""
    arms: dict[str, list[Arm]] = {nd.name: [] for nd in spec.nodes}
    for ri, rg in enumerate(roads):
        if rg.spec.a == rg.spec.b:
            raise ValueError(
                f"road {ri}: expected two different end nodes, got {rg.spec.a!r} "
                "twice; to fix, split the loop with a second node"
            )
        arms[rg.spec.a].append(Arm(ri, "a"))
        arms[rg.spec.b].append(Arm(ri, "b"))
    return arms


def _arm_ends(arm: Arm, rg, trim: float):
    """Incoming / outgoing lane ends (right to left) and the away heading."""
    from worlds.network.spec import lane_offsets

    fo, bo = lane_offsets(rg.spec)
    s = trim if arm.end == "a" else rg.length - trim
    p, n = rg.at(np.array([s]))
    p, n = p[0], n[0]
    d = math.atan2(-n[0], n[1])  # road heading
    fw = [(p + n * o, d) for o in fo]
    bw = [(p + n * o, d + math.pi) for o in bo]
    if arm.end == "a":
        inc, out, away = bw, fw, d
    else:
        inc, out, away = fw, bw, d + math.pi
    return inc[::-1], out[::-1], G.wrap(away)


def plan_connectors(info: list[dict]) -> list[tuple[int, int, int, int, str]]:
    """Which incoming lane connects to which outgoing lane, and the turn.

    Args:
        info: per arm, ``inc`` / ``out`` lists of ``(pos, heading)`` ordered right
            to left, and ``road`` (arms of the same road form no U-turn).

    Returns:
        ``(arm_in, k_in, arm_out, k_out, turn)`` tuples; k counts from the right.
    """
    plan: list[tuple[int, int, int, int, str]] = []
    cand: dict[int, list[tuple[int, float]]] = {}
    for i, ai in enumerate(info):
        if not ai["inc"]:
            continue
        h_in = ai["inc"][0][1]
        lst = []
        for j, aj in enumerate(info):
            if j == i or aj["road"] == ai["road"] or not aj["out"]:
                continue
            dl = G.wrap(aj["out"][0][1] - h_in)
            if abs(math.degrees(dl)) < UTURN_DEG:
                lst.append((j, dl))
        cand[i] = lst
        straights = [(j, dl) for j, dl in lst if abs(math.degrees(dl)) < STRAIGHT_DEG]
        main = min(straights, key=lambda t: abs(t[1]))[0] if straights else -1
        main_dl = dict(lst).get(main, 0.0)
        n_in = len(ai["inc"])
        for j, dl in lst:
            n_out = len(info[j]["out"])
            if j == main:
                for k in range(n_in):
                    plan.append((i, k, j, min(k, n_out - 1), "straight"))
            elif (j in dict(straights) and dl < main_dl) or (
                j not in dict(straights) and dl < 0
            ):
                plan.append((i, 0, j, 0, "right"))
            else:
                plan.append((i, n_in - 1, j, n_out - 1, "left"))
    # Every incoming lane needs a way out and every outgoing lane a way in.
    for i, ai in enumerate(info):
        for k in range(len(ai["inc"])):
            if cand.get(i) and not any(p[0] == i and p[1] == k for p in plan):
                j, dl = min(cand[i], key=lambda t: abs(t[1]))
                kk = min(k, len(info[j]["out"]) - 1)
                plan.append((i, k, j, kk, _turn_name(dl)))
    for j, aj in enumerate(info):
        for k in range(len(aj["out"])):
            if any(p[2] == j and p[3] == k for p in plan):
                continue
            best = None
            for i, lst in cand.items():
                for jj, dl in lst:
                    if jj == j and (best is None or abs(dl) < abs(best[1])):
                        best = (i, dl)
            if best is not None:
                i = best[0]
                plan.append(
                    (i, min(k, len(info[i]["inc"]) - 1), j, k, _turn_name(best[1]))
                )
    return sorted(set(plan))


def _turn_name(dl: float) -> str:
    if abs(math.degrees(dl)) < STRAIGHT_DEG:
        return "straight"
    return "left" if dl > 0 else "right"


def connector_ctrl(p0, h0, p1, h1):
    """Bezier control points of one connector."""
    return G.bezier_connector(np.asarray(p0), h0, np.asarray(p1), h1)


def _ctrl_min_radius(ctrl) -> float:
    _, k = G.bezier_eval(ctrl, np.linspace(0.0, 1.0, 401))
    return 1.0 / max(float(np.abs(k).max()), 1e-9)


def solve_trim(node, arms: list[Arm], roads) -> float:
    """Pick the junction-area size of a node and store it on its roads.

    Starts from ``node.trim`` (or the widest arm plus corner room) and grows by
    1 m until every connector has a radius >= ``MIN_RADIUS``.

    Returns:
        The trim [m].
    """
    if node.trim > 0:
        trim = node.trim
    else:
        half = max(
            max(roads[a.road].spec.w_left, roads[a.road].spec.w_right) for a in arms
        )
        urban = any(roads[a.road].spec.kind == "urban" for a in arms)
        trim = half + (7.5 if urban else 6.0)
    for _ in range(30):
        info = []
        for a in arms:
            inc, out, away = _arm_ends(a, roads[a.road], trim)
            info.append({"inc": inc, "out": out, "away": away, "road": a.road})
        ok = True
        for i, ki, j, kj, _ in plan_connectors(info):
            p0, h0 = info[i]["inc"][ki]
            p1, h1 = info[j]["out"][kj]
            if _ctrl_min_radius(connector_ctrl(p0, h0, p1, h1)) < MIN_RADIUS:
                ok = False
                break
        if ok:
            break
        trim += 1.0
    for a in arms:
        if a.end == "a":
            roads[a.road].trim_a = trim
        else:
            roads[a.road].trim_b = trim
    return trim


def _lane_end(c: np.ndarray, at_end: bool):
    if at_end:
        p, q = c[-1], c[-2]
        return p, math.atan2(p[1] - q[1], p[0] - q[0])
    p, q = c[0], c[1]
    return p, math.atan2(q[1] - p[1], q[0] - p[0])


def _stem_arm(info: list[dict]) -> int:
    """Index of the stem of a T: the arm left over by the straightest pair."""
    best, pair = math.inf, (0, 1)
    for i in range(len(info)):
        for j in range(i + 1, len(info)):
            dev = abs(abs(G.wrap(info[i]["away"] - info[j]["away"])) - math.pi)
            if dev < best:
                best, pair = dev, (i, j)
    rest = [k for k in range(len(info)) if k not in pair]
    return rest[0] if rest else -1


def build_junctions(spec, nodes, roads, arms, road_lanes, lanes) -> JunctionResult:
    """Create connector lanes (appended to ``lanes``), junctions and signals."""
    res = JunctionResult()
    for nm, node_arms in arms.items():
        node = nodes[nm]
        if not node_arms:
            continue
        jid = len(res.junctions)
        info = []
        for a in node_arms:
            rg = roads[a.road]
            fids, bids = road_lanes[a.road]
            inc_ids, out_ids = (bids, fids) if a.end == "a" else (fids, bids)
            inc = [(lanes[i]["centerline"], i) for i in inc_ids[::-1]]
            out = [(lanes[i]["centerline"], i) for i in out_ids[::-1]]
            trim = rg.trim_a if a.end == "a" else rg.trim_b
            _, _, away = _arm_ends(a, rg, trim)
            info.append(
                {
                    "inc": [(*_lane_end(c, True), i) for c, i in inc],
                    "out": [(*_lane_end(c, False), i) for c, i in out],
                    "away": away,
                    "road": a.road,
                    "arm": a,
                    "trim": trim,
                }
            )
        conn_ids = []
        hull_pts = []
        for i, ki, j, kj, turn in plan_connectors(info):
            p0, h0, lin = info[i]["inc"][ki]
            p1, h1, lout = info[j]["out"][kj]
            ctrl = connector_ctrl(p0[:2], h0, p1[:2], h1)
            dense, _ = G.bezier_eval(ctrl, np.linspace(0.0, 1.0, 241))
            xy = G.resample(dense, 1.0)
            s = G.arclength(xy)
            z = p0[2] + (p1[2] - p0[2]) * s / max(s[-1], 1e-9)
            c = np.round(np.column_stack([xy, z]), 3)
            c[0], c[-1] = p0, p1
            cid = len(lanes)
            src, dst = lanes[lin], lanes[lout]
            lanes.append(
                {
                    "id": cid,
                    "road_id": -1,
                    "junction_id": jid,
                    "centerline": c,
                    "width": src["width"],
                    "speed_limit": min(src["speed_limit"], dst["speed_limit"]),
                    "succ": [lout],
                    "pred": [lin],
                    "left": -1,
                    "right": -1,
                    "turn": turn,
                    "kind": src["kind"],
                }
            )
            src["succ"].append(cid)
            dst["pred"].append(cid)
            conn_ids.append(cid)
            hull_pts.append(c[:, :2])
        for a in info:
            hull_pts.append(_arm_section(a, roads))
        poly = G.convex_hull(np.vstack(hull_pts))
        kind = node.kind or {2: "merge", 3: "t"}.get(len(node_arms), "cross")
        res.junctions.append(
            Junction(
                id=jid,
                center=(round(node.x, 3), round(node.y, 3)),
                polygon=poly,
                lanes=tuple(conn_ids),
                signalized=node.control == "signal",
                kind=kind,
            )
        )
        res.z.append(node.z)
        _controls(node, jid, info, roads, lanes, res, spec)
    return res


def _arm_section(a: dict, roads) -> np.ndarray:
    """``(2, 2)`` left and right road edge points where the arm meets the junction."""
    rg = roads[a["road"]]
    s = a["trim"] if a["arm"].end == "a" else rg.length - a["trim"]
    p, n = rg.at(np.array([s]))
    return np.vstack([p[0] + n[0] * rg.spec.w_left, p[0] - n[0] * rg.spec.w_right])


def _controls(node, jid, info, roads, lanes, res: JunctionResult, spec) -> None:
    ctl = node.control
    if ctl == "none":
        return
    stem = _stem_arm(info) if ctl == "stop_minor" and len(info) == 3 else -1
    order = sorted(
        range(len(info)), key=lambda i: (info[i]["away"] + 2 * math.pi) % (2 * math.pi)
    )
    approach = 0
    for i in order:
        a = info[i]
        if not a["inc"]:
            continue
        if ctl == "stop_minor" and i != stem:
            continue
        sl_ids, lane_ids = [], []
        for p, h, lid in a["inc"]:
            w = lanes[lid]["width"]
            rgt = np.array([math.sin(h), -math.cos(h)])
            st = p[:2] + rgt * w / 2
            en = p[:2] - rgt * w / 2
            sl_ids.append(len(res.stop_lines))
            lane_ids.append(lid)
            res.stop_lines.append(
                StopLine(
                    id=len(res.stop_lines),
                    lane_id=lid,
                    junction_id=jid,
                    start=(round(float(st[0]), 3), round(float(st[1]), 3)),
                    end=(round(float(en[0]), 3), round(float(en[1]), 3)),
                )
            )
        p_r, h_r, lid_r = a["inc"][0]
        p_l, _, lid_l = a["inc"][-1]
        rgt = np.array([math.sin(h_r), -math.cos(h_r)])
        fwd = np.array([math.cos(h_r), math.sin(h_r)])
        kerb = p_r[:2] + rgt * lanes[lid_r]["width"] / 2
        pole = kerb + rgt * KERB_GAP
        yaw = round(G.wrap(h_r + math.pi), 4)
        if ctl == "signal":
            tid = len(res.lights)
            res.lights.append(
                TrafficLight(
                    id=tid,
                    junction_id=jid,
                    approach=approach,
                    lanes=tuple(lane_ids),
                    stop_lines=tuple(sl_ids),
                    position=(
                        round(float(pole[0]), 3),
                        round(float(pole[1]), 3),
                        round(float(p_r[2]) + LIGHT_HEIGHT, 3),
                    ),
                    yaw=yaw,
                    lamps=(f"tl{tid}_red", f"tl{tid}_yellow", f"tl{tid}_green"),
                )
            )
        else:
            left_edge = p_l[:2] - rgt * lanes[lid_l]["width"] / 2
            back = fwd * TRIGGER_LEN
            trig = np.array([kerb - back, kerb, left_edge, left_edge - back])
            res.stop_signs.append(
                StopSign(
                    id=len(res.stop_signs),
                    junction_id=jid,
                    lanes=tuple(lane_ids),
                    position=(
                        round(float(pole[0]), 3),
                        round(float(pole[1]), 3),
                        round(float(p_r[2]) + SIGN_HEIGHT, 3),
                    ),
                    yaw=yaw,
                    trigger=np.round(trig, 3),
                )
            )
        approach += 1
    if spec.crosswalks:
        for a in info:
            rs = roads[a["road"]].spec
            if not (rs.has_sidewalk("left") and rs.has_sidewalk("right")):
                continue
            if a["trim"] < 6.0:
                continue
            rg = roads[a["road"]]
            d0, d1 = a["trim"] - 3.5, a["trim"] - 0.5
            if a["arm"].end == "b":
                d0, d1 = rg.length - d0, rg.length - d1
            p, n = rg.at(np.array([d0, d1]))
            quad = np.array(
                [
                    p[0] - n[0] * rs.w_right,
                    p[1] - n[1] * rs.w_right,
                    p[1] + n[1] * rs.w_left,
                    p[0] + n[0] * rs.w_left,
                ]
            )
            quad = G.convex_hull(quad)
            res.crosswalks.append(
                Crosswalk(len(res.crosswalks), jid, np.round(quad, 3))
            )
