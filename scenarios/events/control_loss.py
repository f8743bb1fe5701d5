"""Scenario1 (CARLA ControlLoss): noise on the ego's steering and throttle.

Description:
    After the trigger the ego drives on; when its route distance reaches the first
    jitter point (``JITTER_AT[0] - 2`` m past the trigger, within CARLA's 2 m
    trigger radius: ``NOISE_FROM`` = 10 m) a noise value ``n = |N(0, 0.01)|`` is
    drawn once and, until the noise ends, every control step of the ego gets

    * steer += ``min(0, -(n - 0.001))`` (a small pull to the left: CARLA's steer is
      positive to the right, as ``sim.types.Control``), and
    * throttle += ``min(n + 0.045, 1)``,

    clipped to the control ranges. The jitter stretch ends at the third jitter point
    (70 m past the trigger) or, earlier, ``ABORT_BEFORE_JUNCTION`` (10 m) before the
    next junction the route enters; the noise then lasts ``END_DISTANCE`` (30 m) of
    route more and the event is DONE. Tests: collisions and lane keeping (the ego
    must correct a steady drift and overspeed).

Differs from CARLA 0.9.10 (``srunner/scenarios/control_loss.py``):

* CARLA's scenario manager never calls ``ControlLoss.change_control``, so there the
  noise never reaches the ego; here ``ScenarioEvents.change_control`` applies it
  every step (the leaderboard runner calls it before advancing the world).
* The three dirt-debris props CARLA places at the jitter points are not placed
  (they are decoration without physics; props would force a world rebuild).
* Distances are along the route (CARLA: along lanes from the trigger waypoint, and
  the junction distance as a straight line to the junction's first waypoint).
"""

from __future__ import annotations

from scenarios.events import geometry
from scenarios.events.base import EventNotApplicable, EventState, ScenarioEvent
from scenarios.events.registry import register_event
from sim.types import Control

JITTER_AT = (14.0, 48.0, 74.0)  # [m] past the trigger: CARLA's (non-random) points
TRIGGER_RADIUS = 2.0  # [m] CARLA's trigger distance to each point (placed 2 m short)
NOISE_FROM = JITTER_AT[0] - 2.0 - TRIGGER_RADIUS  # [m] 10 m past the trigger
JITTER_TO = JITTER_AT[2] - 2.0 - TRIGGER_RADIUS  # [m] 70 m: the third point reached
ABORT_BEFORE_JUNCTION = 10.0  # [m] the jitter ends this far before a junction
END_DISTANCE = 30.0  # [m] of route with noise after the jitter stretch
NOISE_STD = 0.01  # CARLA's _noise_std (mean 0)
STEER_MEAN = 0.001  # CARLA's _dynamic_mean_for_steer
THROTTLE_MEAN = 0.045  # CARLA's _dynamic_mean_for_throttle
MIN_ROUTE = NOISE_FROM + END_DISTANCE  # [m] of route after the trigger


@register_event
class ControlLoss(ScenarioEvent):
    """CARLA Scenario 1; see the module docstring.

    Attributes:
        magnitude: ``n``, the drawn noise magnitude.
        steer_noise: added to the ego's steer while active ([-1, 1] units).
        throttle_noise: added to the ego's throttle while active ([0, 1] units).
        s_on, s_off: route arc lengths [m] where the noise starts and ends.
        applied: ``(t, steer_noise, throttle_noise)`` of the last perturbed step.
        t_noise: simulated time of the first perturbed step [s].
    """

    name = "Scenario1"
    description = "noise on the ego's steering and throttle (control loss)"
    infractions_tested = ("collisions_layout", "collisions_vehicle")
    timeout = 60.0  # CARLA's
    sheet_delay = 3.0

    def _plan(self) -> None:
        ahead = float(self.route.s_cum[-1]) - self.s_trigger
        if ahead < MIN_ROUTE:
            raise EventNotApplicable(
                f"{self.name}: expected {MIN_ROUTE:.0f} m of route after the trigger: "
                f"got {ahead:.0f} m"
            )
        self.magnitude = abs(float(self.rng.normal(0.0, NOISE_STD)))
        self.steer_noise = min(0.0, -(self.magnitude - STEER_MEAN))
        self.throttle_noise = min(self.magnitude + THROTTLE_MEAN, 1.0)
        self.s_on = self.s_trigger + NOISE_FROM
        jitter_end = self.s_trigger + JITTER_TO
        for e in geometry.junction_entries(self.route, self.road_map):
            if e.s - ABORT_BEFORE_JUNCTION > self.s_trigger:
                jitter_end = min(
                    jitter_end, max(self.s_on, e.s - ABORT_BEFORE_JUNCTION)
                )
                break
        self.s_off = jitter_end + END_DISTANCE

    def _setup(self, world) -> None:
        self.applied: tuple[float, float, float] | None = None
        self.t_noise: float | None = None  # first perturbed step [s]
        self._t = 0.0

    def active(self) -> bool:
        """Whether the noise applies at the ego's latest route distance."""
        return self.state != EventState.WAITING and self.s_on <= self.s_ego < self.s_off

    def _act(self, world, t: float, ego) -> dict:
        self._t = float(t)
        if self.s_ego >= self.s_off:
            self.finish(world)
        return {}

    def change_control(self, control: Control) -> Control:
        """Add the steer and throttle noise while the ego is in the stretch."""
        if self.state == EventState.DONE or not self.active():
            return control
        self.applied = (self._t, self.steer_noise, self.throttle_noise)
        if self.t_noise is None:
            self.t_noise = self._t
        return Control(
            steer=control.steer + self.steer_noise,
            throttle=control.throttle + self.throttle_noise,
            brake=control.brake,
            hand_brake=control.hand_brake,
            reverse=control.reverse,
        )

    def showcase_time(self) -> float | None:
        """Once the noise has acted for a while."""
        if self.t_noise is None:
            return None
        return self.t_noise + self.sheet_delay
