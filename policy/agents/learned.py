"""Learned agents for the leaderboard: a checkpoint of any ``policy.models`` model.

``leaderboard run --agent x13 --agent-config runs/x13/best_model.pth`` loads the
checkpoint (``policy.train.checkpoint``), asks for the sensors the model reads and
drives the route as the paper's agents do:

* the target point comes from a ``RoutePlanner(4.0, 50.0)`` over the leaderboard's
  downsampled GNSS plan, in the ego frame (x right, y forward) of the GNSS
  position and the IMU compass;
* cameras: the front RGB (and, for x13, the depth camera: the ``rgbd`` track),
  400 x 300, fov 100, at (1.3, 0, 2.3) m; centre 256 x 256 crop, resized to the
  model's ``image_size``; LiDAR (LF, GF, TF): the collection rig's LiDAR as TF21's
  2-bin histogram;
* controls: what the model's ``ModelSpec`` (``policy.models.MODELS``) says it
  outputs. "mlp" + "waypoints" (x13 / s13): the PID controller on the predicted
  waypoints fused with the MLP agent under a control policy (``one_of`` by
  default, the paper's Algorithm 2; ``both_must``, ``pid_only``, ``mlp_only`` for
  the ablation), with weights from the checkpoint's MGN loss weights;
  "waypoints" (AIM / LF / GF / TF): the PID agent of ``ModelSpec.control``
  (TF21's, with its brake rule); "controls" (CILRS): the network's controls.

Every registered model has an agent class, ``agent_class(name)`` (``X13Agent``,
``TFAgent``, ... for the built-in ones: ``f"{name.upper()}Agent"``), that accepts
only checkpoints of that model.

``--agent-config`` is a checkpoint path, or a JSON file::

    {"checkpoint": "runs/x13/best_model.pth", "control_policy": "one_of",
     "model_every": 1, "threads": 1}

``model_every`` runs the network every n-th tick (TF21's agents use 2) and keeps
the last outputs in between; the PID runs every tick. The cameras then refresh
only on those ticks (``sensor_tick = 0.05 x model_every`` s: ticks 0, n, 2n, ...,
the ones the network reads), so nothing is rendered that the model never sees.
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from leaderboard.agents import AutonomousAgent, Track
from policy.models import MODELS, model_spec
from sim.sensors import specs as S
from sim.types import Control
from worlds.errors import MjtownError

# The paper's front camera (CARLA sensor dicts); the LiDAR is the collection rig's.
CAMERA = {"x": 1.3, "y": 0.0, "z": 2.3, "width": 400, "height": 300, "fov": 100}
NAV = [
    {"type": S.GNSS, "id": "gps", "x": 0.0, "y": 0.0, "z": 0.0},
    {"type": S.IMU, "id": "imu", "x": 0.0, "y": 0.0, "z": 0.0},
    {"type": S.SPEEDOMETER, "id": "speed", "reading_frequency": 20},
]
# Which track a model's inputs need.
_TRACK_OF_INPUT = {"depth": Track.RGBD}


class AgentConfigError(MjtownError, ValueError):
    """A bad ``--agent-config`` for a learned agent."""


def read_agent_config(config_path: str) -> dict[str, Any]:
    """Parse ``--agent-config``: a checkpoint path or a JSON file naming one.

    Raises:
        AgentConfigError: no path, an unreadable JSON file, or a missing checkpoint.
    """
    if not config_path:
        raise AgentConfigError(
            "learned agent: expected --agent-config CHECKPOINT (or a JSON file with "
            '"checkpoint"): got nothing; to fix, train one with `policy train`'
        )
    path = Path(config_path)
    cfg: dict[str, Any] = {"checkpoint": str(path)}
    if path.suffix == ".json":
        try:
            cfg = json.loads(path.read_text())
        except (OSError, ValueError) as exc:
            raise AgentConfigError(
                f'{path}: expected a JSON object with "checkpoint": {exc}; to fix, '
                "correct the file"
            ) from exc
        if not isinstance(cfg, dict) or "checkpoint" not in cfg:
            raise AgentConfigError(
                f'{path}: field "checkpoint": missing; to fix, name the .pth file'
            )
        ck = Path(cfg["checkpoint"])
        if not ck.is_absolute():
            cfg["checkpoint"] = str((path.parent / ck).resolve())
    if not Path(cfg["checkpoint"]).is_file():
        raise AgentConfigError(
            f"{cfg['checkpoint']}: expected a checkpoint file: it does not exist; to "
            "fix, pass the path `policy train` wrote (best_model.pth)"
        )
    return cfg


class LearnedAgent(AutonomousAgent):
    """Drive with a trained ``policy.models`` model (see the module docstring).

    Attributes:
        model_name: the model this agent class accepts ("" = any).
        model: the loaded model (eval mode).
        meta: the checkpoint's metadata (epoch, loss weights, ...).
    """

    model_name: str = ""
    track = Track.SENSORS

    @classmethod
    def check_config(cls, config_path: str) -> None:
        """Refuse, before any route, a config every route would fail on (no model)."""
        read_agent_config(config_path)

    def setup(self, config_path: str) -> None:
        """Load the checkpoint and build the controller. See base class."""
        import torch

        from policy.train.checkpoint import load_checkpoint

        cfg = read_agent_config(config_path)
        self.settings = cfg
        torch.set_num_threads(int(cfg.get("threads", 1)))
        self.model, self.meta = load_checkpoint(cfg["checkpoint"])
        self.model.eval()
        name = self.model.name
        if self.model_name and name != self.model_name:
            raise AgentConfigError(
                f"{cfg['checkpoint']}: expected a {self.model_name} checkpoint: got "
                f"{name}; to fix, use --agent {name}"
            )
        self.inputs = tuple(getattr(self.model, "INPUTS", ("rgb",)))
        self.track = Track.RGBD if "depth" in self.inputs else Track.SENSORS
        self.image_size = int(getattr(self.model.config, "image_size", 256))
        self.model_every = max(1, int(cfg.get("model_every", 1)))
        self.policy_name = str(cfg.get("control_policy", "one_of"))
        self._make_controller()
        self.step = -1
        self.last_out: dict | None = None
        self.planner = None
        self.command = 4  # RoadOption.LANEFOLLOW until the planner says otherwise
        self.debug: dict = {}

    def _make_controller(self) -> None:
        from policy.control import controller_for, controller_weights, fuse

        # CILRS outputs its controls: no waypoints, no PID.
        cilrs = "controls" in self._output_kinds()
        self.pid = None if cilrs else controller_for(self.model.name)
        self.fuse = fuse
        lw = self.meta.get("loss_weights")
        tasks = tuple(getattr(self.model, "TASKS", ()))
        self.cw = None
        if "mlp" in self._output_kinds():
            if lw is not None and all(t in tasks for t in ("wp", "str", "thr", "brk")):
                w = [float(lw[tasks.index(t)]) for t in ("wp", "str", "thr", "brk")]
            else:
                w = [1.0, 1.0, 1.0, 1.0]
            self.cw = controller_weights(w)

    def _output_kinds(self) -> tuple[str, ...]:
        return model_spec(self.model.name).outputs

    # ----------------------------------------------------------------- sensors
    def sensors(self) -> list[dict]:
        """Front cameras (and LiDAR) the model reads, plus GNSS, IMU, speed."""
        from policy.collect.collector import collector_sensors

        cam = dict(CAMERA)
        if self.model_every > 1:  # render only on the ticks the network runs
            cam["sensor_tick"] = 0.05 * self.model_every
        out: list = [{"type": S.CAMERA_RGB, "id": "rgb", **cam}]
        if "depth" in self.inputs:
            out.append({"type": S.CAMERA_DEPTH, "id": "depth", **cam})
        if "lidar" in self.inputs:  # the collection rig's LiDAR, a sweep per 0.1 s
            rig = {s.id: s for s in collector_sensors(lidar=True)}
            out.append(dataclasses.replace(rig["lidar"], rate_hz=10.0))
        return out + [dict(d) for d in NAV]

    def set_global_plan(self, global_plan_gps, global_plan_world_coord) -> None:
        """Keep the downsampled plan and start the target-point planner."""
        from policy.data.geometry import RoutePlanner

        super().set_global_plan(global_plan_gps, global_plan_world_coord)
        self.planner = RoutePlanner(4.0, 50.0)
        self.planner.set_route(self._global_plan, gps=True)

    # -------------------------------------------------------------------- step
    def _batch(self, input_data: dict, speed: float, target: np.ndarray) -> dict:
        import torch

        from policy.data.dataset import command_index
        from policy.data.lidar_bev import lidar_to_histogram
        from policy.data.preprocess import prepare_camera

        rgb = input_data["rgb"][1][..., :3]
        depth = input_data["depth"][1] if "depth" in self.inputs else None
        rgb_c, dep_c, _ = prepare_camera(rgb, depth, None, size=self.image_size)
        batch = {
            "rgb": torch.from_numpy(
                np.ascontiguousarray(rgb_c.transpose(2, 0, 1), dtype=np.float32)
            )[None],
            "speed": torch.tensor([[speed]], dtype=torch.float32),
            "target_point": torch.from_numpy(np.asarray(target, np.float32))[None],
            "command": torch.tensor([command_index(self.command)], dtype=torch.long),
        }
        if dep_c is not None:
            batch["depth"] = torch.from_numpy(
                np.ascontiguousarray(dep_c, dtype=np.float32)
            )[None, None]
        if "lidar" in self.inputs:
            bev = lidar_to_histogram(np.asarray(input_data["lidar"][1]))
            batch["lidar"] = torch.from_numpy(np.ascontiguousarray(bev, np.float32))[
                None
            ]
        return batch

    def run_step(self, input_data, timestamp) -> Control:
        """One tick: localise, (re)run the network, control. See base class."""
        import torch

        from policy.data.geometry import compass_to_theta, gnss_to_xy, to_ego

        self.step += 1
        gps = np.asarray(input_data["gps"][1], dtype=np.float64)
        compass = float(np.asarray(input_data["imu"][1])[-1])
        speed = float(input_data["speed"][1]["speed"])  # CARLA's {"speed": v}
        if not math.isfinite(compass):
            compass = 0.0
        pos = gnss_to_xy(gps[None, :2])[0]
        theta = compass_to_theta(compass)
        far, self.command = self.planner.run_step(pos)
        target = to_ego(np.asarray(far, dtype=np.float64)[None, :2], pos, theta)[0]
        if self.last_out is None or self.step % self.model_every == 0:
            from policy.agents.lockstep import current_lane

            batch = self._batch(input_data, speed, target)
            lane = current_lane()  # lockstep: the network runs on the lanes' batch
            with torch.inference_mode():
                if lane is None:
                    out = self.model(batch)
                else:
                    out = lane.infer(self.model, batch, self.settings["checkpoint"])
            self.last_out = {
                k: v[0].numpy() for k, v in out.items() if isinstance(v, torch.Tensor)
            }
        return self._control(self.last_out, speed, target)

    def _control(self, out: dict, speed: float, target: np.ndarray) -> Control:
        if "controls" in out:  # CILRS
            steer, throttle, brake = (float(v) for v in out["controls"][:3])
            brake = brake if brake >= 0.05 else 0.0
            if throttle > brake:
                brake = 0.0
            return Control(steer=steer, throttle=throttle, brake=brake)
        steer, throttle, brake, meta = self.pid.control(out["waypoints"], speed)
        self.debug = {
            "pid": (steer, throttle, brake),
            "target": target.tolist(),
            **meta,
        }
        if self.cw is not None:  # x13 / s13: fuse with the MLP agent
            ms, mt, mb = (float(v) for v in out["mlp"][:3])
            mlp = (
                float(np.clip(ms, -1.0, 1.0)),
                float(np.clip(mt, 0.0, 0.75)),
                float(round(np.clip(mb, 0.0, 1.0))),
            )
            steer, throttle, brake = self.fuse(
                self.policy_name, (steer, throttle, brake), mlp, *self.cw
            )
            self.debug["mlp"] = mlp
        return Control(steer=float(steer), throttle=float(throttle), brake=float(brake))


_AGENTS: dict[str, type[LearnedAgent]] = {}


def agent_class(model: str) -> type[LearnedAgent]:
    """The learned agent class of a registered model (made once, then cached).

    ``--agent NAME --agent-config CKPT``: a ``LearnedAgent`` that refuses
    checkpoints of other models.

    Raises:
        ValueError: ``model`` is not in ``policy.models.MODELS``.
    """
    spec = model_spec(model)
    cls = _AGENTS.get(model)
    if cls is None:
        cls = type(f"{model.upper()}Agent", (LearnedAgent,), {"model_name": model})
        cls.__doc__ = (
            f"The {spec.title} agent: ``--agent {model} --agent-config CKPT``."
        )
        cls.__module__ = __name__
        _AGENTS[model] = cls
    return cls


# X13Agent, S13Agent, CILRSAgent, AIMAgent, LFAgent, GFAgent, TFAgent, ...: one per
# model of the table, importable as ``policy.agents.learned:<NAME>Agent``.
for _name in MODELS:
    globals()[agent_class(_name).__name__] = agent_class(_name)
del _name
