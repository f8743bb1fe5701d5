"""An independent re-statement of CARLA leaderboard 1.0's statistics manager.

Written from the semantics of ``leaderboard/utils/statistics_manager.py``
(``compute_route_statistics``, ``compute_global_statistics``,
``save_global_record``) in three revisions, on plain dicts and in CARLA's own
order of operations, sharing no code with ``leaderboard.scoring``: the tests hold
mjtown's numbers to these to the last bit.

Revisions of the per-km rule (``compute_global_statistics``):

- "0.9.10" (stable branch, Sep 2020): ``km = max(score_route * length / 1000,
  0.001)`` for every route;
- "2021" (Jan 2021): ``km = max(score_route / 100 * length / 1000, 0.001)``;
- "final" (Jun 2023): routes with ``score_route == 0`` skipped, ``km =
  score_route / 100 * length / 1000``.
"""

from __future__ import annotations

import math

import numpy as np

PENALTY = {
    "COLLISION_PEDESTRIAN": 0.50,
    "COLLISION_VEHICLE": 0.60,
    "COLLISION_STATIC": 0.65,
    "TRAFFIC_LIGHT_INFRACTION": 0.70,
    "STOP_INFRACTION": 0.80,
}
KEY = {
    "COLLISION_STATIC": "collisions_layout",
    "COLLISION_PEDESTRIAN": "collisions_pedestrian",
    "COLLISION_VEHICLE": "collisions_vehicle",
    "OUTSIDE_ROUTE_LANES_INFRACTION": "outside_route_lanes",
    "TRAFFIC_LIGHT_INFRACTION": "red_light",
    "ROUTE_DEVIATION": "route_dev",
    "STOP_INFRACTION": "stop_infraction",
    "VEHICLE_BLOCKED": "vehicle_blocked",
}
KEYS = [
    "collisions_pedestrian",
    "collisions_vehicle",
    "collisions_layout",
    "red_light",
    "stop_infraction",
    "outside_route_lanes",
    "route_dev",
    "route_timeout",
    "vehicle_blocked",
]
# route_scenario._create_test_criteria appends: completion, outside lanes,
# collision, red light, stop, route (deviation), blocked.
CRITERIA = [
    ("ROUTE_COMPLETION", "ROUTE_COMPLETED"),
    ("OUTSIDE_ROUTE_LANES_INFRACTION",),
    ("COLLISION_STATIC", "COLLISION_VEHICLE", "COLLISION_PEDESTRIAN"),
    ("TRAFFIC_LIGHT_INFRACTION",),
    ("STOP_INFRACTION",),
    ("ROUTE_DEVIATION",),
    ("VEHICLE_BLOCKED",),
]


def criteria_of(events: list[dict]) -> list[list[dict]]:
    """Events ``{"type", "message", "dict"}`` (in time order) as CARLA's criteria."""
    return [[e for e in events if e["type"] in types] for types in CRITERIA]


def route_length(trajectory) -> float:
    """``compute_route_length`` on ``carla.Location`` (float32) keypoints."""
    locs = [tuple(float(np.float32(c)) for c in p) for p in trajectory]
    length = 0.0
    prev = None
    for x, y, z in locs:
        if prev:
            px, py, pz = prev
            length += math.sqrt(
                (x - px) * (x - px) + (y - py) * (y - py) + (z - pz) * (z - pz)
            )
        prev = (x, y, z)
    return length


def route_statistics(
    criteria: list[list[dict]] | None,
    timed_out: bool,
    trajectory,
    failure: str = "",
) -> dict:
    """``compute_route_statistics``: the route record as a dict.

    ``criteria`` None is a route whose scenario never started (set-up failure).
    """
    rec = {
        "status": "Started",
        "infractions": {k: [] for k in KEYS},
        "scores": {"score_route": 0, "score_penalty": 0, "score_composed": 0},
        "meta": {"route_length": route_length(trajectory)},
    }
    target_reached = False
    score_penalty = 1.0
    score_route = 0.0
    if criteria is not None:
        if timed_out:
            rec["infractions"]["route_timeout"].append("Route timeout.")
            failure = "Agent timed out"
        for node in criteria:
            for ev in node:
                t = ev["type"]
                if t in PENALTY:
                    score_penalty *= PENALTY[t]
                    rec["infractions"][KEY[t]].append(ev["message"])
                elif t == "OUTSIDE_ROUTE_LANES_INFRACTION":
                    score_penalty *= 1 - ev["dict"]["percentage"] / 100
                    rec["infractions"][KEY[t]].append(ev["message"])
                elif t == "ROUTE_DEVIATION":
                    rec["infractions"][KEY[t]].append(ev["message"])
                    failure = "Agent deviated from the route"
                elif t == "VEHICLE_BLOCKED":
                    rec["infractions"][KEY[t]].append(ev["message"])
                    failure = "Agent got blocked"
                elif t == "ROUTE_COMPLETED":
                    score_route = 100.0
                    target_reached = True
                elif t == "ROUTE_COMPLETION" and not target_reached:
                    score_route = ev["dict"]["route_completed"] if ev["dict"] else 0
    rec["scores"]["score_route"] = score_route
    rec["scores"]["score_penalty"] = score_penalty
    rec["scores"]["score_composed"] = max(score_route * score_penalty, 0.0)
    if target_reached:
        rec["status"] = "Completed"
    else:
        rec["status"] = "Failed"
        if failure:
            rec["status"] += " - " + failure
    return rec


def _km(rec: dict, revision: str) -> float | None:
    rc, length = rec["scores"]["score_route"], rec["meta"]["route_length"]
    if revision == "0.9.10":
        return max(rc * length / 1000.0, 0.001)
    if revision == "2021":
        return max(rc / 100 * length / 1000.0, 0.001)
    if rc == 0:
        return None
    return rc / 100 * length / 1000.0


def global_statistics(records: list[dict], total_routes: int, revision: str) -> dict:
    """``compute_global_statistics`` of one revision."""
    g = {
        "status": "Completed",
        "infractions": {k: [] for k in KEYS},
        "scores": {"score_route": 0, "score_penalty": 0, "score_composed": 0},
        "scores_std_dev": {"score_route": 0, "score_penalty": 0, "score_composed": 0},
        "meta": {"total_length": 0, "exceptions": []},
    }
    for rec in records:
        for k in g["scores"]:
            g["scores"][k] += rec["scores"][k]
        g["meta"]["total_length"] += rec["meta"]["route_length"]
        for key in KEYS:
            if isinstance(g["infractions"][key], list):
                g["infractions"][key] = 0
            km = _km(rec, revision)
            if km is None:
                continue
            g["infractions"][key] += len(rec["infractions"][key]) / km
        if rec["status"] != "Completed":
            g["status"] = "Failed"
            g["meta"]["exceptions"].append(
                (rec["route_id"], rec["index"], rec["status"])
            )
    for k in g["scores"]:
        g["scores"][k] /= float(total_routes)
    if total_routes == 1:
        for k in g["scores_std_dev"]:
            g["scores_std_dev"][k] = "NaN"
    else:
        for rec in records:
            for k in g["scores_std_dev"]:
                g["scores_std_dev"][k] += math.pow(rec["scores"][k] - g["scores"][k], 2)
        for k in g["scores_std_dev"]:
            g["scores_std_dev"][k] = math.sqrt(
                g["scores_std_dev"][k] / float(total_routes - 1)
            )
    return g


def entry_status(records: list[dict], progress: tuple[int, int], total: int) -> str:
    """``save_global_record``'s entry status."""
    if len(records) != total or progress[0] != progress[1]:
        return "Finished with missing data"
    for r in records:
        if "Agent" in r["status"]:
            return "Finished with agent errors"
    return "Finished"
