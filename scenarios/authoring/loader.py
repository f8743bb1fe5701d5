"""Scenarios authored as one MJCF file: props, a placement and scripted actors.

A scenario file is a ``<mujoco>`` fragment whose geoms name a semantic class
(``class="cone"``, ``childclass="vehicle"`` on a body, or ``user="19"``; see
``scenarios.authoring.classes``) and whose ``<custom><text name="mjtown"
data='{...}'/>`` holds JSON metadata: name, description, town, placement and
actors. The format is documented in ``scenarios/README.md``.

Example::

    from scenarios.authoring.loader import load_scenario
    from sim.world import World

    scn = load_scenario("scenarios/examples/broken_truck.xml")
    world = World("Town05", mjcf_hooks=[scn.mjcf_hook])
    obs = world.reset(seed=0)
    scn.setup(world)
    while ...:
        scn.step(world, world.time, obs.ego)   # moves triggered actors
        obs = world.step(control)

Static props are attached at the placement frame as visuals (group 1) plus
collision twins (group 3, ``OBSTACLE_BIT``) carrying their class; actors are mocap
bodies (group 0) that ``step`` moves along their paths once their trigger fires.
Every agent sees them through ``World.actors()`` (``sim.actors``): NPC vehicles stop
behind or pass the props, pedestrians step around them, the expert brakes for
props and actors alike. ``blocked_lanes`` says which lane stretches the props
block.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable
from pathlib import Path

import mujoco
import numpy as np

from scenarios.authoring.build import attach, yaw_quat
from scenarios.authoring.check import check_file
from scenarios.authoring.meta import ActorSpec, MetaReader, Placement
from scenarios.authoring.parsed import Parsed
from scenarios.authoring.place import PlacementError, resolve
from scenarios.problems import Problem, ScenarioFileError, UnreadableFileError


def _placement_override(p: Placement | dict | None, name: str) -> Placement | None:
    if p is None or isinstance(p, Placement):
        return p
    import json

    reader = MetaReader(name, json.dumps(p), 0)
    reader.offsets = {}
    out = reader.placement(p)
    if out is None:
        raise ScenarioFileError(reader.problems)
    return out


class AuthoredScenario:
    """A loaded scenario: its MJCF hook and the run-time script of its actors.

    Use ``load_scenario`` to make one.

    Attributes:
        parsed: the checked file.
        name, description, town: from the metadata.
        placement: where it lands (the file's, or the override).
        actors: the scripted bodies, in file order.
        pose: ``(x, y, z, yaw)`` [m, rad] of the placement frame in the last
            world it was hooked into or set up in (None before); ``z`` is the road
            surface, so authored z = 0 stands on the road.
        lane: lane id the frame origin lies on (-1 for a pose placement).
    """

    def __init__(self, parsed: Parsed, placement: Placement | None = None) -> None:
        self.parsed = parsed
        meta = parsed.meta
        self.name, self.description, self.town = meta.name, meta.description, meta.town
        self.placement = placement or meta.placement
        self._check_town = placement is None and bool(meta.town)
        self.actors: tuple[ActorSpec, ...] = meta.actors
        self.pose: tuple[float, float, float, float] | None = None
        self.lane = -1
        n = len(self.actors)
        self._speed = np.array([a.speed for a in self.actors], dtype=np.float64)
        self._t0 = np.full(n, np.nan)  # trigger time per actor [s]
        self._last_t = -math.inf
        self._world = None
        self._mocap = np.zeros(n, dtype=np.int64)
        self._paths: list[np.ndarray] = []
        self._cum: list[np.ndarray] = []
        self._trig_xy = np.zeros((n, 2))

    # ------------------------------------------------------------------ MJCF
    def _resolve(self, road_map) -> None:
        file = str(self.parsed.path)
        if self._check_town and road_map.town != self.town:
            raise ScenarioFileError(
                [
                    Problem(
                        file,
                        self.placement.line,
                        "metadata town",
                        f"the placement is written for {self.town}: the world is "
                        f"{road_map.town}",
                        f'load it in World("{self.town}") or pass placement= to '
                        "load_scenario",
                    )
                ]
            )
        try:
            self.pose, self.lane = resolve(
                self.placement, road_map, file, self.parsed.path.parent
            )
        except PlacementError as exc:
            raise ScenarioFileError([exc.problem]) from exc
        x, y, z, yaw = self.pose
        c, s = math.cos(yaw), math.sin(yaw)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        self._paths = [a.path @ rot.T + (x, y, z) for a in self.actors]
        self._cum = [
            np.concatenate(
                [[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))]
            )
            for p in self._paths
        ]
        tp = np.array([a.trigger.point for a in self.actors]).reshape(-1, 2)
        self._trig_xy = tp @ rot[:2, :2].T + (x, y)

    def _hook(self, root, road_map) -> None:
        self._resolve(road_map)
        paths = {a.body: p for a, p in zip(self.actors, self._paths, strict=True)}
        built = attach(root, self.parsed, self.pose, paths)
        if built.problems:
            raise ScenarioFileError(built.problems)

    @property
    def mjcf_hook(self):
        """``hook(root, road_map)`` for ``World(mjcf_hooks=[...])``."""
        return self._hook

    def body_name(self, actor: str) -> str:
        """MJCF name of an actor's mocap body."""
        return f"{self.name}_{actor}"

    # ------------------------------------------------------------------ run time
    def setup(self, world) -> None:
        """Bind to a compiled world and put every actor at its start.

        Call after ``World(...)`` (or after ``world.reset``); ``step`` calls it on
        the first use with a new world.

        Raises:
            ScenarioFileError: the world was built without this scenario's hook.
        """
        self._resolve(world.road_map)
        ids = []
        for i, a in enumerate(self.actors):
            bid = mujoco.mj_name2id(
                world.model, mujoco.mjtObj.mjOBJ_BODY, self.body_name(a.body)
            )
            mid = int(world.model.body_mocapid[bid]) if bid >= 0 else -1
            if mid < 0:
                raise ScenarioFileError(
                    [
                        Problem(
                            str(self.parsed.path),
                            a.line,
                            f"metadata actors[{i}].body",
                            f"the world has no mocap body {self.body_name(a.body)!r}",
                            "build the world with mjcf_hooks=[scenario.mjcf_hook]",
                        )
                    ]
                )
            ids.append(mid)
        self._mocap = np.array(ids, dtype=np.int64)
        self._world = world
        self.reset()

    def reset(self) -> None:
        """Untrigger every actor and put it back at the start of its path."""
        self._t0[:] = np.nan
        self._last_t = -math.inf
        if self._world is not None:
            for i in range(len(self.actors)):
                self._write(i, 0.0)

    @property
    def triggered(self) -> dict[str, bool]:
        """Per actor body name: has its trigger fired this episode."""
        return {
            a.body: bool(np.isfinite(t))
            for a, t in zip(self.actors, self._t0, strict=True)
        }

    @property
    def trigger_times(self) -> dict[str, float]:
        """Per actor body name: simulated time its trigger fired [s] (nan if not)."""
        return {a.body: float(t) for a, t in zip(self.actors, self._t0, strict=True)}

    def step(self, world, t: float, ego_state) -> None:
        """Fire triggers and move the triggered actors to where they are at ``t``.

        Call once per control step, before ``world.step``. A time earlier than the
        last call starts a new episode (triggers are cleared).

        Args:
            world: the ``World`` built with ``mjcf_hook``.
            t: simulated time [s], e.g. ``world.time``.
            ego_state: the ego's ``VehicleState`` (or a list of them, any ego
                triggers), or ``(N, 2+)`` ego positions [m].
        """
        if world is not self._world:
            self.setup(world)
        if t < self._last_t - 1e-9:
            self.reset()
        self._last_t = t
        if not len(self.actors):
            return
        waiting = ~np.isfinite(self._t0)
        if waiting.any():
            fire = self._fires(t, _ego_xy(ego_state)) & waiting
            self._t0[fire] = t
        for i in np.nonzero(np.isfinite(self._t0))[0]:
            self._write(int(i), self._speed[i] * (t - self._t0[i]))

    def _fires(self, t: float, egos: np.ndarray) -> np.ndarray:
        out = np.zeros(len(self.actors), dtype=bool)
        for i, a in enumerate(self.actors):
            if a.trigger.kind == "time":
                out[i] = t >= a.trigger.time - 1e-9
            elif len(egos):
                d2 = ((egos - self._trig_xy[i]) ** 2).sum(1)
                out[i] = bool((d2 <= a.trigger.distance**2).any())
        return out

    def _write(self, i: int, dist: float) -> None:
        path, cum = self._paths[i], self._cum[i]
        d = float(np.clip(dist, 0.0, cum[-1]))
        k = int(np.clip(np.searchsorted(cum, d, side="right") - 1, 0, len(path) - 2))
        seg = path[k + 1] - path[k]
        u = (d - cum[k]) / max(cum[k + 1] - cum[k], 1e-12)
        data = self._world.data
        data.mocap_pos[self._mocap[i]] = path[k] + u * seg
        data.mocap_quat[self._mocap[i]] = yaw_quat(math.atan2(seg[1], seg[0]))

    def actor_positions(self, world) -> np.ndarray:
        """``(A, 3)`` current mocap positions of the actors [m], in file order."""
        if world is not self._world:
            self.setup(world)
        return world.data.mocap_pos[self._mocap].copy()

    def expected_position(self, actor: str, t: float) -> np.ndarray:
        """``(3,)`` where the script puts ``actor`` at time ``t`` [m]."""
        i = [a.body for a in self.actors].index(actor)
        t0 = self._t0[i]
        d = 0.0 if not np.isfinite(t0) else self._speed[i] * (t - t0)
        path, cum = self._paths[i], self._cum[i]
        d = float(np.clip(d, 0.0, cum[-1]))
        return np.array([np.interp(d, cum, path[:, k]) for k in range(3)])

    # ------------------------------------------------------------------ traffic
    def blocked_lanes(self, world) -> dict[int, tuple[float, float]]:
        """Lane stretches the static props block.

        A lane is blocked where a static collision geom's footprint (its world
        axis-aligned box in xy) reaches inside the lane's width.

        Returns:
            ``{lane_id: (s_start, s_end)}`` [m] along each blocked lane.
        """
        m, d = world.model, world.data
        prefix = f"{self.name}/"
        out: dict[int, list[float]] = {}
        rm = world.road_map
        for g in range(m.ngeom):
            nm = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
            if not (nm.startswith(prefix) and nm.endswith("_col")):
                continue
            rot = d.geom_xmat[g].reshape(3, 3)
            centre = d.geom_xpos[g] + rot @ m.geom_aabb[g, :3]
            half = np.abs(rot) @ m.geom_aabb[g, 3:]  # world axis-aligned box
            corners = centre[:2] + half[:2] * _SIGNS  # (4, 2)
            bottom = centre[2] - half[2]
            for lid in rm.nearest_lanes(centre[:2], k=8):
                lane = rm.lanes[lid]
                s, r = lane.local_coordinates(corners)
                sc, _ = lane.local_coordinates(centre[:2])
                z = float(lane.position_at(sc)[2])
                if not (bottom - 0.5 < z < bottom + half[2] * 2 + 0.5):
                    continue  # a lane above or below the prop
                if r.max() < -0.5 * lane.width or r.min() > 0.5 * lane.width:
                    continue
                if s.max() <= 0.0 or s.min() >= lane.length:
                    continue
                lo, hi = out.get(lid, [math.inf, -math.inf])
                out[lid] = [min(lo, float(s.min())), max(hi, float(s.max()))]
        return {k: (float(v[0]), float(v[1])) for k, v in sorted(out.items())}


_SIGNS = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])


def _ego_xy(ego_state) -> np.ndarray:
    if ego_state is None:
        return np.zeros((0, 2))
    if hasattr(ego_state, "position"):
        return np.asarray(ego_state.position, dtype=np.float64)[None, :2]
    if isinstance(ego_state, np.ndarray):
        return np.asarray(ego_state, dtype=np.float64).reshape(-1, ego_state.shape[-1])[
            :, :2
        ]
    items: Iterable = ego_state
    return np.array(
        [np.asarray(e.position, dtype=np.float64)[:2] for e in items]
    ).reshape(-1, 2)


def load_scenario(
    path: str | os.PathLike, placement: Placement | dict | None = None
) -> AuthoredScenario:
    """Read and check an MJCF scenario file.

    Args:
        path: the ``.xml`` file.
        placement: optional placement overriding the file's (a ``Placement`` or the
            JSON form as a dict, e.g. ``{"lane": 3, "s": 20}``); the file's town
            is then not enforced.

    Returns:
        The scenario, ready for ``World(..., mjcf_hooks=[scn.mjcf_hook])``.

    Raises:
        ScenarioFileError: any problem; the message names file, line, field and
            fix, and ``.problems`` lists every problem.
    """
    try:
        parsed, problems = check_file(path)
    except UnreadableFileError as exc:
        text = str(exc)
        head, _, fix = text.partition("; to fix, ")
        raise ScenarioFileError(
            [Problem(str(path), 0, "file", head.split(": file: ", 1)[-1], fix)]
        ) from exc
    if problems:
        raise ScenarioFileError(problems)
    return AuthoredScenario(parsed, _placement_override(placement, str(Path(path))))
