"""The World API: a town, an ego car with its sensors, stepped at the control rate.

Description:
    ``World`` loads a generated town (building it on first use), attaches the ego
    ``Car`` with the sensors of a suite, compiles once, and steps MuJoCo with an
    integer number of physics substeps per control step (20 Hz by default).

Example::

    from sim.world import World
    from sim.sensors import SensorSpec
    from sim.types import Control

    world = World("Town05", sensors=[SensorSpec(type="sensor.camera.rgb", id="rgb")])
    obs = world.reset(seed=0, spawn=3)
    for _ in range(100):
        obs = world.step(Control(throttle=0.5))
    world.close()
"""

from __future__ import annotations

import logging
import re
from collections.abc import Sequence
from pathlib import Path
from dataclasses import dataclass

import mujoco
import numpy as np
from dm_control import mjcf

from sim.car import Car, CarHandle
from sim.config import SimConfig
from sim.errors import EpisodeFinishedError, PhysicsDivergedError, SimError
from sim.sensors import GroundLabeler, SensorSpec, SensorSuite, mount_sensors
from sim.types import Control, Pose2D, VehicleState
from worlds import catalog
from worlds.roadmap import RoadMap

log = logging.getLogger(__name__)

EGO = "ego"


@dataclass(frozen=True)
class Observation:
    """What the world reports after a step.

    Attributes:
        time: simulated time since reset [s].
        ego: kinematic state of the ego car.
        sensors: latest reading of every sensor, by sensor id (dtypes and shapes as
            documented in ``sim.sensors``).
        contacts: ``(K, 2)`` int, (other geom id, its semantic class) for every
            contact of the ego at this step, except wheels on drivable surfaces.
    """

    time: float
    ego: VehicleState
    sensors: dict[str, np.ndarray]
    contacts: np.ndarray


def load_town_mjcf(xml_path: Path) -> mjcf.RootElement:
    """Parse a built town XML into PyMJCF, ready for attaching cars.

    PyMJCF writes its root default class as "/" and unnamed elements as
    "//unnamed_geom_N", which its own parser refuses; both are renamed here.
    """
    text = Path(xml_path).read_text(encoding="utf-8")
    text = text.replace('class="/"', 'class="town"')
    text = re.sub(r' name="//unnamed_[a-z]+_\d+"', "", text)
    return mjcf.from_xml_string(text, model_dir=str(Path(xml_path).parent))


def compile_model(root: mjcf.RootElement) -> mujoco.MjModel:
    """Compile a PyMJCF model (with its assets) into an ``MjModel``."""
    try:
        return mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    except ValueError as exc:
        raise SimError(f"MJCF of {root.model!r} failed to compile: {exc}") from exc


class World:
    """A town with one ego car and its sensor suite.

    Args:
        town: town name (``worlds.towns.TOWN_NAMES``), case-insensitive.
        sensors: sensor specs mounted on the ego.
        config: control and physics rates.
        world_seed: seed of the town generator (the layout); 0 is the canonical town.
        cull_distance: cameras skip static geometry beyond this distance [m].

    Raises:
        WorldNotFoundError: unknown town.
        InvalidSensorConfigError: a malformed sensor spec or duplicate ids.
    """

    def __init__(
        self,
        town: str,
        sensors: Sequence[SensorSpec] = (),
        config: SimConfig = SimConfig(),
        world_seed: int = 0,
        cull_distance: float = 120.0,
    ) -> None:
        self.config = config
        self.specs = tuple(sensors)
        xml_path = catalog.ensure_built(town, world_seed)
        self.road_map: RoadMap = catalog.load_roadmap(town, world_seed)
        self.town = self.road_map.town
        root = load_town_mjcf(xml_path)
        self.car = Car(EGO)
        mount_sensors(self.car.mount, self.specs)
        self.car.attach(root, self._spawn_pose(0))
        self.mjcf_root = root
        self.model = compile_model(root)
        self.model.opt.timestep = config.physics_dt
        self.data = mujoco.MjData(self.model)
        self.ego = CarHandle(self.model, self.data, EGO)
        self._ground = GroundLabeler(self.road_map.surfaces)
        self._cull = cull_distance
        self._suite: SensorSuite | None = None
        self._seed = 0
        self._done = False
        self.reset(seed=0)

    # ------------------------------------------------------------------ episode
    def _spawn_pose(self, spawn: int | Pose2D) -> Pose2D:
        if isinstance(spawn, Pose2D):
            return spawn
        points = self.road_map.spawn_points
        if not points:
            raise SimError(f"town {self.road_map.town!r} has no spawn points")
        p = points[int(spawn) % len(points)]
        return Pose2D(p.x, p.y, p.yaw, p.z)

    def reset(self, seed: int = 0, spawn: int | Pose2D = 0) -> Observation:
        """Start a new episode.

        Args:
            seed: episode seed; sensor noise and everything random derive from it.
            spawn: a spawn-point index of the road map, or a pose.

        Returns:
            The first observation.
        """
        self._seed = int(seed)
        mujoco.mj_resetData(self.model, self.data)
        self.ego.set_pose(self._spawn_pose(spawn))
        mujoco.mj_forward(self.model, self.data)
        if self._suite is not None:  # renderers are built once per world
            self._suite.reset(self._seed)
        else:
            self._suite = SensorSuite(
                self.model,
                self.data,
                self.specs,
                prefix=f"{EGO}/",
                geo=self.road_map.geo,
                ground_labeler=self._ground,
                exclude_body=self.ego.chassis_body_id,
                seed=self._seed,
                cull_distance=self._cull,
            )
        self._done = False
        return self.observe()

    @property
    def time(self) -> float:
        """Simulated time since reset [s]."""
        return float(self.data.time)

    def step(self, control: Control) -> Observation:
        """Apply a control for one control period and return the new observation.

        Raises:
            EpisodeFinishedError: the physics diverged earlier; call ``reset``.
            PhysicsDivergedError: MuJoCo reported an unstable state this step.
        """
        if self._done:
            raise EpisodeFinishedError(
                "expected a live episode: got a step after physics diverged; "
                "to fix, call reset()"
            )
        self.ego.apply(control)
        mujoco.mj_step(self.model, self.data, nstep=self.config.substeps)
        self._check_divergence()
        return self.observe()

    def step_physics(self, control: Control) -> None:
        """Like ``step`` but without reading sensors (for physics-only loops)."""
        self.ego.apply(control)
        mujoco.mj_step(self.model, self.data, nstep=self.config.substeps)
        self._check_divergence()

    def _check_divergence(self) -> None:
        bad = self.data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number
        if bad or not np.isfinite(self.data.qpos).all():
            self._done = True
            raise PhysicsDivergedError(
                f"expected a stable simulation: got bad accelerations at t="
                f"{self.data.time:.2f} s in {self.town}; to fix, reset the episode"
            )

    def observe(self) -> Observation:
        """Read the ego state, contacts and every sensor (at their rates)."""
        readings = self._suite.read(self.time) if self._suite is not None else {}
        return Observation(
            time=self.time,
            ego=self.ego.state(),
            sensors=readings,
            contacts=self.ego.contacts(),
        )

    def warnings(self) -> dict[str, int]:
        """MuJoCo warning counters that are non-zero, by name."""
        out = {}
        for name, w in mujoco.mjtWarning.__members__.items():
            if name == "mjNWARNING":
                continue
            n = int(self.data.warning[int(w)].number)
            if n:
                out[name] = n
        return out

    def close(self) -> None:
        """Release renderers and GL contexts."""
        if self._suite is not None:
            self._suite.close()
            self._suite = None

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
