"""``leaderboard report``: timed infractions with thumbnails, maps with legends,
browser-playable videos; on a hand-built Tiny episode and on a real recorded run."""

from __future__ import annotations

import html
import json
import re
import subprocess
import sys

import cv2
import mujoco
import numpy as np
import pytest

from leaderboard import plots, report, topdown, video
from leaderboard.record import EpisodeLog
from leaderboard.results import Results
from scenarios.routes import planner
from tests._support.lb_cli import env, lb
from tests._support.lb_report import (
    FPS,
    FRAME_H,
    FRAME_W,
    PANELS,
    T_HIT,
    grey,
    hand_log,
    write_run,
)
from worlds import catalog
from worlds.semantics import SemanticClass

needs_h264 = pytest.mark.skipif(
    video.h264_encoder() is None, reason="no ffmpeg with an H.264 encoder"
)


@needs_h264
def test_hand_built_collision_listed_with_time_thumbnail_and_video(tmp_path):
    path, rec_dir, times = write_run(tmp_path)
    out = report.write_report(path, tmp_path / "rep", rec_dir)
    page = out.read_text()
    # The collision row: number 1, its time, its type; the seek link to frame 122.
    row = re.search(r"<tr><td><span class=\"num\"[^>]*>1</span>.*?</tr>", page).group()
    assert "12.35 s" in row and "collision: vehicle" in row and "npc_9" in row
    k = int(np.argmin(np.abs(np.array(times) - T_HIT)))
    assert k == 122  # 12.33 s (12.43 s is the next frame)
    assert f"seek('v0', {k / FPS:.3f})" in row
    # The thumbnail: frame 122's camera and map panels, 240 x 560 px.
    thumb = tmp_path / "rep" / "route_000_inf1.jpg"
    assert thumb.stat().st_size > 0
    img = cv2.imread(str(thumb))
    assert img.shape == (240, 320 + 240, 3)
    assert abs(float(img.mean()) - grey(k)) < 6.0  # frame 122, not 121 or 123
    # The video: H.264 4:2:0 in the report's videos/, in a <video> element.
    info = video.probe(tmp_path / "rep" / "videos" / "route_000_1.mp4")
    assert (info.codec, info.pix_fmt) == ("h264", "yuv420p")
    assert (info.width, info.height, info.frames) == (FRAME_W, FRAME_H, 200)
    assert (
        '<video id="v0" controls preload="metadata" src="videos/route_000_1.mp4"'
        in page
    )
    # The map: a PNG with a legend naming buildings, props and the overlays.
    legend = re.search(r'alt="top-down map; legend: ([^"]*)"', page).group(1)
    for label in (
        "planned route",
        "driven trajectory",
        "start",
        "collision: vehicle",
        "road",
        "sidewalk",
        "building",
        "tree",
        "pole / lamp",
    ):
        assert label in legend.split(", ")
    assert (tmp_path / "rep" / "route_000.png").stat().st_size > 0


def test_route_plot_draws_buildings_markers_and_legend():
    ep = hand_log()
    rm = planner.road_map_for("Tiny")
    st = topdown.statics_for_town("Tiny")
    hit = ep.pos[round(T_HIT / 0.05) - 1]
    img, labels = topdown.route_plot(
        rm, ep.route.points, ep.pos, [("collisions_vehicle", hit, 1)], st, size=500
    )
    td = topdown.TopDown(rm, topdown.route_bounds(ep.route.points), 500, 0.0, st)
    assert img.shape[1] == td.w and img.shape[0] > td.h  # map + legend panel
    m, legend = img[: td.h], img[td.h :]
    building = np.all(m == topdown.STATIC_STYLE[int(SemanticClass.BUILDING)][1], axis=2)
    assert building.sum() > 2000  # Tiny's blocks of houses, in pixels
    marker = np.all(m == topdown.MARK_STYLE["collisions_vehicle"][1], axis=2)
    u, v = td.px(hit[:2])[0]
    assert marker[v - 5 : v + 6, u - 5 : u + 6].sum() > 40  # the disc at the hit
    assert (legend == 255).all(axis=2).mean() > 0.5  # a white panel with entries
    assert labels[:4] == [
        "planned route",
        "driven trajectory",
        "start",
        "collision: vehicle",
    ]
    assert {"road", "sidewalk", "building", "tree", "pole / lamp"} <= set(labels)


def test_statics_from_model_match_the_town_file():
    xml = catalog.ensure_built("Tiny")
    text = xml.read_text()
    st = topdown.statics_from_model(mujoco.MjModel.from_xml_path(str(xml)))
    for cls in (SemanticClass.BUILDING, SemanticClass.POLE, SemanticClass.VEGETATION):
        n = len(re.findall(rf'name="col_{cls.name.lower()}_\d+"', text))
        assert n > 0 and int((st.cls == cls).sum()) == n
    b = st.cls == SemanticClass.BUILDING
    assert not st.round[b].any() and (st.half[b] > 1.0).all()  # boxes, metres wide


@needs_h264
def test_mp4v_recording_is_transcoded_for_the_browser(tmp_path):
    path, rec_dir, _ = write_run(tmp_path, codec_h264=False)
    assert video.probe(rec_dir / "route_000_1.mp4").codec == "mpeg4"
    page = report.write_report(path, tmp_path / "rep", rec_dir).read_text()
    info = video.probe(tmp_path / "rep" / "videos" / "route_000_1.mp4")
    assert (info.codec, info.pix_fmt, info.frames) == ("h264", "yuv420p", 200)
    assert "transcoded from mpeg4 to H.264" in page


def test_without_ffmpeg_videos_fall_back_and_the_report_says_so(tmp_path):
    code = f"""
import logging, sys
logging.basicConfig(level=logging.WARNING, format="%(message)s")
from pathlib import Path
from tests._support.lb_report import write_run
from leaderboard import report, video
assert video.ffmpeg_exe() is None and video.h264_encoder() is None
tmp = Path({str(tmp_path)!r})
path, rec_dir, _ = write_run(tmp, codec_h264=True)
print("CODEC", video.load_frames_meta(rec_dir / "route_000_1.mp4")["codec"])
print(report.write_report(path, tmp / "rep", rec_dir).read_text())
"""
    empty = tmp_path / "bin"  # a PATH without ffmpeg
    empty.mkdir()
    e = env() | {
        "IMAGEIO_FFMPEG_EXE": str(tmp_path / "no-ffmpeg"),
        "PATH": str(empty),
    }
    p = subprocess.run(
        [sys.executable, "-c", code], env=e, capture_output=True, text=True, timeout=120
    )
    assert p.returncode == 0, p.stderr[-2000:]
    assert "CODEC mp4v" in p.stdout
    assert "no ffmpeg with an H.264 encoder" in p.stderr
    page = html.unescape(p.stdout)
    assert "which browsers do not play; to fix, pip install 'mjtown[video]'" in page
    assert "<video" not in p.stdout and 'href="../rec/route_000_1.mp4"' in p.stdout
    assert "12.35 s" in p.stdout  # times and thumbnails need no ffmpeg


@needs_h264
def test_recorded_smoke_route_report(tmp_path):
    rec_dir, ckpt = tmp_path / "rec", tmp_path / "r.json"
    r = lb(
        "run", "--routes", "smoke", "--routes-subset", "1", "--agent", "constant",
        "--record", str(rec_dir), "--checkpoint", str(ckpt), "-q",
    )  # fmt: skip
    assert ckpt.is_file(), r.stderr[-2000:]
    r = lb("report", str(ckpt), "--out", str(tmp_path / "rep"))
    assert r.returncode == 0, r.stderr[-2000:]
    page = (tmp_path / "rep" / "index.html").read_text()
    mp4 = rec_dir / "route_000_1.mp4"
    info = video.probe(mp4)
    meta = video.load_frames_meta(mp4)
    assert (info.codec, info.pix_fmt, info.height) == ("h264", "yuv420p", 240)
    assert meta["codec"] == "h264" and len(meta["t"]) == info.frames > 50
    assert np.allclose(np.diff(meta["t"]), 0.1)  # one frame per 2 control steps
    # Every infraction of the results, with the re-judged log's time and a frame.
    rec = Results.load(ckpt).records[0]
    ep = EpisodeLog.load(rec_dir / "route_000_1.npz")
    items = report.route_items(rec, ep, planner.road_map_for("Tiny"))
    assert len(items) == sum(len(v) for v in rec.infractions.values()) >= 1
    for it in items:
        assert it.t is not None and f"{it.t:.2f}" in page
        thumb = tmp_path / "rep" / f"route_000_inf{it.number}.jpg"
        assert cv2.imread(str(thumb)).shape == (240, 320 + 240, 3)
    assert '<video id="v0"' in page and 'src="videos/route_000_1.mp4"' in page
    assert json.loads(json.dumps(meta["panels"])) == PANELS


def test_timeline_marks_the_infraction_time():
    t = np.arange(1, 401) * 0.05  # 0.05 .. 20 s
    speed = np.minimum(t, 8.0)  # [m/s]
    img = plots.timeline(t, speed, [("collisions_vehicle", T_HIT, 1)], width=640)
    assert img.shape == (170, 640, 3)
    bgr = topdown.MARK_STYLE["collisions_vehicle"][1]
    cols = np.flatnonzero(np.all(img == bgr, axis=2)[60:140].any(axis=0))
    x = 44 + (640 - 44 - 12) * T_HIT / 20.0  # the plot spans 44 .. 628 px
    assert len(cols) and abs(cols.mean() - x) <= 1.0
