"""``leaderboard report``: a static HTML page of a results file, pictures by OpenCV.

The page has the run's scores and, per route, its status and scores and every
infraction of the results file. Where the run was recorded (``--record DIR``, found
from the results or with ``--logs``) each route also gets:

* a top-down plot (``route_<i>.png``): roads, sidewalks, buildings and props, the
  planned route, the driven trajectory and a numbered marker per infraction, with a
  legend panel and a scale bar;
* the infractions with their simulation time (from the saved log re-judged) and a
  thumbnail, the video frame nearest that time (``route_<i>_inf<n>.jpg``);
* the video in a ``<video>`` player (``videos/``, H.264; an mp4v recording is
  transcoded when an H.264 encoder exists, else linked with a note); clicking a
  time seeks the player there.

A run of one route gets that route's page alone; several get an overview table and
a bar chart of DS / RC / IP first, linking to each route's section.
"""

from __future__ import annotations

import html
import logging
import os
import shutil
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from leaderboard import topdown, video
from leaderboard.plots import score_chart, timeline
from leaderboard.results import Results
from leaderboard.scoring import INFRACTION_KEYS, KEY_OF
from sim.fileio import atomic_write

log = logging.getLogger(__name__)

PLOT_SIZE = 720  # longest side of a route's map [px]
THUMB_QUALITY = 88  # JPEG quality of infraction thumbnails


def load_results(path) -> Results:
    """``Results.load_checked``: a one-line error naming the file."""
    return Results.load_checked(path)


@dataclass
class Item:
    """One infraction of a route as the report lists it.

    Attributes:
        number: its marker number on the route's map (1-based).
        key: CARLA infraction key ("collisions_vehicle", ...).
        message: CARLA's message, as in the results file.
        t: simulation time from the route's start [s]; None without a log.
        pos: ``(3,)`` where [m]; None without a log.
        t_end: for outside-route-lanes, the last time off the route lanes [s].
        thumb: thumbnail file name in the report directory ("" for none).
        frame: video frame index of the thumbnail (-1 for none).
    """

    number: int
    key: str
    message: str
    t: float | None = None
    pos: np.ndarray | None = None
    t_end: float | None = None
    thumb: str = ""
    frame: int = -1


def route_items(rec, ep=None, road_map=None) -> list[Item]:
    """The infractions of a route record, timed from its log when there is one.

    Every message of the results record is listed once, in time order when timed.
    A message is timed by the re-judged log's event with the same key and
    message; outside-route-lanes (one summary event at the end) takes the first
    and last rows the ego was off its route lanes.

    Args:
        rec: the ``RouteRecord``.
        ep: its ``EpisodeLog`` (None: messages only).
        road_map: the town (needed with ``ep``).
    """
    events: dict[tuple[str, str], list] = {}
    flags = None
    if ep is not None:
        from leaderboard import criteria

        j = criteria.judge(ep, road_map)
        flags = np.asarray(j.outside_flags, dtype=bool)
        for ev in j.infractions:
            key = KEY_OF.get(ev.type)
            if key is not None:
                events.setdefault((key, ev.message), []).append(ev)
    items: list[Item] = []
    for key in INFRACTION_KEYS:
        for msg in rec.infractions.get(key, ()):
            it = Item(0, key, msg)
            same = events.get((key, msg))
            if same:
                ev = same.pop(0)
                it.t, it.pos = float(ev.t), np.asarray(ev.pos, dtype=np.float64)
                if key == "outside_route_lanes" and flags is not None and flags.any():
                    rows = np.flatnonzero(flags)
                    it.t, it.t_end = float(ep.t[rows[0]]), float(ep.t[rows[-1]])
                    it.pos = np.array(ep.pos[rows[0]])
            items.append(it)
    items.sort(key=lambda i: (i.t is None, i.t if i.t is not None else 0.0))
    for n, it in enumerate(items, 1):
        it.number = n
    return items


THUMB_PANELS = ("camera", "map")  # the panels of a video frame a thumbnail keeps


def thumbnails(
    items: list[Item], mp4: Path, times, out: Path, prefix: str, panels=None
) -> None:
    """Save the video frame nearest each timed item as ``<prefix>_inf<n>.jpg``.

    The thumbnail is the frame's ``THUMB_PANELS`` side by side at full
    resolution (``PANEL_H`` high) when the frame layout is known, else the
    whole frame.

    Args:
        items: the route's items (``thumb`` and ``frame`` are filled in).
        mp4: the route's video.
        times: ``(F,)`` simulation time of each frame [s].
        out: the report directory.
        prefix: file name prefix, e.g. "route_000".
        panels: ``[[name, x0, x1], ...]`` of the frame (``frames.json``).
    """
    keep = [(x0, x1) for name, x0, x1 in panels or () if name in THUMB_PANELS]
    for it in items:
        if it.t is not None:
            it.frame = video.nearest_frame(times, it.t)
    frames = video.read_frames(mp4, [it.frame for it in items])
    for it in items:
        img = frames.get(it.frame)
        if img is None:
            continue
        if keep:
            img = np.concatenate([img[:, x0:x1] for x0, x1 in keep], axis=1)
        name = f"{prefix}_inf{it.number}.jpg"
        ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, THUMB_QUALITY])
        if ok:
            atomic_write(out / name, buf.tobytes())
            it.thumb = name


def _frame_times(mp4: Path, ep) -> np.ndarray:
    t = video.load_frame_times(mp4)
    if t is not None:
        return t
    from leaderboard.episode import REC_EVERY  # recordings without frames.json

    return np.asarray(ep.t)[REC_EVERY - 1 :: REC_EVERY]


def _place_video(mp4: Path, out: Path) -> tuple[str, str]:
    """Put a route's video in ``out/videos``; returns (relative src, note)."""
    dst_dir = out / "videos"
    dst_dir.mkdir(exist_ok=True)
    dst = dst_dir / mp4.name
    info = video.probe(mp4)
    if info.browser_playable:
        if not dst.exists() or dst.stat().st_size != mp4.stat().st_size:
            dst.unlink(missing_ok=True)
            try:
                os.link(mp4, dst)
            except OSError:
                shutil.copyfile(mp4, dst)
        return f"videos/{mp4.name}", ""
    if video.transcode_h264(mp4, dst) is not None:
        return f"videos/{mp4.name}", f"transcoded from {info.codec} to H.264"
    return "", (
        f"{info.codec} video, which browsers do not play; to fix, pip install "
        "'mjtown[video]' and make the report again"
    )


class _Towns:
    """Road maps and static primitives per town, loaded once."""

    def __init__(self) -> None:
        self._maps: dict = {}
        self._statics: dict = {}

    def road_map(self, town: str):
        from scenarios.routes import planner

        if town not in self._maps:
            self._maps[town] = planner.road_map_for(town)
        return self._maps[town]

    def statics(self, town: str, seed: int):
        key = (town, seed)
        if key not in self._statics:
            try:
                self._statics[key] = topdown.statics_for_town(town, seed)
            except Exception as exc:  # the plot still shows roads
                log.warning("%s: no buildings or props on the map: %s", town, exc)
                self._statics[key] = None
        return self._statics[key]


def _esc(x) -> str:
    return html.escape(str(x))


def _time(it: Item) -> str:
    if it.t is None:
        return "—"
    if it.t_end is not None and it.t_end > it.t:
        return f"{it.t:.2f}–{it.t_end:.2f} s"
    return f"{it.t:.2f} s"


def route_section(rec, logs: Path | None, out: Path, towns: _Towns) -> str:
    """The HTML section of one route (and its pictures in ``out``)."""
    stem = f"route_{rec.index:03d}_{rec.route_id.removeprefix('RouteScenario_')}"
    prefix = f"route_{rec.index:03d}"
    npz = _find(logs, stem, ".npz")
    mp4 = _find(logs, stem, ".mp4")
    ep = road_map = None
    if npz is not None:
        try:
            from leaderboard.record import EpisodeLog

            ep = EpisodeLog.load(npz)
            road_map = towns.road_map(ep.header.town)
        except Exception as exc:  # a broken log must not sink the report
            log.warning("route %d: log %s unreadable: %s", rec.index, npz, exc)
            ep = None
    try:
        items = route_items(rec, ep, road_map)
    except Exception as exc:  # untimed, as without a log
        log.warning("route %d: log %s not re-judged: %s", rec.index, npz, exc)
        items = route_items(rec)
    plot = legend = ""
    if ep is not None:
        try:
            marks = [(it.key, it.pos, it.number) for it in items if it.pos is not None]
            end = None
            if len(ep):
                h = ep.header
                end = (*ep.pos[-1][:2], float(ep.yaw[-1]), h.ego_length, h.ego_width)
            img, labels = topdown.route_plot(
                road_map,
                ep.route.points,
                ep.pos,
                marks,
                towns.statics(ep.header.town, ep.header.world_seed),
                size=PLOT_SIZE,
                end_pose=end,
            )
            cv2.imwrite(str(out / f"{prefix}.png"), img)
            plot = f"{prefix}.png"
            legend = ", ".join(labels)
        except Exception as exc:
            log.warning("route %d: no top-down plot: %s", rec.index, exc)
    src, note = "", ""
    if mp4 is not None:
        try:
            src, note = _place_video(mp4, out)
            if ep is not None:
                meta = video.load_frames_meta(mp4) or {}
                times = _frame_times(mp4, ep)
                thumbnails(items, mp4, times, out, prefix, meta.get("panels"))
        except Exception as exc:
            log.warning("route %d: video %s unusable: %s", rec.index, mp4, exc)
            note = f"video unreadable: {exc}"
    vid = f"v{rec.index}"
    fps = _fps(mp4) if mp4 is not None else 10.0
    parts = [
        f'<section id="route-{rec.index}"><h2>Route {rec.index} · '
        f"{_esc(rec.route_id)} · {_esc(rec.town)} · {_esc(rec.weather)}</h2>",
        '<div class="facts">',
        f'<span class="status {_status_class(rec.status.value)}">'
        f"{_esc(rec.status.value)}</span>",
        f"<b>DS {rec.score_composed:.2f}</b> · RC {rec.score_route:.2f} · "
        f"IP {rec.score_penalty:.3f} · {rec.route_length:.0f} m · "
        f"{rec.duration_game:.1f} s simulated ({rec.duration_system:.1f} s wall)",
        "</div>",
        '<div class="media">',
    ]
    if plot:
        parts.append(
            f'<figure class="map"><img src="{plot}" alt="top-down map; legend: '
            f'{_esc(legend)}"><figcaption>Top-down, north up'
            f"{'; the numbers are the infractions listed below' if items else ''}."
            "</figcaption></figure>"
        )
    elif ep is None:
        parts.append(
            '<p class="note">No recording of this route (run with '
            "<code>--record DIR</code> for a map, times and video).</p>"
        )
    parts.append('<div class="side">')
    if src:
        parts.append(
            f'<figure class="video"><video id="{vid}" controls preload="metadata" '
            f'src="{_esc(src)}"><a href="{_esc(src)}">{_esc(mp4.name)}</a></video>'
            f"<figcaption>Camera | segmentation | map, {fps:g} fps. "
            f"{_esc(note)}</figcaption></figure>"
        )
    elif mp4 is not None:
        rel = os.path.relpath(mp4, out)
        parts.append(
            f'<p class="note">Video: <a href="{_esc(rel)}">{_esc(mp4.name)}</a> '
            f"({_esc(note)})</p>"
        )
    if ep is not None and len(ep) > 1:
        marks = [(it.key, it.t, it.number) for it in items if it.t is not None]
        spans = [(it.key, it.t, it.t_end) for it in items if it.t_end is not None]
        img = timeline(ep.t, ep.speed, marks, spans, width=720, height=180)
        cv2.imwrite(str(out / f"{prefix}_timeline.png"), img)
        parts.append(
            f'<figure class="timeline"><img src="{prefix}_timeline.png" '
            'alt="speed over time with the infractions"><figcaption>Speed over '
            "simulation time; the numbered lines are the infractions"
            "</figcaption></figure>"
        )
    parts.append("</div></div>")
    parts.append(_items_table(items, vid if src else "", fps))
    if ep is not None and ep.events:
        evs = ", ".join(
            f"{_esc(name)} at {float(ep.t[min(s, len(ep) - 1)]):.2f} s"
            for s, name in ep.events
        )
        parts.append(f'<p class="note">Scenario events: {evs}.</p>')
    parts.append("</section>")
    return "\n".join(parts)


def _fps(mp4: Path) -> float:
    try:
        return float(video.load_frames_meta(mp4)["fps"])
    except (KeyError, TypeError, ValueError):
        return 10.0


def _items_table(items: list[Item], vid: str, fps: float) -> str:
    if not items:
        return '<p class="none">No infractions.</p>'
    rows = []
    for it in items:
        label, bgr = topdown.MARK_STYLE.get(it.key, (it.key, (0, 0, 0)))
        colour = "#{2:02x}{1:02x}{0:02x}".format(*bgr)
        when = _esc(_time(it))
        if vid and it.frame >= 0:
            when = (
                f'<a href="#{vid}" onclick="return seek(\'{vid}\', '
                f'{it.frame / fps:.3f})">{when}</a>'
            )
        thumb = ""
        if it.thumb:
            thumb = (
                f'<a href="{it.thumb}"><img class="thumb" src="{it.thumb}" '
                f'alt="frame at {_esc(_time(it))}"></a>'
            )
        rows.append(
            f'<tr><td><span class="num" style="background:{colour}">{it.number}'
            f'</span></td><td class="t">{when}</td><td>{_esc(label)}</td>'
            f"<td>{_esc(it.message)}</td><td>{thumb}</td></tr>"
        )
    return (
        '<table class="items"><tr><th>#</th><th>time</th><th>infraction</th>'
        "<th>details</th><th>frame</th></tr>\n" + "\n".join(rows) + "</table>"
    )


def _status_class(status: str) -> str:
    if status.startswith("Completed") or status == "Perfect":
        return "ok"
    return "bad" if "crash" in status.lower() else "fail"


def _find(logs: Path | None, stem: str, ext: str) -> Path | None:
    if logs is None:
        return None
    p = logs / f"{stem}{ext}"
    return p if p.is_file() else None


_CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,Roboto,sans-serif;margin:0;
color:#222;background:#f6f7f9}
main{max-width:1320px;margin:0 auto;padding:16px 24px}
h1{font-size:22px;margin:8px 0}h2{font-size:18px;margin:0 0 8px}
.meta{color:#555;font-size:13px;margin-bottom:10px}
.cards{display:flex;gap:12px;flex-wrap:wrap;margin:10px 0}
.card{background:#fff;border:1px solid #dde;border-radius:6px;padding:8px 14px}
.card b{display:block;font-size:22px}.card span{color:#666;font-size:12px}
section{background:#fff;border:1px solid #dde;border-radius:6px;padding:14px;
margin:16px 0}
.facts{margin-bottom:10px;font-size:14px}
.status{display:inline-block;padding:2px 8px;border-radius:10px;color:#fff;
margin-right:8px;font-size:13px}
.status.ok{background:#2e7d32}.status.fail{background:#c62828}
.status.bad{background:#6a1b9a}
.media{display:grid;grid-template-columns:minmax(0,5fr) minmax(0,6fr);gap:16px;
align-items:start}
@media (max-width:1000px){.media{grid-template-columns:minmax(0,1fr)}}
figure{margin:0}figure img,figure video{width:100%;display:block}
figure.map img{border:1px solid #ccd}figure.timeline{margin-top:12px}
figure.video video{background:#000}
figcaption{font-size:12px;color:#555;margin-top:4px}
.overview{display:flex;gap:16px;flex-wrap:wrap;align-items:flex-start}
table{border-collapse:collapse;font-size:13px;margin-top:12px}
td,th{border:1px solid #dde;padding:5px 8px;vertical-align:middle;text-align:left}
th{background:#f0f2f5}td.t{white-space:nowrap}
.num{display:inline-block;min-width:20px;height:20px;border-radius:10px;
color:#fff;text-align:center;font-weight:bold;line-height:20px}
img.thumb{width:560px;max-width:100%;display:block}
.note,.none{font-size:13px;color:#555}
"""

_JS = """
function seek(id, t){var v=document.getElementById(id); if(!v) return true;
v.currentTime=t; v.pause(); v.scrollIntoView({block:'nearest'}); return false;}
"""


def write_report(results_path, out=None, logs=None) -> Path:
    """Write ``index.html`` (+ PNGs, thumbnails, videos); returns the HTML path.

    Args:
        results_path: the results JSON.
        out: output directory (default ``<results stem>_report`` beside it).
        logs: directory of the run's ``--record`` output (default: the one the
            results name, if it exists).
    """
    results_path = Path(results_path)
    res = load_results(results_path)
    out = Path(out) if out else results_path.with_name(results_path.stem + "_report")
    out.mkdir(parents=True, exist_ok=True)
    if logs is None:
        rec = (res.extra.get("run") or {}).get("record")
        logs = rec if rec and Path(rec).is_dir() else None
    logs = Path(logs) if logs else None
    towns = _Towns()
    sections = [route_section(r, logs, out, towns) for r in res.records]
    run = res.extra.get("run") or {}
    meta = " · ".join(
        _esc(x)
        for x in (
            f"agent {run.get('agent', '?')}",
            f"routes {run.get('routes', '?')}",
            f"track {res.track}",
            f"entry status {res.entry_status.value}",
            f"routes {len(res.records)}/{res.progress[1]}",
            f"scoring {res.scoring_version}",
            f"seed {res.seed}",
            f"mujoco {res.mujoco_version}",
        )
    )
    g = res.global_record
    cards = ""
    if g is not None:
        sd = "" if g.std_composed is None else f" ± {g.std_composed:.2f}"
        cards = (
            '<div class="cards">'
            f'<div class="card"><b>{g.score_composed:.2f}{sd}</b><span>driving score '
            "DS</span></div>"
            f'<div class="card"><b>{g.score_route:.2f}</b><span>route completion RC'
            "</span></div>"
            f'<div class="card"><b>{g.score_penalty:.3f}</b><span>infraction penalty '
            "IP</span></div></div>"
        )
    overview = ""
    if len(res.records) > 1:
        chart = [
            (f"#{r.index}", r.score_composed, r.score_route, r.score_penalty)
            for r in res.records
        ]
        score_chart(chart, out / "scores.png")
        overview = _overview(res)
    page = f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{_esc(results_path.name)} · mjtown leaderboard report</title>
<style>{_CSS}</style><script>{_JS}</script></head>
<body><main>
<h1>{_esc(results_path.name)}</h1>
<div class="meta">{meta}</div>
{cards}
{overview}
{chr(10).join(sections)}
</main></body></html>
"""
    path = out / "index.html"
    atomic_write(path, page)
    return path


def _overview(res) -> str:
    g = res.global_record
    per_km = ""
    if g is not None:
        cells = "".join(
            f"<td>{g.infractions.get(k, 0.0):.3f}</td>" for k in INFRACTION_KEYS
        )
        head = "".join(
            f"<th>{_esc(topdown.MARK_STYLE.get(k, (k,))[0])}</th>"
            for k in INFRACTION_KEYS
        )
        per_km = (
            f"<table><tr><th>per km</th>{head}</tr><tr><td>all routes</td>{cells}"
            "</tr></table>"
        )
    rows = []
    for r in res.records:
        n = sum(len(v) for v in r.infractions.values())
        rows.append(
            f'<tr><td><a href="#route-{r.index}">{r.index}</a></td>'
            f"<td>{_esc(r.route_id)}</td><td>{_esc(r.town)}</td>"
            f"<td>{_esc(r.weather)}</td><td>{_esc(r.status.value)}</td>"
            f"<td>{r.score_composed:.2f}</td><td>{r.score_route:.2f}</td>"
            f"<td>{r.score_penalty:.3f}</td><td>{n}</td></tr>"
        )
    return (
        '<section><h2>Routes</h2><div class="overview"><div>'
        "<table><tr><th>#</th><th>route</th><th>town</th><th>weather</th>"
        "<th>status</th><th>DS</th><th>RC</th><th>IP</th><th>infractions</th></tr>"
        + "\n".join(rows)
        + "</table>"
        + per_km
        + '</div><img src="scores.png" alt="DS, RC and IP per route"></div>'
        + "</section>"
    )
