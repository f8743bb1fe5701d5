"""A hand-built recorded run for the report tests: results, an episode log, a video.

``write_run`` writes what ``leaderboard run --record`` would for smoke route 1: a
results file, the route's log (the ego at 5 m/s for 20 s, hitting ``npc_9`` at
``T_HIT``) and a 200-frame video whose frame k is one grey level, ``grey(k)``.
"""

from __future__ import annotations

import numpy as np

from leaderboard import criteria, video
from leaderboard.record import Contact, EpisodeHeader, EpisodeLog
from leaderboard.results import Results, RouteRecord
from leaderboard.scoring import KEY_OF
from leaderboard.types import RouteStatus
from scenarios.routes import planner
from worlds.semantics import SemanticClass

T_HIT = 12.35  # the hand-built collision [s]
FPS = 10.0
FRAME_W, FRAME_H = 880, 240  # camera 320 | segmentation 320 | map 240
PANELS = [["camera", 0, 320], ["segmentation", 320, 640], ["map", 640, 880]]


def _tiny_route():
    from leaderboard.jobs import load_suite

    return planner.plan_route(load_suite("smoke").routes[1])


def hand_log() -> EpisodeLog:
    """The ego along smoke route 1 at 5 m/s for 20 s, hitting npc_9 at 12.35 s."""
    dense = _tiny_route()
    n = 400  # rows, t = 0.05 .. 20.0 s
    header = EpisodeHeader("Tiny", "1", index=0, world_seed=0)
    ep = EpisodeLog(header, dense, dense.points[[0, -1]], n_lights=0)
    s = np.minimum(5.0 * np.arange(1, n + 1) * 0.05, dense.s_cum[-1])
    x = np.interp(s, dense.s_cum, dense.points[:, 0])
    y = np.interp(s, dense.s_cum, dense.points[:, 1])
    yaw = np.interp(s, dense.s_cum, np.unwrap(dense.yaw))
    hit = round(T_HIT / 0.05) - 1  # row of t = 12.35 s
    for i in range(n):
        pos = (x[i], y[i], 0.0)
        vel = (5 * np.cos(yaw[i]), 5 * np.sin(yaw[i]), 0.0)
        cont = (
            [Contact(900, int(SemanticClass.VEHICLE), "npc_9", pos)]
            if i == hit
            else None
        )
        ep.append((i + 1) * 0.05, pos, yaw[i], 5.0, vel, (0, 0.5, 0), None, cont)
    return ep.freeze()


def grey_frame(k: int) -> np.ndarray:
    """Frame k: one grey level, 37 levels from its neighbours' (H.264 keeps it)."""
    return np.full((FRAME_H, FRAME_W, 3), grey(k), dtype=np.uint8)


def grey(k: int) -> int:
    return 20 + (37 * k) % 200


def write_run(tmp_path, codec_h264=True):
    """Results + a --record directory (log, 200-frame video, frames.json)."""
    rec_dir = tmp_path / "rec"
    rec_dir.mkdir()
    ep = hand_log()
    ep.save(rec_dir / "route_000_1.npz")
    w = video.VideoWriter(rec_dir / "route_000_1.mp4", FPS, h264=codec_h264)
    times = [round((k + 1) * 0.1, 4) for k in range(100)]  # 0.1 .. 10.0 s
    times += [round(10.0 + (k + 1) * 0.1 + 0.03, 4) for k in range(100)]  # .. 20.03
    for k in range(len(times)):
        w.write(grey_frame(k))
    w.close()
    video.write_frames_meta(
        rec_dir / "route_000_1.mp4", times, FPS, w.codec, (FRAME_W, FRAME_H), PANELS
    )
    j = criteria.judge(ep, planner.road_map_for("Tiny"))
    inf = {}
    for e in j.infractions:
        if e.type in KEY_OF:
            inf.setdefault(KEY_OF[e.type], []).append(e.message)
    rec = RouteRecord(
        route_id="RouteScenario_1",
        index=0,
        status=RouteStatus.COMPLETED,
        infractions=inf,
        score_route=100.0,
        score_penalty=0.6,
        score_composed=60.0,
        route_length=float(ep.route.s_cum[-1]),
        town="Tiny",
        weather="ClearNoon",
    )
    res = Results(records=(rec,), progress=(1, 1), extra={"run": {"agent": "hand"}})
    path = tmp_path / "r.json"
    res.finalize().save(path)
    return path, rec_dir, times
