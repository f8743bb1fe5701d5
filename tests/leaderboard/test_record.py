"""EpisodeLog: append, freeze, atomic .npz save / load, deterministic state hash."""

from __future__ import annotations

import numpy as np
import pytest

from leaderboard import video
from leaderboard.record import Contact, EpisodeHeader, EpisodeLog
from sim.types import Control
from tests._support.lb_episodes import build_log, load_fixture
from worlds.errors import EpisodeFinishedError


def small_log(wall=0.001, n=1500) -> EpisodeLog:
    spec = load_fixture("clean")
    base = build_log(spec)
    log = EpisodeLog(
        EpisodeHeader("T", "1", seed=3),
        base.route,
        base.keypoints,
        n_lights=2,
        capacity=16,
    )  # grows by chunks past 16 rows
    for i in range(n):
        contacts = [Contact(5, 10, "npc_1", (i * 0.1, 0.0, 0.5))] if i == 7 else None
        log.append(
            i / 20,
            (i * 0.5, 0.0, 0.0),
            0.0,
            10.0,
            (10.0, 0.0, 0.0),
            Control(0.1, 0.5, 0.0),
            [0, 2],
            contacts,
            wall,
        )
    log.append(
        n / 20,
        (0, 0, 0),
        0,
        0,
        (0, 0, 0),
        (0, 0, 1),
        [1, 1],
        np.array([[12, 1], [13, 8]]),
    )
    return log


def test_append_and_columns():
    log = small_log()
    assert len(log) == 1501
    assert log.pos.shape == (1501, 3) and log.lights.dtype == np.int8
    assert log.control[0] == pytest.approx([0.1, 0.5, 0.0])
    assert log.t[1500] == 75.0 and log.duration == 75.0
    assert list(log.contact_step) == [7, 1500, 1500]
    assert list(log.contact_actor) == ["npc_1", "static:12", "static:13"]
    assert log.contact_pos[0] == pytest.approx([0.7, 0.0, 0.5])
    assert log.contact_pos[1] == pytest.approx([0.0, 0.0, 0.0])  # ego position
    r = log.row(-1)
    assert r.step == 1500 and r.t == 75.0
    with pytest.raises(ValueError):
        log.pos[0, 0] = 1.0  # read-only views


def test_freeze_and_hash():
    a, b = small_log(wall=0.001), small_log(wall=0.5)
    h = a.state_hash()
    assert len(h) == 64 and h == b.state_hash()  # wall-clock excluded
    a.freeze()
    assert a.state_hash() == h
    with pytest.raises(EpisodeFinishedError, match="expected an open log"):
        a.append(0, (0, 0, 0), 0, 0, (0, 0, 0), (0, 0, 0), [0, 0])
    c = small_log(n=1499)
    assert c.state_hash() != h


def test_save_load_round_trip(tmp_path):
    log = small_log().freeze()
    log.add_event(3, "Scenario3")
    p = log.save(tmp_path / "ep.npz")
    back = EpisodeLog.load(p)
    assert back.frozen and len(back) == len(log)
    assert back.state_hash() == log.state_hash()
    assert back.header == log.header
    np.testing.assert_array_equal(back.wall, log.wall)
    np.testing.assert_array_equal(back.route.points, log.route.points)
    assert back.route.length == pytest.approx(198.0)
    assert list(back.contact_actor) == list(log.contact_actor)
    assert back.events == [(3, "Scenario3")]
    hdr = EpisodeLog.read_header(p)
    assert hdr["n_steps"] == 1501 and hdr["state_hash"] == log.state_hash()
    assert [q.name for q in tmp_path.iterdir()] == ["ep.npz"]  # no stray tmp file


# -- the --record video ---------------------------------------------------------------

needs_h264 = pytest.mark.skipif(
    video.h264_encoder() is None, reason="no ffmpeg with an H.264 encoder"
)


def _grey(k: int) -> int:
    return 20 + (37 * k) % 200  # 37 levels between neighbours


@needs_h264
def test_video_writer_h264_padded_exact_frames(tmp_path):
    p = tmp_path / "v.mp4"
    w = video.VideoWriter(p, fps=10.0)
    for k in range(25):
        w.write(np.full((61, 101, 3), _grey(k), dtype=np.uint8))  # odd: padded
    assert not p.exists()  # appears only when finished
    assert w.close() == p and w.codec == "h264"
    assert sorted(q.name for q in tmp_path.iterdir()) == ["v.mp4"]
    info = video.probe(p)
    assert (info.codec, info.pix_fmt) == ("h264", "yuv420p") and info.browser_playable
    assert (info.width, info.height, info.frames, info.fps) == (102, 62, 25, 10.0)
    frames = video.read_frames(p, [24, 0, 7])
    assert sorted(frames) == [0, 7, 24]
    for k, img in frames.items():
        assert img.shape == (62, 102, 3) and abs(img.mean() - _grey(k)) < 6


def test_video_writer_mp4v_and_size_check(tmp_path):
    p = tmp_path / "v.mp4"
    w = video.VideoWriter(p, fps=10.0, h264=False)
    w.write(np.zeros((40, 64, 3), np.uint8))
    with pytest.raises(ValueError, match=r"expected 64x40 frames: got 64x42"):
        w.write(np.zeros((42, 64, 3), np.uint8))
    w.close()
    info = video.probe(p)
    assert info.frames == 1 and not info.browser_playable
    assert info.codec in ("mpeg4", "mp4v")
    assert video.VideoWriter(tmp_path / "none.mp4").close() is None  # no frames


def test_frames_meta_and_nearest_frame(tmp_path):
    mp4 = tmp_path / "route_000_1.mp4"
    times = [0.1, 0.2, 0.3, 0.4]
    panels = [["camera", 0, 320], ["map", 320, 560]]
    video.write_frames_meta(mp4, times, 10, "h264", (560, 240), panels)
    assert video.frames_path(mp4).name == "route_000_1.frames.json"
    meta = video.load_frames_meta(mp4)
    assert meta["panels"] == panels and (meta["width"], meta["height"]) == (560, 240)
    t = video.load_frame_times(mp4)
    assert list(t) == times
    assert [video.nearest_frame(t, x) for x in (0.0, 0.26, 0.34, 9.0)] == [0, 2, 2, 3]
    assert video.nearest_frame(np.zeros(0), 1.0) == -1
    assert video.load_frame_times(tmp_path / "other.mp4") is None


@needs_h264
def test_video_writer_survives_a_killed_encoder(tmp_path):
    p = tmp_path / "v.mp4"
    w = video.VideoWriter(p, fps=10.0)
    w.write(np.zeros((64, 64, 3), np.uint8))
    w._proc.kill()  # the real ffmpeg process dies mid-video
    w._proc.wait()
    for _ in range(50):  # more than a pipe buffer: the write fails, quietly
        w.write(np.zeros((64, 64, 3), np.uint8))
    assert w.close() is None and w.frames < 51
    assert list(tmp_path.iterdir()) == []  # no video, no temporary left
