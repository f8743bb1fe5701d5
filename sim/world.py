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
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
from dm_control import mjcf

from sim.actor_table import ActorTable
from sim.actors import ActorsState
from sim.car import Car, CarHandle
from sim.config import SimConfig
from sim.sensors import GroundLabeler, SensorSpec, SensorSuite, mount_sensors
from sim.sensors.rayscene import RayScene
from sim.town_xml import TownXml, compile_xml, town_text
from sim.types import Control, Pose2D, VehicleState
from worlds import catalog
from worlds.errors import EpisodeFinishedError, PhysicsDivergedError, SimError
from worlds.roadmap import RoadMap

log = logging.getLogger(__name__)

EGO = "ego"
# Parse only the town's skeleton into PyMJCF (sim.town_xml); False: the whole town.
SPLIT_TOWN = True
EGO_COLOURS = ((0.15, 0.3, 0.8, 1.0), (0.8, 0.2, 0.15, 1.0), (0.15, 0.6, 0.25, 1.0))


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

    The whole town (``World`` parses only its skeleton: ``sim.town_xml``); class
    and element names are made acceptable to PyMJCF (``town_xml.town_text``).
    """
    text = town_text(xml_path)
    return mjcf.from_xml_string(text, model_dir=str(Path(xml_path).parent))


def compile_model(root: mjcf.RootElement) -> mujoco.MjModel:
    """Compile a PyMJCF model (with its assets) into an ``MjModel``."""
    return compile_xml(root.to_xml_string(), root.get_assets(), root.model)


_ROAD_MAPS: dict[tuple, RoadMap] = {}


def _road_map(xml_path: Path, town: str, world_seed: int) -> RoadMap:
    """The town's road map, read once per process per built town.

    Worlds rebuilt for another weather or scenario share it (road maps are not
    changed after loading); a rebuilt town (new XML) is read again.
    """
    key = (str(xml_path), Path(xml_path).stat().st_mtime_ns, world_seed)
    rm = _ROAD_MAPS.get(key)
    if rm is None:
        rm = _ROAD_MAPS[key] = catalog.load_roadmap(town, world_seed)
    return rm


def _static_kinematics_once(model: mujoco.MjModel) -> None:
    """Let MuJoCo skip the static geoms' kinematics in every substep.

    With ``mjENBL_SLEEP`` MuJoCo computes the poses of static geoms (the town:
    ~1,600 in Town05) once instead of in every ``mj_kinematics``, which is most
    of a substep's kinematics; every tree gets ``mjSLEEP_NEVER``, so nothing ever
    sleeps and the dynamics, contacts and renders are bit-for-bit those without
    the flag (tests/sim/test_world.py). A no-op on MuJoCo builds without sleep.
    """
    flag = getattr(getattr(mujoco, "mjtEnableBit", None), "mjENBL_SLEEP", None)
    never = getattr(getattr(mujoco, "mjtSleepPolicy", None), "mjSLEEP_NEVER", None)
    if flag is None or never is None or not hasattr(model, "tree_sleep_policy"):
        return
    model.tree_sleep_policy[:] = int(never)
    model.opt.enableflags |= int(flag)


class World:
    """A town with one or more ego cars, their sensors, and optional traffic.

    Args:
        town: town name (``worlds.towns.TOWN_NAMES``), case-insensitive.
        sensors: sensor specs mounted on every ego.
        config: control and physics rates.
        world_seed: seed of the town generator (the layout); 0 is the canonical town.
        cull_distance: cameras skip static geometry beyond this distance [m].
        n_egos: number of ego cars, named ``ego_0`` ... ``ego_{n-1}``.
        traffic: NPC vehicles, pedestrians and signals (``sim.traffic``); None for
            an empty town with no signal cycling.
        weather: a ``sim.weather.Weather`` (CARLA's presets: ``scenarios.weather``);
            None is ClearNoon without puddles (the town as built).
        mjcf_hooks: callables ``hook(root, road_map)`` run on the PyMJCF model
            before it compiles (scenario props, authored MJCF fragments, ...).

    Raises:
        WorldNotFoundError: unknown town.
        InvalidSensorConfigError: a malformed sensor spec or duplicate ids.
    """

    def __init__(
        self,
        town: str,
        sensors: Sequence[SensorSpec] = (),
        config: SimConfig | None = None,
        world_seed: int = 0,
        cull_distance: float = 120.0,
        n_egos: int = 1,
        traffic=None,
        weather=None,
        mjcf_hooks: Sequence = (),
    ) -> None:
        if n_egos < 1:
            raise SimError(f"expected n_egos >= 1: got {n_egos!r}")
        self.config = config = config if config is not None else SimConfig()
        self.specs = tuple(sensors)
        xml_path = catalog.ensure_built(town, world_seed)
        self.road_map: RoadMap = _road_map(xml_path, town, world_seed)
        self.town = self.road_map.town
        town_xml = TownXml.split(xml_path) if SPLIT_TOWN else None
        root = town_xml.root() if town_xml is not None else load_town_mjcf(xml_path)
        self.ego_names = [f"{EGO}_{i}" for i in range(n_egos)]
        for i, name in enumerate(self.ego_names):
            car = Car(name, rgba=EGO_COLOURS[i % len(EGO_COLOURS)])
            mount_sensors(car.mount, self.specs)
            car.attach(root, self._spawn_pose(i))
        self._traffic_config = traffic
        layout = None
        if traffic is not None:
            from sim.traffic import add_actors

            layout = add_actors(root, self.road_map, traffic)
        for hook in mjcf_hooks:
            hook(root, self.road_map)
        self.weather = None
        if weather is not None:
            from sim.weather import render as wx

            self.weather = weather
            wx.apply_to_mjcf(self.weather, root, self.road_map, seed=world_seed)
        # Without the town's static geoms and meshes when split (sim.town_xml).
        self.mjcf_root = root
        if town_xml is not None:
            xml, assets = town_xml.xml(root)
        else:
            xml, assets = root.to_xml_string(), root.get_assets()
        self.model = compile_xml(xml, assets, root.model)
        self.model.opt.timestep = config.physics_dt
        _static_kinematics_once(self.model)
        self.data = mujoco.MjData(self.model)
        self.weather_state = None
        if self.weather is not None:
            self.weather_state = wx.apply_to_model(self.weather, self.model)
        self.egos = [CarHandle(self.model, self.data, n) for n in self.ego_names]
        self.ego = self.egos[0]
        self.traffic = None
        if traffic is not None:
            from sim.traffic import Traffic

            self.traffic = Traffic(
                self.model, self.data, self.road_map, layout, traffic
            )
        self._ground = GroundLabeler(self.road_map.surfaces)
        self._ray_scene = None
        if any(s.type.startswith("sensor.lidar") for s in self.specs):
            self._ray_scene = RayScene(self.model, xml, assets)
        self._cull = cull_distance
        self._warn_key = None
        self._state_cache: dict[int, tuple] = {}
        self._suites: list[SensorSuite] = []
        self._seed = 0
        self._done = False
        self._tick = 0  # control steps and resets since construction
        self._actor_table: ActorTable | None = None
        self._actors: tuple[tuple, ActorsState] | None = None
        self.reset(seed=0)
        self._actor_table = ActorTable(self)
        if self.traffic is not None:  # walkers step around the static props
            snap = self.actors()
            still = snap.where(~snap.moving)
            self.traffic.set_static_obstacles(still.pos, still.yaw, still.half_extent)

    # ------------------------------------------------------------------ episode
    def _spawn_pose(self, spawn: int | Pose2D) -> Pose2D:
        if isinstance(spawn, Pose2D):
            return spawn
        points = self.road_map.spawn_points
        if not points:
            raise SimError(f"town {self.road_map.town!r} has no spawn points")
        p = points[int(spawn) % len(points)]
        return Pose2D(p.x, p.y, p.yaw, p.z)

    def reset(
        self, seed: int = 0, spawn: int | Pose2D | Sequence[int | Pose2D] = 0
    ) -> Observation:
        """Start a new episode.

        Args:
            seed: episode seed; traffic, sensor noise and everything random derive
                from it.
            spawn: a spawn-point index of the road map or a pose, for ``ego_0``
                (the other egos take the next spawn points); or one per ego.

        Returns:
            The first observation of ``ego_0`` (``observe_all`` gives every ego's).
        """
        self._seed = int(seed)
        mujoco.mj_resetData(self.model, self.data)
        if isinstance(spawn, (int, np.integer, Pose2D)):
            first = spawn
            spawns = [first] + [
                (int(first) + 7 * i) if not isinstance(first, Pose2D) else i
                for i in range(1, len(self.egos))
            ]
        else:
            spawns = list(spawn)
            if len(spawns) != len(self.egos):
                raise SimError(
                    f"expected one spawn per ego ({len(self.egos)}): got {len(spawns)}"
                )
        for ego, sp in zip(self.egos, spawns, strict=True):
            ego.set_pose(self._spawn_pose(sp))
        mujoco.mj_forward(self.model, self.data)
        rng = np.random.default_rng(self._seed)
        if self.traffic is not None:
            self.traffic.reset(rng, [e.state() for e in self.egos])
            mujoco.mj_forward(self.model, self.data)
        if self._suites:  # renderers are built once per world
            for suite in self._suites:
                suite.reset(self._seed)
        else:
            self._suites = [
                SensorSuite(
                    self.model,
                    self.data,
                    self.specs,
                    prefix=f"{ego.name}/",
                    geo=self.road_map.geo,
                    ground_labeler=self._ground,
                    exclude_body=ego.chassis_body_id,
                    seed=self._seed * 1000 + i,
                    cull_distance=self._cull,
                    ray_scene=self._ray_scene,
                    **self._weather_kwargs(),
                )
                for i, ego in enumerate(self.egos)
            ]
        self._done = False
        self._tick += 1
        if self._actor_table is not None:
            self._actor_table.reset()
        return self.observe()

    def _weather_kwargs(self) -> dict:
        st = self.weather_state
        if st is None:
            return {}
        return {"fog": st.fog, "rgb_filter": st.rgb_filter()}

    @property
    def time(self) -> float:
        """Simulated time since reset [s]."""
        return float(self.data.time)

    def step(self, control: Control) -> Observation:
        """Apply a control to ``ego_0`` for one control period; return its observation.

        Raises:
            EpisodeFinishedError: the physics diverged earlier; call ``reset``.
            PhysicsDivergedError: MuJoCo reported an unstable state this step.
        """
        self.advance([control])
        return self.observe()

    def step_physics(self, control: Control) -> None:
        """Like ``step`` but without reading sensors (for physics-only loops)."""
        self.advance([control])

    def advance(self, controls: Sequence[Control], npc_actions=None) -> None:
        """Advance one control period: egos, traffic, then the physics substeps.

        Args:
            controls: one control per ego.
            npc_actions: optional overrides for scripted actors, passed to
                ``Traffic.step`` (by actor index, see ``sim.traffic``).
        """
        if self._done:
            raise EpisodeFinishedError(
                "expected a live episode: got a step after physics diverged; "
                "to fix, call reset()"
            )
        if len(controls) != len(self.egos):
            raise SimError(
                f"expected {len(self.egos)} controls (one per ego): got {len(controls)}"
            )
        for ego, c in zip(self.egos, controls, strict=True):
            ego.apply(c)
        if self.traffic is not None:
            self.traffic.step(
                self.time,
                self.config.control_dt,
                [self._ego_state(i) for i in range(len(self.egos))],
                npc_actions,
            )
        mujoco.mj_step(self.model, self.data, nstep=self.config.substeps)
        self._tick += 1
        table = self._actor_table
        if table is not None and table.n_mocap:
            table.track()
        self._check_divergence()

    @property
    def actor_table(self) -> ActorTable:
        """The per-actor static data of this world (ids, classes, geom -> row)."""
        return self._actor_table

    def actors(self) -> ActorsState:
        """Every actor of the town now (``sim.actors``), built once per control step.

        Later calls in the same control step return the same object, unless a pose
        was set in between (an ego's ``set_pose``, an NPC's ``park``, a scenario's
        setup writing its mocap bodies): the cache key is the step counter with
        ``qpos``, ``mocap_pos`` and the traffic's pose generation (bumped by every
        ``place`` and ``park``, which move NPCs only at the next step).
        """
        d = self.data
        gen = -1 if self.traffic is None else self.traffic.vehicles.pose_generation
        key = (self._tick, gen, d.qpos.tobytes(), d.mocap_pos.tobytes())
        hit = self._actors
        if hit is not None and hit[0] == key:
            return hit[1]
        snap = self._actor_table.build(self)
        self._actors = (key, snap)
        return snap

    def _check_divergence(self) -> None:
        key = self._warn_key
        if key is None or key[0] is not self.data:  # views into this MjData
            key = self._warn_key = (
                self.data,
                self.data.warning[mujoco.mjtWarning.mjWARN_BADQACC],
                self.data.qpos,
            )
        # A NaN or inf anywhere makes the sum non-finite (one reduction).
        if key[1].number or not math.isfinite(key[2].sum()):
            self._done = True
            raise PhysicsDivergedError(
                f"expected a stable simulation: got bad accelerations at t="
                f"{self.data.time:.2f} s in {self.town}; to fix, reset the episode"
            )

    def observe(self, index: int = 0) -> Observation:
        """Read one ego's state, contacts and sensors (each sensor at its rate)."""
        ego = self.egos[index]
        suite = self._suites[index] if self._suites else None
        return Observation(
            time=self.time,
            ego=self._ego_state(index),
            sensors=suite.read(self.time) if suite is not None else {},
            contacts=ego.contacts(),
        )

    def ego_state(self, index: int = 0) -> VehicleState:
        """``egos[index].state()``, read once per physics state.

        ``observe``, ``advance`` and agents reading the ego between two steps
        share one read while time, qpos, qvel and qacc are unchanged. Treat the
        returned arrays as read-only.
        """
        return self._ego_state(index)

    def _ego_state(self, index: int):
        """``egos[index].state()``, reused while the physics state is unchanged.

        ``observe`` and the next ``advance`` read it at the same state.
        """
        d = self.data
        key = (d.time, d.qpos.tobytes(), d.qvel.tobytes(), d.qacc.tobytes())
        hit = self._state_cache.get(index)
        if hit is not None and hit[0] == key:
            return hit[1]
        st = self.egos[index].state()
        self._state_cache[index] = (key, st)
        return st

    def observe_all(self) -> list[Observation]:
        """Observations of every ego, in ``ego_names`` order."""
        return [self.observe(i) for i in range(len(self.egos))]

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
        for suite in self._suites:
            suite.close()
        self._suites = []

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
