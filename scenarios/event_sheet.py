"""Contact sheet of the events: one front-camera frame of each, as it plays out.

Usage::

    python -m scenarios.event_sheet --out out/events     # writes out/events/events.png

Each registered event is staged (``demo``) on a short route: by default in the Tiny
town from the east road straight through the signalised junction; events that need
other geometry have their own ``STAGES`` entry (a left or right turn, a junction
without lights, a two-way lane of 138 m, a Town05 avenue with two lanes each way).
The trigger lies on the route's first lane (12 m into it for the straight-road
events, 18 m before its end for the junction events), and the frame is taken at
the event's ``showcase_time`` (e.g. half a second after the crossing NPC entered
the junction). ``demo`` and ``RouteFollower`` also serve the tests.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from scenarios import scenario_gen
from scenarios.events import ScenarioEvents, registry
from scenarios.routes.planner import DenseRoute, planner_for
from sim.types import Control, Pose2D, VehicleState

TOWN = "Tiny"
# East road (lane 1, heading west) straight through junction 0 onto lane 9.
ROUTE_KEYPOINTS = ((40.0, 2.5, 0.0), (-86.75, -20.0, 0.0))
ROUTE_YAWS = (180.0, -90.0)  # [deg] at the keypoints
STRAIGHT_TRIGGER = 12.0  # [m] along the route's first lane
JUNCTION_TRIGGER = scenario_gen.JUNCTION_TRIGGER


@dataclass(frozen=True)
class Stage:
    """Where an event is staged: a town and a route whose first lane has its trigger.

    Attributes:
        town: town name.
        keypoints: route keypoints ``((x, y, z), ...)`` [m].
        yaws: headings at the keypoints [deg].
        lane: the lane of the trigger (-1: the route's first lane).
    """

    town: str = TOWN
    keypoints: tuple = ROUTE_KEYPOINTS
    yaws: tuple = ROUTE_YAWS
    lane: int = -1


# Events the default route (straight through a signalised junction) cannot show.
STAGES: dict[str, Stage] = {
    # East road, left at junction 0 onto the south road.
    "Scenario8": Stage(
        keypoints=((40.0, 2.5, 0.0), (-30.0, -30.0, 0.0)), yaws=(180, -45)
    ),
    # East road, right at junction 0 onto the north loop.
    "Scenario9": Stage(
        keypoints=((40.0, 2.5, 0.0), (-44.5, 25.0, 0.0)), yaws=(180, 90)
    ),
    # North loop into junction 1 (stop signs, no lights), straight on south.
    "Scenario10": Stage(
        keypoints=((20.0, 33.3, 0.0), (56.0, -20.0, 0.0)), yaws=(0, -90)
    ),
    # Up the south loop, straight through junction 1 onto the north loop's 138 m
    # lane (1 + 1 lanes, the trigger), then right at junction 0.
    "Scenario6": Stage(
        keypoints=((56.75, -30.0, 0.0), (56.5, 25.8, 0.0), (-70.0, 1.8, 0.0)),
        yaws=(90, 102, 180),
        lane=2,
    ),
    # A Town05 avenue (2 + 2 lanes), left lane, northbound.
    "Scenario5": Stage(
        town="Town05",
        keypoints=((-44.6, -241.0, 0.0), (-45.2, -80.0, 0.0)),
        yaws=(90, 90),
    ),
}


def stage(name: str) -> Stage:
    """Where event ``name`` is staged."""
    return STAGES.get(name, Stage())


class RouteFollower:
    """Pure pursuit along a dense route at a set speed (ignores lights and traffic).

    Args:
        route: the dense route.
        speed: target speed [m/s].
        lookahead: pursuit distance [m].
    """

    def __init__(self, route: DenseRoute, speed: float = 7.0, lookahead: float = 6.0):
        self.route, self.speed, self.lookahead = route, speed, lookahead
        self.k = 0

    def __call__(self, state: VehicleState) -> Control:
        """Control for the ego's current state."""
        pts = self.route.points
        hi = min(len(pts), self.k + 40)
        d = np.linalg.norm(pts[self.k : hi, :2] - state.position[:2], axis=1)
        self.k += int(np.argmin(d))
        j = min(len(pts) - 1, self.k + int(self.lookahead))
        dx, dy = pts[j, :2] - state.position[:2]
        alpha = (math.atan2(dy, dx) - state.yaw + math.pi) % (2 * math.pi) - math.pi
        wheel = math.atan2(2 * 2.9 * math.sin(alpha), max(self.lookahead, 1.0))
        err = self.speed - state.speed
        return Control(
            steer=float(np.clip(-wheel / 0.55, -1, 1)),
            throttle=float(np.clip(0.3 * err + 0.35, 0, 1)) if err > 0 else 0.0,
            brake=float(np.clip(-0.5 * err, 0, 1)) if err < -0.5 else 0.0,
        )


def demo_route(name: str = "") -> DenseRoute:
    """The route event ``name`` is staged on (``stage``).

    Default: Tiny's east road, straight through junction 0, onto the west road.
    """
    st = stage(name)
    return planner_for(st.town).plan(np.array(st.keypoints), np.radians(st.yaws))


def demo_config(name: str, route: DenseRoute | None = None):
    """A configuration of event ``name`` that fits its demo route."""
    st = stage(name)
    route = demo_route(name) if route is None else route
    rm = planner_for(st.town).road_map
    lane = int(route.lanes[0]) if st.lane < 0 else st.lane
    ln = rm.lanes[lane]
    s = (
        STRAIGHT_TRIGGER
        if name in scenario_gen.STRAIGHT_TYPES
        else ln.length - JUNCTION_TRIGGER
    )
    tf = scenario_gen._pose(rm, lane, s)
    cfg = scenario_gen.fit_config(name, tf, route, rm, st.town)
    if cfg is None:
        raise ValueError(f"event {name!r}: expected it to fit the demo route: got not")
    return cfg


@dataclass
class Demo:
    """A staged event: its world, events, route and ego driver."""

    world: object
    events: ScenarioEvents
    route: DenseRoute
    driver: RouteFollower

    @property
    def event(self):
        """The (only) event."""
        return self.events.events[0]

    def step(self) -> None:
        """One control step: event actions, then the world."""
        actions = self.events.step(self.world)
        control = self.events.change_control(self.driver(self.world.ego.state()))
        self.applied = control
        self.world.advance([control], actions)


def demo(name: str, sensors=(), seed: int = 0, n_vehicles: int = 4) -> Demo:
    """Stage event ``name`` on its demo route (world built, reset, set up)."""
    from sim.traffic import TrafficConfig
    from sim.world import World

    town = stage(name).town
    route = demo_route(name)
    cfg = demo_config(name, route)
    rng = np.random.default_rng(seed)
    events = ScenarioEvents.build(route, [cfg], town, rng)
    if len(events.events) != 1:
        raise RuntimeError(f"event {name!r}: expected 1 event on the demo route")
    world = World(
        town,
        sensors=sensors,
        traffic=TrafficConfig(n_vehicles=n_vehicles, n_pedestrians=2),
        mjcf_hooks=events.mjcf_hooks,
    )
    p, yaw = route.points[0], float(route.yaw[0])
    world.reset(seed=seed, spawn=Pose2D(float(p[0]), float(p[1]), yaw, float(p[2])))
    events.setup(world)
    return Demo(world, events, route, RouteFollower(route))


def frame(name: str, max_time: float = 30.0) -> np.ndarray:
    """Front RGB ``(H, W, 3)`` uint8 of event ``name`` at its ``showcase_time``."""
    from sim.suites import paper_cameras

    rgb = [s for s in paper_cameras() if s.id == "rgb"]
    d = demo(name, sensors=rgb)
    try:
        dt = d.world.config.control_dt
        for _ in range(int(max_time / dt)):
            d.step()
            when = d.event.showcase_time()
            if when is not None and d.world.time >= when:
                break
        return np.asarray(d.world.observe().sensors["rgb"])[..., :3].copy()
    finally:
        d.world.close()


def sheet(names: list[str], cols: int = 3) -> np.ndarray:
    """Tile the frames of ``names`` with captions into one image."""
    import cv2

    tiles = []
    for n in names:
        img = frame(n)
        cls = registry.load(n)
        cv2.rectangle(img, (0, 0), (img.shape[1], 34), (0, 0, 0), -1)
        cv2.putText(img, n, (6, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (255, 255, 255), 1)
        cv2.putText(
            img,
            cls.description[:60],
            (6, 29),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.38,
            (255, 255, 0),
            1,
        )
        tiles.append(img)
    h, w = tiles[0].shape[:2]
    rows = -(-len(tiles) // cols)
    out = np.zeros((rows * h, cols * w, 3), np.uint8)
    for i, t in enumerate(tiles):
        r, c = divmod(i, cols)
        out[r * h : (r + 1) * h, c * w : (c + 1) * w] = t
    return out


def _number(name: str) -> tuple:
    """Sort key: CARLA's ScenarioN by N, then our own events by name."""
    digits = name.removeprefix("Scenario")
    return (0, int(digits), "") if digits.isdigit() else (1, 0, name)


def main(argv: list[str] | None = None) -> int:
    """Write ``<out>/events.png``."""
    import cv2

    p = argparse.ArgumentParser(prog="python -m scenarios.event_sheet")
    p.add_argument("--out", default="out/events", help="output directory")
    p.add_argument("--events", nargs="*", default=None, help="only these events")
    ns = p.parse_args(argv)
    names = ns.events or sorted(registry.names(), key=_number)
    img = sheet(names)
    out = Path(ns.out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "events.png"
    cv2.imwrite(str(path), img[..., ::-1])
    print(f"wrote {path} ({len(names)} events)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
