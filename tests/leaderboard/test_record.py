"""EpisodeLog: append, freeze, atomic .npz save / load, deterministic state hash."""

from __future__ import annotations

import numpy as np
import pytest
from lb_episodes import build_log, load_fixture

from leaderboard.record import Contact, EpisodeHeader, EpisodeLog
from sim.errors import EpisodeFinishedError
from sim.types import Control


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
