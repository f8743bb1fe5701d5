"""``ExpertConfig``: the expert's tunables, one nested group per rule.

Defaults are the numbers of TransFuser's 2021 autopilot plus the additions each
rule's module documents. Example::

    ExpertConfig(steer_noise=0.01, creep=CreepConfig(after=10.0))
    ExpertConfig(overtake=OvertakeConfig(enabled=False))
"""

from __future__ import annotations

from dataclasses import dataclass, field

from policy.expert.controllers import SPEED_GAINS, TURN_GAINS, PIDGains
from policy.expert.overtake import OvertakeConfig
from policy.expert.planner import FAR_PLANNER, NEAR_PLANNER


@dataclass(frozen=True)
class VehicleRuleConfig:
    """Braking for obstacles ahead (``policy.expert.hazards.vehicles``).

    Attributes:
        rule: "route" (the route corridor) or "tf" (TF's angle cone alone).
        min_range: least look-ahead range [m] ...
        speed_gain: ... or this many seconds at the ego's speed [s]:
            ``s1 = max(min_range, speed_gain |v|)``.
        corridor_margin: corridor half-width beyond the ego half-width [m].
    """

    rule: str = "route"
    min_range: float = 10.0
    speed_gain: float = 3.0
    corridor_margin: float = 0.5

    def __post_init__(self) -> None:
        if self.rule not in ("route", "tf"):
            raise ValueError(
                f"ExpertConfig.vehicles.rule: expected 'route' or 'tf': got "
                f"{self.rule!r}"
            )


@dataclass(frozen=True)
class WalkerRuleConfig:
    """Braking for pedestrians (``policy.expert.hazards.walkers``).

    Attributes:
        radius: pedestrian footprint radius [m].
        corridor_margin: corridor half-width beyond ego half-width + radius [m].
    """

    radius: float = 0.3
    corridor_margin: float = 0.5


@dataclass(frozen=True)
class ApproachConfig:
    """Approach to a stop point (lights, stop signs, junction yield).

    Attributes:
        stop_speed: a full stop is slower than this [m/s].
        decel: approach profile ``sqrt(2 decel d)`` to the stop point [m/s^2].
        min_speed: approach speed floor [m/s].
        tolerance: full brake this close to a stop point [m].
        brake_gain: brake per m/s over the approach profile.
    """

    stop_speed: float = 0.1
    decel: float = 2.0
    min_speed: float = 1.5
    tolerance: float = 0.3
    brake_gain: float = 0.5


@dataclass(frozen=True)
class LightRuleConfig:
    """Red and yellow lights (``policy.expert.hazards.lights``).

    Attributes:
        range: lights are obeyed this far ahead of the front [m].
        brake_decel: braking deceleration assumed by the yellow rule [m/s^2].
        gap: the front stops this far before a stop line [m] (at least).
    """

    range: float = 45.0
    brake_decel: float = 6.0
    gap: float = 1.0


@dataclass(frozen=True)
class StopSignRuleConfig:
    """Stop signs (``policy.expert.hazards.stop_signs``).

    Attributes:
        range: signs farther than this from the ego are ignored [m].
        lookahead: route points ahead (1 m apart) for "affected".
    """

    range: float = 30.0
    lookahead: int = 20


@dataclass(frozen=True)
class JunctionYieldConfig:
    """Yield before a junction (``policy.expert.hazards.junction``).

    Attributes:
        enabled: False: never yield (TF).
        range: least look-ahead to the junction entry [m].
        patience: after this wait, yield to occupants only [s].
    """

    enabled: bool = True
    range: float = 6.0
    patience: float = 8.0


@dataclass(frozen=True)
class CreepConfig:
    """Creeping when blocked for long (``policy.expert.hazards.creep``).

    Attributes:
        after: stood this long for a vehicle hazard first [s].
        max: creep at most this long [s].
        speed: creep speed [m/s].
        box: length of the safety box ahead of the front bumper [m].
        box_margin: its half-width beyond the ego half-width [m].
    """

    after: float = 20.0
    max: float = 10.0
    speed: float = 1.5
    box: float = 2.0
    box_margin: float = 0.05


@dataclass(frozen=True)
class ExpertConfig:
    """Tunables of the expert: driving and control here, each rule's in its group.

    Attributes:
        cruise_speed, turn_speed: target speeds [m/s].
        turn_far_angle, turn_near_angle: slow down above these bearings [deg].
        near_planner, far_planner: ``(min_distance, max_distance)`` [m].
        turn_gains, speed_gains: PID gains.
        max_throttle: throttle cap; clip_delta: speed-error cap [m/s].
        brake_steer_damping: steer factor while braking.
        steer_noise: std of execution noise added to the applied steer (TF 0.01;
            0 here for deterministic runs); drawn from ``seed``.
        seed: seed of the noise generator.
        lane_change_length: lane-change jumps spread over this much route [m]
            (``smooth_lane_changes``; 0: TF's jump).
        overspeed_brake: brake gain per m/s over target + 0.5 (0: off).
        overspeed_max: brake cap of that rule.
        vehicles, walkers, approach, lights, stop_signs, junction, creep,
            overtake: the rules' groups.
    """

    cruise_speed: float = 7.0
    turn_speed: float = 4.0
    turn_far_angle: float = 45.0
    turn_near_angle: float = 5.0
    near_planner: tuple[float, float] = NEAR_PLANNER
    far_planner: tuple[float, float] = FAR_PLANNER
    turn_gains: PIDGains = field(default=TURN_GAINS)
    speed_gains: PIDGains = field(default=SPEED_GAINS)
    max_throttle: float = 0.75
    clip_delta: float = 0.25
    brake_steer_damping: float = 0.5
    steer_noise: float = 0.0
    seed: int = 0
    lane_change_length: float = 12.0
    overspeed_brake: float = 0.3
    overspeed_max: float = 0.5
    vehicles: VehicleRuleConfig = field(default_factory=VehicleRuleConfig)
    walkers: WalkerRuleConfig = field(default_factory=WalkerRuleConfig)
    approach: ApproachConfig = field(default_factory=ApproachConfig)
    lights: LightRuleConfig = field(default_factory=LightRuleConfig)
    stop_signs: StopSignRuleConfig = field(default_factory=StopSignRuleConfig)
    junction: JunctionYieldConfig = field(default_factory=JunctionYieldConfig)
    creep: CreepConfig = field(default_factory=CreepConfig)
    overtake: OvertakeConfig = field(default_factory=OvertakeConfig)
