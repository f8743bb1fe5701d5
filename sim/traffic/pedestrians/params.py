"""The numbers of pedestrian behaviour: sizes, speeds, distances and rates."""

from __future__ import annotations

import numpy as np

RADIUS = 0.3  # [m] footprint radius other actors keep clear of
SPEED_RANGE = (1.0, 1.6)  # [m/s] per-person walking speed
LATERAL_RANGE = (0.2, 1.0)  # per-person offset, fraction of the walkway's room
MAX_ACTION_SPEED = 2.5  # [m/s]
STOP_DISTANCE = 1.5  # [m] vehicle footprint this close in front: stop
FOLLOW_GAP = 0.9  # [m] follow a pedestrian ahead closer than this
STOP_GAP = 0.6  # [m] and stop behind it closer than this
SAME_LANE = 0.45  # [m] lateral distance under which two pedestrians queue
GAP_TIME = 4.0  # [s] gap acceptance: look this long ahead of moving vehicles
GAP_MARGIN = 5.0  # [m] plus this much
P_UTURN = 0.05  # chance to turn back at a walkway end with other ways on
TURN_RATE = 6.0  # [rad/s] yaw follows the walking direction this fast
REJOIN_TOL = 0.1  # [m]
# [s] a walker stopped this long for a vehicle or ego turns back (a vehicle
# waiting for it would otherwise wait for ever), and walks TURN_BACK_STEP [m] back
TURN_BACK_TIME = 5.0
TURN_BACK_STEP = 1.5
# Interaction candidates are recomputed once a pedestrian moved this much or an
# obstacle (vehicle, ego) this much (see ``neighbours.Candidates``).
PED_MARGIN = 1.5  # [m]
OBSTACLE_MARGIN = 10.0  # [m]
# [s] stopping for vehicles and queueing are decided this often (a pedestrian
# walks at most 0.32 m on an old decision), headings turn this often; every step
# for steps this long or longer.
DECISION_INTERVAL = 0.2
TURN_INTERVAL = 0.1
# A stop needs the nearest footprint point within this of the feet [m].
HIT_REACH = float(np.hypot(STOP_DISTANCE, RADIUS + 0.2)) + 1e-3
