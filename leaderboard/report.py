"""``leaderboard report``: a static HTML page of a results file, pictures by OpenCV.

The page has the global scores, a per-route bar chart of DS / RC / IP
(``scores.png``), and per route its status, scores and infraction messages; where
the run was recorded (``--record DIR``, found with ``--logs``), a top-down plot of
the dense route, the driven trajectory and every infraction (criteria re-run on the
saved log), and a link to the route's mp4.
"""

from __future__ import annotations

import html
import logging
import os
from pathlib import Path

import cv2
import numpy as np

from leaderboard.results import Results
from leaderboard.scoring import KEY_OF

log = logging.getLogger(__name__)

_CHART_BGR = {"DS": (180, 90, 30), "RC": (60, 160, 60), "IP": (40, 40, 200)}


def load_results(path) -> Results:
    """``Results.load`` with a one-line error naming the file."""
    try:
        return Results.load(path)
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise ValueError(
            f"results file {str(path)!r}: expected a leaderboard results JSON: "
            f"{' '.join(str(exc).split())}; to fix, pass the --checkpoint file of a run"
        ) from exc


def score_chart(rows: list[tuple[str, float, float, float]], path: Path) -> Path:
    """Grouped bars of DS, RC (0-100) and IP (x100) per route, as a PNG.

    Args:
        rows: ``(label, ds, rc, ip)`` per route.
        path: output PNG.
    """
    n = max(len(rows), 1)
    group, bar, h, top, left = 60, 16, 260, 20, 40
    w = left + n * group + 20
    img = np.full((h + top + 40, w, 3), 255, dtype=np.uint8)
    for v in range(0, 101, 25):
        y = top + h - int(h * v / 100)
        cv2.line(img, (left, y), (w - 10, y), (225, 225, 225), 1)
        cv2.putText(
            img,
            str(v),
            (4, y + 4),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.35,
            (90, 90, 90),
            1,
            cv2.LINE_AA,
        )
    for i, (label, ds, rc, ip) in enumerate(rows):
        x0 = left + i * group + 6
        for k, (name, val) in enumerate((("DS", ds), ("RC", rc), ("IP", ip * 100))):
            y = top + h - int(h * max(0.0, min(val, 100.0)) / 100)
            x = x0 + k * bar
            cv2.rectangle(img, (x, y), (x + bar - 3, top + h), _CHART_BGR[name], -1)
        cv2.putText(
            img,
            label[:8],
            (x0, top + h + 16),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.35,
            (40, 40, 40),
            1,
            cv2.LINE_AA,
        )
    for k, name in enumerate(_CHART_BGR):
        x = left + k * 50
        cv2.rectangle(
            img, (x, top + h + 24), (x + 10, top + h + 34), _CHART_BGR[name], -1
        )
        cv2.putText(
            img,
            name if name != "IP" else "IPx100",
            (x + 14, top + h + 33),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.35,
            (40, 40, 40),
            1,
            cv2.LINE_AA,
        )
    cv2.imwrite(str(path), img)
    return path


def trajectory_plot(npz: Path, out: Path) -> Path:
    """Top-down PNG of a recorded route: route, trajectory, infraction markers."""
    from leaderboard import criteria
    from leaderboard.record import EpisodeLog
    from leaderboard.video import trajectory_image
    from scenarios import planner

    ep = EpisodeLog.load(npz)
    road_map = planner.road_map_for(ep.header.town)
    marks = []
    for ev in criteria.detect_all(ep, road_map):
        key = KEY_OF.get(ev.type)
        if key is not None:
            marks.append((key, np.asarray(ev.pos), key.replace("_", " ")))
    img = trajectory_image(road_map, ep.route.points, ep.pos, marks)
    cv2.imwrite(str(out), img)
    return out


def _find(logs: Path | None, stem: str, ext: str) -> Path | None:
    if logs is None:
        return None
    p = logs / f"{stem}{ext}"
    return p if p.is_file() else None


def write_report(results_path, out=None, logs=None) -> Path:
    """Write ``index.html`` (+ PNGs) for a results file; returns the HTML path.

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
    rows, chart = [], []
    for r in res.records:
        stem = f"route_{r.index:03d}_{r.route_id.removeprefix('RouteScenario_')}"
        chart.append((f"#{r.index}", r.score_composed, r.score_route, r.score_penalty))
        img_html = ""
        npz = _find(logs, stem, ".npz")
        if npz is not None:
            try:
                png = trajectory_plot(npz, out / f"route_{r.index:03d}.png")
                img_html = f'<img src="{png.name}" width="320">'
            except Exception as exc:  # a broken log must not sink the report
                log.warning("route %d: no trajectory plot: %s", r.index, exc)
        mp4 = _find(logs, stem, ".mp4")
        video = ""
        if mp4 is not None:
            rel = os.path.relpath(mp4, out)
            video = f'<a href="{html.escape(rel)}">{html.escape(mp4.name)}</a>'
        msgs = "<br>".join(
            html.escape(f"{k}: {m}") for k, v in r.infractions.items() for m in v
        )
        rows.append(
            f"<tr><td>{r.index}</td><td>{html.escape(r.route_id)}</td>"
            f"<td>{html.escape(r.town)}</td><td>{html.escape(r.weather)}</td>"
            f"<td>{html.escape(r.status.value)}</td><td>{r.score_composed:.2f}</td>"
            f"<td>{r.score_route:.2f}</td><td>{r.score_penalty:.3f}</td>"
            f"<td>{msgs}</td><td>{img_html}</td><td>{video}</td></tr>"
        )
    score_chart(chart, out / "scores.png")
    g = res.global_record
    head = "<p>no routes</p>"
    if g is not None:
        sd = "" if g.std_composed is None else f" ± {g.std_composed:.2f}"
        per_km = ", ".join(f"{k} {v:.3f}/km" for k, v in g.infractions.items())
        head = (
            f"<p><b>DS {g.score_composed:.2f}{sd}</b>, RC {g.score_route:.2f}, "
            f"IP {g.score_penalty:.3f}; {html.escape(per_km)}</p>"
        )
    page = f"""<!doctype html>
<html><head><meta charset="utf-8"><title>mjtown leaderboard report</title>
<style>body{{font-family:sans-serif}} td,th{{border:1px solid #ccc;padding:4px;
vertical-align:top;font-size:12px}} table{{border-collapse:collapse}}</style></head>
<body><h1>{html.escape(results_path.name)}</h1>
<p>entry status: {html.escape(res.entry_status.value)}; routes
{len(res.records)}/{res.progress[1]}; track {html.escape(res.track)}; scoring
{html.escape(res.scoring_version)}; seed {res.seed}; mujoco
{html.escape(res.mujoco_version)}</p>
{head}
<img src="scores.png">
<table><tr><th>index</th><th>route</th><th>town</th><th>weather</th><th>status</th>
<th>DS</th><th>RC</th><th>IP</th><th>infractions</th><th>top-down</th><th>video</th>
</tr>
{chr(10).join(rows)}
</table></body></html>
"""
    path = out / "index.html"
    path.write_text(page, encoding="utf-8")
    return path
