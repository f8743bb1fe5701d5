"""policy collect through the real leaderboard runner on the smoke suite (Tiny town)."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from policy.collect.collector import CollectorAgent, collector_sensors
from policy.collect.run import CollectOptions, collect, weather_for_seed
from policy.data import layout
from policy.data.dataset import read_rgb, read_seg
from sim.sensors.depth import CARLA_FAR, carla_depth_decode

STEP = CARLA_FAR / (2**24 - 1)  # one depth code [m]


class RawDepthCollector(CollectorAgent):
    """The collector, also saving the camera's raw depth and seg (for the test)."""

    def _save(self, inp, *args):
        i = self.writer.frames
        super()._save(inp, *args)
        raw = self.route_dir / "raw"
        raw.mkdir(exist_ok=True)
        np.save(raw / f"depth_{i:04d}.npy", inp["depth_front"][1])
        np.save(raw / f"seg_{i:04d}.npy", inp["seg_front"][1])


AGENT = f"{Path(__file__).resolve()}:RawDepthCollector"


def _gl_or_skip():
    import mujoco

    try:
        r = mujoco.Renderer(mujoco.MjModel.from_xml_string("<mujoco/>"), 8, 8)
        r.close()
    except Exception as exc:  # noqa: BLE001 - any GL failure means no context
        pytest.skip(f"no GL context: {exc}")


def _opts(out, **kw):
    base = dict(suite="smoke", out=str(out), agent=AGENT, progress=False)
    return CollectOptions(**(base | kw))


@pytest.fixture(scope="module")
def first(tmp_path_factory):
    _gl_or_skip()
    out = tmp_path_factory.mktemp("collect")
    summary = collect(_opts(out, routes_subset="0", max_frames=4))
    return out, summary


@pytest.mark.render
def test_collect_writes_every_file_of_every_frame(first):
    out, s = first
    assert s.fatal == "" and s.frames == 4 and s.routes_run == 1
    rd = out / "Tiny_smoke" / "smoke_route0_rep0"
    done = json.loads((rd / layout.DONE_FILE).read_text())
    assert done["frames"] == 4 and done["end"] == "max_frames"
    assert done["frames"] == (done["steps"] - 1) // 10 + 1  # frames at ticks 0, 10, ..
    assert done["stale_frames"] == 0
    # the frame cap is a normal end: "Failed" (not completed), not an agent crash
    assert done["status"] == "Failed"
    res = json.loads((out / layout.RESULTS_FILE).read_text())
    assert len(res["_checkpoint"]["records"]) == 1
    rec = res["_checkpoint"]["records"][0]
    assert rec["status"] == "Failed" and rec["message"] == "stopped at max_frames"
    assert s.per_route[0][2] == "Failed"
    assert layout.frame_indices(rd) == [0, 1, 2, 3]
    for i in range(4):
        for kind in layout.SUBDIRS:
            assert layout.frame_path(rd, kind, i).is_file(), (kind, i)
        m = json.loads(layout.frame_path(rd, "measurements", i).read_text())
        assert set(layout.MEASUREMENT_KEYS + layout.EXTRA_KEYS) <= set(m)
        assert m["tick"] == 10 * i and m["frame"] == i
        assert m["t"] == pytest.approx(0.5 * i, abs=1e-6)
        assert m["weather_id"] == 0 and m["weather"]["sun_altitude_angle"] == 75.0
        # GNSS metric frame: x north = world y, y east = world x; theta = compass
        assert abs(m["x"] - m["gt_y"]) < 0.1 and abs(m["y"] - m["gt_x"]) < 0.1
        want = (math.pi / 2 - m["gt_yaw"]) % (2 * math.pi)
        assert abs((m["theta"] - want + math.pi) % (2 * math.pi) - math.pi) < 1e-3
        assert m["command"] in (1, 2, 3, 4, 5, 6)
        # depth PNG decodes back to the camera depth within one code step
        depth = carla_depth_decode(read_rgb(layout.frame_path(rd, "depth", i)))
        raw = np.load(rd / "raw" / f"depth_{i:04d}.npy")
        assert depth.shape == (300, 400) and raw.dtype == np.float32
        assert np.abs(depth - raw.astype(np.float64)).max() <= STEP
        seg = read_seg(layout.frame_path(rd, "seg", i))
        np.testing.assert_array_equal(seg, np.load(rd / "raw" / f"seg_{i:04d}.npy"))
        assert read_rgb(layout.frame_path(rd, "rgb", i)).shape == (300, 400, 3)
        pts = np.load(layout.frame_path(rd, "lidar", i))
        assert pts.dtype == np.float32 and pts.ndim == 2 and pts.shape[1] == 4
        assert len(pts) > 10_000
        # the LiDAR frame is the sensor's: the ground lies 2.5 m below it
        assert float(np.percentile(pts[:, 2], 1)) == pytest.approx(-2.5, abs=0.1)


@pytest.mark.render
def test_resume_skips_done_and_redoes_half_written(first):
    out, _ = first
    rd0 = out / "Tiny_smoke" / "smoke_route0_rep0"
    stamp = (rd0 / layout.DONE_FILE).stat().st_mtime_ns
    rd1 = out / "Tiny_smoke" / "smoke_route1_rep0"
    (rd1 / "measurements").mkdir(parents=True)
    (rd1 / "measurements" / "0000.json").write_text("{")
    (rd1 / "junk.txt").write_text("half-written")
    s = collect(_opts(out, routes_subset="0-1", max_frames=7))
    assert (s.routes_skipped, s.routes_run, s.frames, s.frames_total) == (1, 1, 3, 7)
    assert not (rd1 / "junk.txt").exists()
    assert json.loads((rd1 / layout.DONE_FILE).read_text())["frames"] == 3
    assert layout.frame_indices(rd1) == [0, 1, 2]
    assert (rd0 / layout.DONE_FILE).stat().st_mtime_ns == stamp  # untouched
    again = collect(_opts(out, routes_subset="0-1", max_frames=7))
    assert (again.routes_skipped, again.routes_run, again.frames) == (2, 0, 0)


def test_sensor_rig_and_weather_choice():
    specs = {s.id: s for s in collector_sensors()}
    assert set(specs) == {"rgb_front", "depth_front", "seg_front", "lidar", "gps",
                          "imu", "speed"}  # fmt: skip
    for k in ("rgb_front", "depth_front", "seg_front"):
        s = specs[k]
        assert (s.x, s.y, s.z, s.width, s.height, s.fov) == (1.3, 0, 2.3, 400, 300, 100)
        assert s.rate_hz == 2.0
    lid = specs["lidar"]
    assert (lid.x, lid.z, lid.rate_hz, lid.channels, lid.range) == (1.3, 2.5, 2, 64, 85)
    from scenarios import weather as wx

    names = {weather_for_seed(s) for s in range(200)}
    assert names == set(wx.PRESET_NAMES) and weather_for_seed(7) == weather_for_seed(7)
    assert layout.set_name("town01_tiny", "Town01") == "Town01_tiny"
    assert layout.set_name("smoke", "Tiny") == "Tiny_smoke"


@pytest.mark.slow
@pytest.mark.render
def test_full_route_frame_count(tmp_path):
    _gl_or_skip()
    s = collect(_opts(tmp_path, routes_subset="2"))
    rd = tmp_path / "Tiny_smoke" / "smoke_route2_rep0"
    done = json.loads((rd / layout.DONE_FILE).read_text())
    assert done["status"] == "Completed" and done["end"] == "route_end"
    assert done["frames"] == (done["steps"] - 1) // 10 + 1 == s.frames
    assert layout.frame_indices(rd) == list(range(done["frames"]))


@pytest.mark.render
def test_weather_changes_within_a_route(tmp_path):
    _gl_or_skip()
    from policy.collect.weather_switch import weather_sequence
    from scenarios import weather as wx

    s = collect(_opts(tmp_path, routes_subset="0", max_frames=6, weather="all"))
    assert s.frames == 6
    rd = tmp_path / "Tiny_smoke" / "smoke_route0_rep0"
    done = json.loads((rd / layout.DONE_FILE).read_text())
    ms = [json.loads(layout.frame_path(rd, "measurements", i).read_text())
          for i in range(6)]  # fmt: skip
    first = weather_for_seed(done["seed"])
    # frame 0 under the route's preset, then a new draw every 10 ticks (each frame)
    want = [first, *weather_sequence(done["seed"], 5)]
    assert [m["weather_id"] for m in ms] == [wx.PRESET_NAMES.index(n) for n in want]
    assert len(set(want)) >= 3
    for m, n in zip(ms, want, strict=True):
        assert m["weather"] == wx.load(n).to_dict()
    # the images follow: the sky's brightness (top rows) tracks the sun altitude
    sky = [float(read_rgb(layout.frame_path(rd, "rgb", i))[:40].mean()) for i in
           range(6)]  # fmt: skip
    alt = [m["weather"]["sun_altitude_angle"] for m in ms]
    pairs = [(a, b) for a, b in zip(alt, sky, strict=True)]
    noon = [b for a, b in pairs if a > 30]
    dusk = [b for a, b in pairs if a <= 30]
    # smoke route 0: presets at altitude 15 and 75 deg; measured 82-112 vs 151-154
    assert noon and dusk and min(noon) - max(dusk) > 20.0, pairs


def test_route_frames_caps_every_route_and_spreads_the_budget_over_towns(tmp_path):
    from types import SimpleNamespace

    from policy.collect.run import _round_robin

    _gl_or_skip()
    s = collect(_opts(tmp_path, routes_subset="0-1", route_frames=3, max_frames=100))
    assert (s.routes_run, s.frames, s.frames_total) == (2, 6, 6)
    for r in (0, 1):
        done = json.loads(
            (
                tmp_path / "Tiny_smoke" / f"smoke_route{r}_rep0" / layout.DONE_FILE
            ).read_text()
        )
        assert done["frames"] == 3 and done["end"] == "max_frames"
    # round-robin: every town's first route, then every town's second, ...
    jobs = [SimpleNamespace(town=t, i=i) for i, t in enumerate("AAABBC")]
    assert [(j.town, j.i) for j in _round_robin(jobs)] == [
        ("A", 0), ("B", 3), ("C", 5), ("A", 1), ("B", 4), ("A", 2)
    ]  # fmt: skip
    with pytest.raises(ValueError, match="--route-frames: expected >= 1"):
        _opts(tmp_path, route_frames=0)
