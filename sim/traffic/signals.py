"""Traffic-light controller: fixed-time phases per junction, overrides, lamp colours.

Every signalised junction cycles its approaches (``TrafficLight.approach`` order):
green, yellow, all-red for one approach at a time, then a pedestrian walk phase
(every vehicle light red, ``walk_open`` True) and one more all-red. Each junction's
cycle starts at a random offset drawn at ``reset``. Lamp geoms (by name from
``TrafficLight.lamps``) get a bright colour when lit and a dim one when not.
"""

from __future__ import annotations

import enum

import mujoco
import numpy as np

from sim.traffic.config import SignalTiming
from worlds.roadmap import RoadMap


class LightState(enum.IntEnum):
    """State of a traffic light (as ``carla.TrafficLightState`` minus Off/Unknown)."""

    RED = 0
    YELLOW = 1
    GREEN = 2


# Lamp colours, rows (red, yellow, green) lamp: lit and unlit RGBA.
LIT_RGBA = np.array([[1.0, 0.0, 0.0, 1.0], [1.0, 0.8, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]])
DIM_RGBA = np.array(
    [[0.3, 0.05, 0.05, 1.0], [0.3, 0.25, 0.05, 1.0], [0.05, 0.3, 0.1, 1.0]]
)
# Lamp order in TrafficLight.lamps is (red, yellow, green); lamp k is lit in state:
_LAMP_STATE = np.array([LightState.RED, LightState.YELLOW, LightState.GREEN])
_NO_OVERRIDE = -1
RED, YELLOW, GREEN = 0, 1, 2  # plain ints of LightState for the hot path
# State by interval of the time since a light's green: <0, green, yellow, after.
_STATE_LUT = np.array([RED, GREEN, YELLOW, RED], dtype=np.int8)


class SignalController:
    """The traffic lights of a town.

    Args:
        model: compiled model holding the lamp geoms (None: no lamp colouring).
        road_map: the town's road map.
        timing: the signal plan.

    Attributes:
        states: ``(L,)`` int8 ``LightState`` per ``road_map.traffic_lights`` id.
        walk_open: ``(J,)`` bool per junction: pedestrians may cross (the walk phase
            of a signalised junction; always True at unsignalised junctions).
        lane_state: ``(n_lanes,)`` int8 state of the light controlling each lane
            (GREEN where no light does).
        offsets: ``(J,)`` cycle offset of each junction [s].
        cycle: ``(J,)`` cycle length of each junction [s] (0 if unsignalised).
    """

    def __init__(
        self,
        model: mujoco.MjModel | None,
        road_map: RoadMap,
        timing: SignalTiming | None = None,
    ) -> None:
        timing = SignalTiming() if timing is None else timing
        self.model = model
        self.timing = timing
        lights = road_map.traffic_lights
        nj = len(road_map.junctions)
        self.n_lights = len(lights)
        self._junction = np.array([t.junction_id for t in lights], dtype=np.int64)
        # Rank of each light's approach within its junction (approach ids may skip).
        slot = np.zeros(len(lights), dtype=np.int64)
        n_app = np.zeros(nj, dtype=np.int64)
        for j in range(nj):
            mine = [t for t in lights if t.junction_id == j]
            ranks = {a: r for r, a in enumerate(sorted({t.approach for t in mine}))}
            n_app[j] = len(ranks)
            for t in mine:
                slot[t.id] = ranks[t.approach]
        g, y, r = timing.green, timing.yellow, timing.all_red
        self._period = g + y + r  # one approach's slot [s]
        self._veh_phase = n_app * self._period  # (J,) end of the vehicle phases
        self.cycle = np.where(n_app > 0, self._veh_phase + timing.walk + r, 0.0)
        self._start = slot * self._period  # (L,) start of each light's green
        self._signalised = n_app > 0
        self._cyc_safe = np.where(self.cycle > 0, self.cycle, 1.0)
        self._edges = np.array([0.0, g, g + y])
        # Every state or walk change of each junction within its cycle [s].
        ev = [[] for _ in range(nj)]
        for lid, jid in enumerate(self._junction.tolist()):
            ev[jid] += [self._start[lid] + e for e in (0.0, g, g + y)]
        for j in range(nj):
            if self._signalised[j]:
                vp = self._veh_phase[j]
                ev[j] += [vp, vp + timing.walk, self.cycle[j]]
        width = max((len(e) for e in ev), default=0)
        self._events = np.full((nj, width), np.inf)
        for j, e in enumerate(ev):
            self._events[j, : len(e)] = e
        self.offsets = np.zeros(nj)
        self.states = np.zeros(len(lights), dtype=np.int8)
        self.walk_open = np.ones(nj, dtype=bool)
        self._ovr_state = np.full(len(lights), _NO_OVERRIDE, dtype=np.int8)
        self._ovr_until = np.full(len(lights), np.inf)
        self._any_override = False
        self._lane_light = np.full(len(road_map.lanes), -1, dtype=np.int64)
        for t in lights:
            self._lane_light[list(t.lanes)] = t.id
        self._ext = np.full(len(lights) + 1, GREEN, dtype=np.int8)  # [-1]: no light
        self.lane_state = np.full(len(road_map.lanes), GREEN, dtype=np.int8)
        self._lamp_ids = self._resolve_lamps(model, lights)
        self._shown: np.ndarray | None = None
        self._t = 0.0
        self._prev_t = np.inf  # cache window [_prev_t, _next) of unchanged states
        self._next = -np.inf

    @staticmethod
    def _resolve_lamps(model, lights) -> np.ndarray:
        ids = np.full((len(lights), 3), -1, dtype=np.int64)
        if model is None:
            return ids
        for t in lights:
            for k, name in enumerate(t.lamps):
                if name:
                    ids[t.id, k] = mujoco.mj_name2id(
                        model, mujoco.mjtObj.mjOBJ_GEOM, name
                    )
        return ids

    # ------------------------------------------------------------------ API
    def reset(self, rng: np.random.Generator) -> None:
        """Draw each junction's phase offset and clear all overrides."""
        self.offsets = rng.uniform(0.0, 1.0, len(self.cycle)) * self.cycle
        self._ovr_state[:] = _NO_OVERRIDE
        self._ovr_until[:] = np.inf
        self._any_override = False
        self._shown = None
        self._next = -np.inf
        self.step(0.0)

    def _tau(self, t: float) -> np.ndarray:
        """``(L,)`` time within each light's junction cycle [s]."""
        cyc = self.cycle[self._junction]
        return np.mod(t + self.offsets[self._junction], np.where(cyc > 0, cyc, 1.0))

    def step(self, t: float) -> None:
        """Update the states at time ``t`` [s] and the lamp colours.

        States are piecewise constant: between changes (``_next``, the earliest
        light change, walk-phase boundary or override end) only the time is
        recorded.
        """
        t = float(t)
        if self._prev_t <= t < self._next:
            self._t = t
            return
        self._prev_t = t
        tau_j = self._update(t)
        nxt = np.inf
        if self._events.size:
            d = self._events - tau_j[:, None]
            d[d <= 0.0] = np.inf
            nxt = float(d.min())
        if self._any_override:
            nxt = min(nxt, float((self._ovr_until - t).min()))
        self._next = t + nxt - 1e-6

    def _update(self, t: float) -> np.ndarray:
        """States at ``t``; returns ``(J,)`` the time within each cycle [s]."""
        self._t = float(t)
        tau_j = np.mod(t + self.offsets, self._cyc_safe)
        rel = tau_j[self._junction] - self._start  # (L,) since this light's green
        st = _STATE_LUT[self._edges.searchsorted(rel, side="right")]
        if self._any_override:
            expired = self._ovr_until <= t
            self._ovr_state[expired] = _NO_OVERRIDE
            self._ovr_until[expired] = np.inf
            ovr = self._ovr_state != _NO_OVERRIDE
            st[ovr] = self._ovr_state[ovr]
            self._any_override = bool(ovr.any())
        self.states = st
        self._ext[:-1] = st
        self.lane_state = self._ext[self._lane_light]
        walk = (tau_j >= self._veh_phase) & (tau_j < self._veh_phase + self.timing.walk)
        # Walk only while every vehicle light of the junction is red (overrides too).
        not_red = np.zeros(len(self.cycle), dtype=bool)
        not_red[self._junction[st != RED]] = True
        self.walk_open = ~self._signalised | (walk & ~not_red)
        self._paint()
        return tau_j

    def _paint(self) -> None:
        if self.model is None or self.n_lights == 0:
            return
        if self._shown is not None and np.array_equal(self._shown, self.states):
            return
        lit = self.states[:, None] == _LAMP_STATE[None, :]  # (L, 3)
        rgba = np.where(lit[..., None], LIT_RGBA[None], DIM_RGBA[None])  # (L, 3, 4)
        ok = self._lamp_ids >= 0
        self.model.geom_rgba[self._lamp_ids[ok]] = rgba[ok]
        self._shown = self.states.copy()

    def override(
        self, light_id: int, state: LightState | None, until: float | None = None
    ) -> None:
        """Force a light's state (adversarial events), or clear the override.

        Args:
            light_id: ``road_map.traffic_lights`` id.
            state: the forced state; None clears the override.
            until: simulated time [s] when the override ends; None = until cleared.
        """
        if not 0 <= light_id < self.n_lights:
            raise ValueError(
                f"expected a traffic-light id in [0, {self.n_lights}): got {light_id!r}"
            )
        if state is None:
            self._ovr_state[light_id] = _NO_OVERRIDE
            self._ovr_until[light_id] = np.inf
        else:
            self._ovr_state[light_id] = int(LightState(state))
            self._ovr_until[light_id] = np.inf if until is None else float(until)
            self._any_override = True
        self._next = -np.inf
        self.step(self._t)

    def state_of(self, light_id: int) -> LightState:
        """Current state of one light."""
        return LightState(int(self.states[light_id]))

    def light_for_lane(self, lane_id: int) -> int:
        """Id of the light controlling an incoming lane, -1 if none."""
        return int(self._lane_light[lane_id])

    @property
    def lane_light(self) -> np.ndarray:
        """``(n_lanes,)`` int light id per lane, -1 where no light controls it."""
        return self._lane_light

    def time_to_change(self, light_id: int) -> float:
        """Seconds until the light's state next changes [s].

        Inf while the light is overridden without an end.
        """
        return float(self.times_to_change()[light_id])

    def times_to_change(self) -> np.ndarray:
        """``(L,)`` seconds until each light's state next changes [s]."""
        tm = self.timing
        cyc = self.cycle[self._junction]
        rel = np.mod(self._tau(self._t) - self._start, np.where(cyc > 0, cyc, 1.0))
        g, gy = tm.green, tm.green + tm.yellow
        out = np.where(rel < g, g - rel, np.where(rel < gy, gy - rel, cyc - rel))
        ovr = self._ovr_state != _NO_OVERRIDE
        return np.where(ovr, self._ovr_until - self._t, out)
