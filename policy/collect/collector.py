"""``CollectorAgent``: the privileged expert that also records TF-style training data.

It drives exactly as ``policy.expert.ExpertAgent`` (privileged track, ground truth)
and additionally asks for the paper's data rig (its code's and TransFuser's
``base_agent.py``):

* ``rgb_front``, ``depth_front``, ``seg_front``: 400x300, fov 100, at (1.3, 0, 2.3) m,
* ``lidar``: CARLA-like 64 channels, +10/-30 deg, 85 m, 938 points per channel
  (600k points/s at 10 Hz), at (1.3, 0, 2.5) m, yaw 0,

all at ``rate_hz = 2`` so they render only on every 10th tick, plus ``gps``,
``imu`` and ``speed`` every tick. Every 10 ticks (ticks 0, 10, 20, ...) it writes
one frame (``policy.data.layout``) through a ``FrameWriter``.

Measurements follow TF: ``x, y`` from the GNSS (``geometry.gnss_to_xy``), ``theta``
the compass, ``command`` the RoadOption of the near node of ``RoutePlanner(4.0,
50.0)`` on the dense GNSS plan, ``x_command, y_command`` the far node of
``RoutePlanner(7.5, 25.0)`` on the leaderboard's downsampled GNSS plan, ``steer``
the expert's steer before execution noise, ``throttle``/``brake`` its output; the
hazard flags are the expert's.

Config (``--agent-config``, JSON): ``out`` (required: the output dir),
``max_frames`` (None: no cap; the frames already finished under ``out`` count),
``lidar`` (True), ``steer_noise`` (0.0: TF uses 0.01), ``frame_every`` (10),
``weather_every`` (0: the route's weather throughout; N: a new preset every N
ticks drawn from the route's seed, ``policy.collect.weather_switch``; the paper's
14-weather data use 10). Each frame's ``weather`` / ``weather_id`` are those it
was rendered under.
The route folder is named from the runner's ``set_route_info`` hook;
``done.json`` is written when the route ends (``destroy``).
"""

from __future__ import annotations

import json
import logging
import shutil
from pathlib import Path

import numpy as np

from policy.collect.writer import FrameWriter
from policy.data import geometry as G
from policy.data import layout
from policy.expert.expert import ExpertAgent, ExpertConfig
from sim.sensors import specs as S
from sim.sensors.specs import SensorSpec
from worlds.errors import MjtownError

log = logging.getLogger(__name__)

RATE_HZ = 2.0  # camera and LiDAR refresh: every 10th tick at 20 Hz
NEAR_PLANNER = (4.0, 50.0)
FAR_PLANNER = (7.5, 25.0)


class FrameBudgetReached(MjtownError, RuntimeError):
    """Raised by ``run_step`` once ``max_frames`` frames exist: ends the route."""


def collector_sensors(lidar: bool = True) -> list[SensorSpec]:
    """The data rig (module docstring), in mjtown's right-handed mount frame."""
    cam = dict(x=1.3, y=0.0, z=2.3, width=400, height=300, fov=100.0, rate_hz=RATE_HZ)
    out = [
        SensorSpec(type=S.CAMERA_RGB, id="rgb_front", **cam),
        SensorSpec(type=S.CAMERA_DEPTH, id="depth_front", **cam),
        SensorSpec(type=S.CAMERA_SEG, id="seg_front", **cam),
    ]
    if lidar:
        out.append(
            SensorSpec(
                type=S.LIDAR,
                id="lidar",
                x=1.3,
                y=0.0,
                z=2.5,
                rate_hz=RATE_HZ,
                channels=64,
                range=85.0,
                upper_fov=10.0,
                lower_fov=-30.0,
                points_per_channel=938,
                rotation_frequency=10.0,
            )  # fmt: skip
        )
    out += [
        SensorSpec(type=S.GNSS, id="gps", x=0.0, y=0.0, z=0.0),
        SensorSpec(type=S.IMU, id="imu", x=0.0, y=0.0, z=0.0),
        SensorSpec(type=S.SPEEDOMETER, id="speed"),
    ]
    return out


def frames_done(out: str | Path) -> int:
    """Frames of every finished route folder under ``out`` (their ``done.json``)."""
    total = 0
    for p in Path(out).glob(f"*/*/{layout.DONE_FILE}"):
        try:
            total += int(json.loads(p.read_text(encoding="utf-8")).get("frames", 0))
        except (OSError, ValueError):
            continue
    return total


def read_config(config_path: str) -> dict:
    """The collector's JSON config (module docstring).

    Raises:
        ValueError: no file, unreadable JSON or no ``out``.
    """
    try:
        cfg = json.loads(Path(config_path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise ValueError(
            f"collector config {config_path!r}: expected a JSON file: {exc}; to fix, "
            'pass --agent-config with {"out": "data/dir"} (policy collect does)'
        ) from exc
    if not isinstance(cfg, dict) or not cfg.get("out"):
        raise ValueError(
            f"collector config {config_path!r}: expected an 'out' directory: got "
            f'{cfg!r}; to fix, add "out"'
        )
    return cfg


class CollectorAgent(ExpertAgent):
    """The expert plus TF-style data recording (module docstring).

    Args:
        config_path: the collector's JSON config.
    """

    def __init__(self, config_path: str = "") -> None:
        cfg = read_config(config_path)
        self.options = cfg
        expert = ExpertConfig(steer_noise=float(cfg.get("steer_noise", 0.0)))
        super().__init__(config_path, config=expert)

    # ------------------------------------------------------------------ lifecycle
    def setup(self, config_path: str) -> None:
        """Expert set-up plus the recording state. See base class."""
        super().setup(config_path)
        o = self.options
        self.out = Path(o["out"])
        self.every = int(o.get("frame_every", layout.FRAME_EVERY))
        self.with_lidar = bool(o.get("lidar", True))
        cap = o.get("max_frames")
        self.remaining = None if cap is None else int(cap) - frames_done(self.out)
        per_route = o.get("route_frames")
        if per_route is not None:
            self.remaining = (
                int(per_route)
                if self.remaining is None
                else min(self.remaining, int(per_route))
            )
        self.info: dict = {}
        self.writer: FrameWriter | None = None
        self.tick = 0
        self.stale = 0
        self.end = "route_end"
        self._last_rgb = None
        self._near = G.RoutePlanner(*NEAR_PLANNER)
        self._far = G.RoutePlanner(*FAR_PLANNER)
        self._weather: dict = {}
        self._weather_id = -1
        self.weather_every = int(o.get("weather_every", 0) or 0)
        self._switcher = None

    def sensors(self) -> list:
        """The data rig (``collector_sensors``). See base class."""
        return collector_sensors(self.with_lidar)

    def set_route_info(self, info: dict) -> None:
        """Name and (re)create the route folder (runner hook)."""
        from scenarios import weather as wx

        self.info = dict(info)
        self.route_dir = layout.route_folder(
            self.out,
            info["routes_file"],
            info["town"],
            info["route_id"],
            info["repetition"],
        )
        self.writer = FrameWriter(self.route_dir, fresh=True)
        self._rng = np.random.default_rng(int(info.get("seed", 0)))
        name = str(info.get("weather", ""))
        self._weather_id = (
            wx.PRESET_NAMES.index(name) if name in wx.PRESET_NAMES else -1
        )

    def set_global_plan(self, global_plan_gps, global_plan_world_coord) -> None:
        """Expert plans plus the GNSS planners of the measurements. See base class."""
        super().set_global_plan(global_plan_gps, global_plan_world_coord)
        self._near.set_route(list(global_plan_gps), gps=True)  # dense
        self._far.set_route(self._global_plan, gps=True)  # downsampled

    def destroy(self) -> None:
        """Finish the folder: ``done.json`` if it drove, else remove it."""
        w, self.writer = self.writer, None
        sw, self._switcher = self._switcher, None
        if sw is not None:
            sw.restore()  # the runner reuses the world for the next route
        try:
            if w is not None:
                if self.tick == 0:
                    w.close()
                    shutil.rmtree(w.route_dir, ignore_errors=True)
                else:
                    w.write_done(self.done_info(w.frames))
        finally:
            super().destroy()

    def done_info(self, frames: int) -> dict:
        """The ``done.json`` content (``layout.DONE_KEYS``; status filled later)."""
        i = self.info
        return {
            "frames": int(frames),
            "ticks": int(self.tick),
            "seed": int(i.get("seed", 0)),
            "status": "unknown",
            "end": self.end,
            "town": i.get("town"),
            "route_id": int(i.get("route_id", -1)),
            "routes_file": str(i.get("routes_file", "")),
            "repetition": int(i.get("repetition", 0)),
            "weather": str(i.get("weather", "")),
            "index": int(i.get("index", -1)),
            "suite": str(i.get("suite", "")),
            "stale_frames": int(self.stale),
        }

    # ------------------------------------------------------------------ step
    def run_step(self, input_data, timestamp):
        """The expert's control; every ``frame_every`` ticks also a frame."""
        if self.writer is None:
            raise RuntimeError(
                "expected set_route_info before run_step: got none; to fix, run the "
                "collector through the leaderboard runner (it calls the hook)"
            )
        if self.remaining is not None and self.writer.frames >= self.remaining:
            self.end = "max_frames"
            raise FrameBudgetReached(
                f"frame cap reached (max_frames {self.options.get('max_frames')}, "
                f"route_frames {self.options.get('route_frames')})"
            )
        control = super().run_step(input_data, timestamp)
        gps = np.asarray(input_data["gps"][1], dtype=np.float64)
        pos = G.gnss_to_xy(gps)
        theta = G.compass_to_theta(float(input_data["imu"][1][6]))
        near, near_cmd = self._near.run_step(pos)
        far, far_cmd = self._far.run_step(pos)
        if self.tick % self.every == 0:
            self._save(input_data, timestamp, control, pos, theta, near, near_cmd, far,
                       far_cmd)  # fmt: skip
        if self.weather_every > 0:
            self._maybe_switch_weather()
        self.tick += 1
        return control

    def _maybe_switch_weather(self) -> None:
        """After this tick's frame: a new preset for the next renders, if due."""
        from policy.collect.weather_switch import WeatherSwitcher
        from scenarios import weather as wx

        if self._switcher is None:
            if self.world is None or self.world.weather is None:
                return
            seed = int(self.info.get("seed", 0))
            self._switcher = WeatherSwitcher(self.world, seed, self.weather_every)
        sw = self._switcher
        if sw.due(self.tick + 1):
            name = sw.switch()
            self._weather = self.world.weather.to_dict()
            self._weather_id = wx.PRESET_NAMES.index(name)

    def _save(self, inp, t, control, pos, theta, near, near_cmd, far, far_cmd) -> None:
        rgb = inp["rgb_front"][1]
        if rgb is self._last_rgb:
            self.stale += 1
        self._last_rgb = rgb
        if not self._weather and self.world is not None and self.world.weather:
            self._weather = self.world.weather.to_dict()
        st = self.world.ego.state()
        a_near = G.bearing_deg(pos, theta, near)
        a_far = G.bearing_deg(pos, theta, far)
        m = {
            "x": float(pos[0]),
            "y": float(pos[1]),
            "theta": float(theta),
            "speed": float(inp["speed"][1]["speed"]),
            "target_speed": float(self.target_speed),
            "x_command": float(far[0]),
            "y_command": float(far[1]),
            "command": int(near_cmd),
            "steer": float(self.steer),
            "throttle": float(control.throttle),
            "brake": float(control.brake),
            "weather": dict(self._weather),
            "weather_id": int(self._weather_id),
            "near_node_x": float(near[0]),
            "near_node_y": float(near[1]),
            "far_node_x": float(far[0]),
            "far_node_y": float(far[1]),
            "is_vehicle_present": int(self.is_vehicle_present),
            "is_pedestrian_present": int(self.is_pedestrian_present),
            "is_red_light_present": int(self.is_red_light_present),
            "is_stop_sign_present": int(self.is_stop_sign_present),
            "should_slow": int(self.should_slow),
            "should_brake": int(self.should_brake),
            "angle": a_near / 90.0,
            "angle_unnorm": a_near,
            "angle_far_unnorm": a_far,
            "town": str(self.info.get("town", "")),
            "route_id": int(self.info.get("route_id", -1)),
            "routes_file": str(self.info.get("routes_file", "")),
            "repetition": int(self.info.get("repetition", 0)),
            "frame": int(self.writer.frames),
            "tick": int(self.tick),
            "t": float(t),
            "gt_x": float(st.position[0]),
            "gt_y": float(st.position[1]),
            "gt_z": float(st.position[2]),
            "gt_yaw": float(st.yaw),
            "gt_speed": float(st.speed),
            "near_command": int(near_cmd),
            "far_command": int(far_cmd),
            "expert_command": int(self.command),
            "creeping": int(self.creeping),
        }
        lidar = inp["lidar"][1] if self.with_lidar else None
        self.writer.write(
            self.writer.frames,
            rgb,
            inp["depth_front"][1],
            inp["seg_front"][1],
            lidar,
            m,
        )
