"""One ego's route episode: the leaderboard's log, monitor, criteria and reward.

``RouteTask`` is what ``RouteRunner`` does per step after ``world.advance`` (log
the row, step the ``OnlineMonitor``) plus the online infraction trackers of
``leaderboard.rl.online``; from them it makes the step's reward terms. At the end
``finish`` judges the frozen log with ``leaderboard.outcome.judge``, the runner's
own call, so the route record is the one ``leaderboard run`` writes for the same
drive.

Reward terms (``info["terms"]``, every step):

- ``progress``: change of the scored route completion ``RC`` (paper scoring:
  ``RC_dist x (1 - p / 100)``, ``p`` the outside-route-lanes share) / 100; its sum
  over an episode is the final RC / 100.
- ``ip``: the infraction penalty so far (product of the leaderboard's factors:
  pedestrian 0.5, vehicle 0.6, static 0.65, red light 0.7, stop sign 0.8).
- one count per event type counted on the step: ``collision_pedestrian``,
  ``collision_vehicle``, ``collision_static``, ``red_light``, ``stop_sign``;
  ``outside_m`` (route metres covered outside the lanes on this step) and
  ``outside`` (0/1, the row is outside its lane or on a wrong lane);
- ``completed``, ``route_deviation``, ``blocked``, ``timeout``: 0/1 on the last step.

Rewards (``RewardConfig.kind``):

- ``"carl"`` (default): ``progress x ip`` (route progress scaled by the infraction
  penalty), plus ``terminal_penalty`` on a step that ends the episode by an
  infraction in ``terminate_on`` or a route deviation / block / timeout;
- ``"ds"``: the change of ``RC x IP`` / 100 (sums to the driving score / 100);
- ``"linear"``: ``sum(weights[k] x terms[k])``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import mujoco
import numpy as np

from leaderboard import outcome as judge
from leaderboard.criteria import OnlineMonitor, StopReason
from leaderboard.criteria.base import InfractionType
from leaderboard.record import EpisodeHeader, EpisodeLog
from leaderboard.rl.online import OnlineInfractions
from leaderboard.scoring import PENALTIES
from leaderboard.types import Job, RunConfig
from sim import car_constants as cc

EVENT_TERMS: Mapping[InfractionType, str] = {
    InfractionType.COLLISION_PEDESTRIAN: "collision_pedestrian",
    InfractionType.COLLISION_VEHICLE: "collision_vehicle",
    InfractionType.COLLISION_STATIC: "collision_static",
    InfractionType.TRAFFIC_LIGHT_INFRACTION: "red_light",
    InfractionType.STOP_INFRACTION: "stop_sign",
}
STOP_TERMS = {
    StopReason.COMPLETED: "completed",
    StopReason.ROUTE_DEVIATION: "route_deviation",
    StopReason.BLOCKED: "blocked",
    StopReason.TIMEOUT: "timeout",
}
TERMS = ("progress", "ip", *EVENT_TERMS.values(), "outside_m", "outside") + tuple(
    STOP_TERMS.values()
)
# ``terminate_on`` names: an event term, or "collision" for the three collisions.
TERMINATE_NAMES = ("collision", *EVENT_TERMS.values())
REWARD_KINDS = ("carl", "ds", "linear")


@dataclass(frozen=True)
class RewardConfig:
    """How the terms become a reward, and which infractions end the episode.

    Attributes:
        kind: "carl", "ds" or "linear" (see the module docstring).
        terminate_on: infractions that end the episode (``TERMINATE_NAMES``); the
            leaderboard's own stops (completed, deviation, blocked, timeout) always
            do. ``()`` drives every route to its leaderboard end.
        terminal_penalty: added to the reward of a step that ends the episode by
            an infraction, a deviation, a block or a timeout ("carl", "ds").
        weights: term -> weight ("linear").
    """

    kind: str = "carl"
    terminate_on: tuple[str, ...] = ("collision",)
    terminal_penalty: float = 0.0
    weights: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.kind not in REWARD_KINDS:
            raise ValueError(
                f"reward: expected one of {list(REWARD_KINDS)}: got {self.kind!r}; "
                "to fix, pass reward='carl'"
            )
        bad = sorted(set(self.terminate_on) - set(TERMINATE_NAMES))
        if bad:
            raise ValueError(
                f"terminate_on: expected names in {list(TERMINATE_NAMES)}: got {bad}"
            )
        bad = sorted(set(self.weights) - set(TERMS))
        if bad:
            raise ValueError(f"reward weights: expected terms in {list(TERMS)}: {bad}")

    @classmethod
    def make(cls, reward, terminate_on=None, terminal_penalty: float = 0.0):
        """From the env arguments: a kind name, a weights dict, or a RewardConfig."""
        if isinstance(reward, RewardConfig):
            return reward
        kw: dict = {"terminal_penalty": float(terminal_penalty)}
        if terminate_on is not None:
            kw["terminate_on"] = tuple(terminate_on)
        if isinstance(reward, Mapping):
            return cls(kind="linear", weights=dict(reward), **kw)
        return cls(kind=str(reward), **kw)

    def ends(self, term: str) -> bool:
        """True if an event term ends the episode."""
        return term in self.terminate_on or (
            term.startswith("collision_") and "collision" in self.terminate_on
        )


class RouteTask:
    """One ego's route bookkeeping for one episode (see the module docstring).

    Args:
        job: the leaderboard job (route position, episode seed, weather).
        route: the ``scenarios.routes.route_file.Route``.
        dense: its dense route.
        road_map: the town's road map.
        config: the run's configuration (scoring, scenarios, agent name).
        reward: the reward configuration.
        actors: per geom, its actor id (``episode.actor_names``).
        ego_geoms: the ego's geom ids.
        control_dt: control period [s].
    """

    def __init__(
        self, job: Job, route, dense, road_map, config: RunConfig, reward, actors,
        ego_geoms, control_dt: float,
    ) -> None:  # fmt: skip
        self.job, self.route, self.dense = job, route, dense
        self.road_map, self.config, self.reward = road_map, config, reward
        self.actors, self.ego_geoms = actors, ego_geoms
        self.n_lights = len(road_map.traffic_lights)
        header = EpisodeHeader(
            town=road_map.town,
            route_id=str(route.id),
            index=job.index,
            seed=job.seed,
            weather=job.weather or "route",
            scenarios=config.scenario_set,
            mujoco_version=mujoco.__version__,
            world_seed=0,
            control_dt=control_dt,
            ego_length=cc.LENGTH,
            ego_width=cc.WIDTH,
            track="privileged",
            agent=config.agent,
            extra={"repetition": job.repetition, "condition": job.condition},
        )
        self.log = EpisodeLog(header, dense, route.waypoints, n_lights=self.n_lights)
        self.monitor = OnlineMonitor(dense, road_map)
        self.online = OnlineInfractions(dense, road_map, cc.LENGTH)
        self.lights_off = np.full(self.n_lights, 2, dtype=np.int8)
        self.ip = 1.0
        self.rc = 0.0  # scored RC [%]
        self.ended_by = ""  # the term that ended the episode ("" while running)
        self.stop: StopReason | None = None
        self.result = None  # the RouteResult once finished

    @property
    def done(self) -> bool:
        """The episode ended (a leaderboard stop or a terminating infraction)."""
        return bool(self.ended_by)

    def step(self, world, ego_index: int, control, contacts, positions) -> tuple:
        """Log the step just simulated and judge it.

        Args:
            world: the World after ``advance``.
            ego_index: this ego's index.
            control: the ``Control`` applied.
            contacts: ``(K, 2)`` this ego's contacts (geom id, class).
            positions: ``(K, 3)`` contact positions (``runner.contact_positions``).

        Returns:
            ``(reward, terms dict)``; ``self.done`` tells whether it ended.
        """
        st = world.ego_state(ego_index)
        lights = (
            world.actors().signals.state if world.traffic is not None
            else self.lights_off
        )  # fmt: skip
        actors = None
        if len(contacts):
            actors = [self.actors[int(g)] for g in contacts[:, 0]]
        row = self.log.append(
            world.time, st.position, st.yaw, st.speed, st.velocity, control,
            lights if self.n_lights else None, contacts, 0.0,
            actors=actors, contact_pos=positions,
        )  # fmt: skip
        t, pos, vel = self.log.motion(row)
        stop = self.monitor.update_values(t, pos, vel)
        ev = self.online.update(
            t, pos, float(st.yaw), vel, lights if self.n_lights else None,
            contacts[:, 1] if len(contacts) else None, actors, self.monitor.index,
        )  # fmt: skip
        terms = dict.fromkeys(TERMS, 0.0)
        ip_before, rc_before = self.ip, self.rc
        for e in ev.events:
            terms[EVENT_TERMS[e]] += 1.0
            self.ip *= PENALTIES[e]
        rc_dist = 100.0 if self.monitor.completion.completed else self.monitor.rc
        self.rc = rc_dist * (1.0 - self.online.outside_percentage / 100.0)
        terms["progress"] = (self.rc - rc_before) / 100.0
        terms["ip"] = self.ip
        terms["outside_m"] = ev.wrong
        terms["outside"] = float(ev.outside)
        ended = ""
        if stop is not None:
            self.stop = stop
            for r in self.monitor.fired:
                terms[STOP_TERMS[r]] = 1.0
            ended = STOP_TERMS[stop]
        else:
            for e in ev.events:
                if self.reward.ends(EVENT_TERMS[e]):
                    ended = EVENT_TERMS[e]
                    break
        self.ended_by = ended
        rw = self.reward
        if rw.kind == "linear":
            r = sum(w * terms[k] for k, w in rw.weights.items())
        else:
            if rw.kind == "carl":
                r = terms["progress"] * self.ip
            else:
                r = (self.rc * self.ip - rc_before * ip_before) / 100.0
            if ended and ended != "completed":
                r += rw.terminal_penalty
        return float(r), terms

    def finish(self, failure: str = "", message: str = "") -> dict:
        """Freeze and judge the log; the ``RouteRecord`` JSON of ``leaderboard run``."""
        self.log.freeze()
        self.result = judge.judge(
            self.job, self.route, self.config, self.log, self.road_map, self.stop,
            failure, message, wall=0.0, monitor=self.monitor,
        )  # fmt: skip
        return self.result.record
