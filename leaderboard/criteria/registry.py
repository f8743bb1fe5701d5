"""The criteria a route is judged by: one protocol, one registry.

A criterion says what it detects and how it is scored:

* ``name``: a unique name ("collision", "red_light", ...);
* ``kinds``: the infraction types it reports (``Kind``: the type, its key in the
  results JSON's ``infractions`` or None for a summary that is not counted, and
  its infraction-penalty factor or None for none);
* ``terminating``: whether it ends the route (route-ending criteria are stepped
  online by ``OnlineMonitor``: CARLA's four directly, a new one through its
  ``tracker(route, road_map)`` and ``stop_reason``; ``detect`` then reports what
  fired, from ``ctx.monitor.fired``);
* ``ip_order``: its place in the infraction-penalty product (CARLA multiplies
  the factors criterion by criterion in its criteria order, each one's events by
  time; new criteria default after the built-in ones);
* ``detect(context)``: the route's events of this criterion (``Context``).

``criteria.judge`` runs every registered criterion in registration order;
``leaderboard.scoring`` reads the penalties, results keys and product order from
here. Other packages declare theirs as entry points of group ``mjtown.criteria``
(loaded on the registry's first use in every process). A new criterion is one
``register`` call::

    class Honk(enum.Enum):
        HONKED = "HONKED"

    @register
    class HonkCriterion:
        name = "honk"
        kinds = (Kind(Honk.HONKED, key="honks", penalty=0.9),)
        terminating = False
        ip_order = DEFAULT_IP_ORDER

        def detect(self, ctx):
            return [...]  # Infraction(Honk.HONKED, step, t, pos, message)
"""

from __future__ import annotations

import enum
import importlib.metadata
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from leaderboard.criteria.lanes import lane_index

DEFAULT_IP_ORDER = 7  # after CARLA's seven criteria (completion ... blocked)
CRITERIA_GROUP = "mjtown.criteria"  # entry points of criteria in other packages


@dataclass(frozen=True)
class Kind:
    """One infraction type a criterion reports.

    Attributes:
        type: the type (an ``enum.Enum`` member, e.g. ``InfractionType.X``).
        key: its key in the results JSON's ``infractions`` (None: not listed).
        penalty: the infraction-penalty factor of each event, in (0, 1]
            (None: no per-event factor).
    """

    type: enum.Enum
    key: str | None = None
    penalty: float | None = None

    def __post_init__(self) -> None:
        if self.penalty is not None and not 0.0 < float(self.penalty) <= 1.0:
            raise ValueError(
                f"criterion kind {self.type!r}: expected a penalty in (0, 1]: got "
                f"{self.penalty!r}; to fix, pass a factor such as 0.8 or None"
            )


@dataclass
class Context:
    """What a criterion's ``detect`` may read about one judged route.

    Attributes:
        log: the route's frozen ``EpisodeLog``.
        road_map: the town's road map.
        route: the dense route.
        route_index: ``(T,)`` dense-route index after each row (-1 after the end).
        end: last row judged (the stop row, else the log's last row; -1: no row).
        monitor: the ``OnlineMonitor`` that stepped the rows (``fired``, ``rc``,
            ``timeout_s``, ``completion``).
        outputs: what criteria leave for the judgement (e.g. the outside-lanes
            criterion's per-row flags under ``"outside_flags"``).
    """

    log: Any
    road_map: Any
    route: Any
    route_index: np.ndarray
    end: int
    monitor: Any
    outputs: dict[str, Any] = field(default_factory=dict)
    _lanes: Any = None

    @property
    def lanes(self):
        """The nearest lane of every judged row (queried once, shared)."""
        if self._lanes is None and self.end >= 0:
            self._lanes = lane_index(self.road_map).query(self.log.pos[: self.end + 1])
        return self._lanes


@runtime_checkable
class Criterion(Protocol):
    """A route criterion (see the module docstring)."""

    name: str
    kinds: tuple[Kind, ...]
    terminating: bool
    ip_order: int

    def detect(self, ctx: Context) -> Sequence:
        """The route's ``Infraction`` events of this criterion."""


_CRITERIA: list[Criterion] = []
_generation = [0]  # bumped by every change: the derived tables are rebuilt
_plugins = [False]  # the entry points were loaded


def load_entry_points() -> None:
    """Register the criteria other packages declare (once per process).

    Every entry point of group ``CRITERIA_GROUP`` of the installed distributions
    names a criterion class or instance (``name = "package.module:Class"``);
    importing it may register it already (``@register``), else it is registered
    here. Called on the first use of the registry, so every process (worker
    processes, Ray actors) judges with the same criteria.

    Raises:
        ValueError: an entry point that does not load, naming it and the fix.
    """
    if _plugins[0]:
        return
    _plugins[0] = True
    seen = set()
    for dist in importlib.metadata.distributions():
        for ep in dist.entry_points:
            if ep.group != CRITERIA_GROUP or ep.name in seen:
                continue
            seen.add(ep.name)
            try:
                obj = ep.load()
            except Exception as exc:
                raise ValueError(
                    f"criterion entry point {ep.name} = {ep.value!r}: expected an "
                    f"importable criterion: {type(exc).__name__}: {exc}; to fix, "
                    "correct the entry point or the module"
                ) from exc
            name = getattr(obj, "name", None)
            if not any(c.name == name for c in _CRITERIA):
                register(obj)


def register(criterion):
    """Add a criterion (an instance, or a class built with no arguments).

    Usable as a class decorator; returns its argument.

    Raises:
        ValueError: a name, type or results key that is already registered.
    """
    obj = criterion() if isinstance(criterion, type) else criterion
    if not isinstance(obj, Criterion):
        raise ValueError(
            f"criterion {criterion!r}: expected name, kinds, terminating, ip_order "
            "and detect(ctx); to fix, define them (leaderboard.criteria.registry)"
        )
    names = {c.name for c in _CRITERIA}
    types = {k.type for c in _CRITERIA for k in c.kinds}
    keys = {k.key for c in _CRITERIA for k in c.kinds if k.key}
    for what, got, seen in (
        ("name", [obj.name], names),
        ("type", [k.type for k in obj.kinds], types),
        ("results key", [k.key for k in obj.kinds if k.key], keys),
    ):
        dup = [g for g in got if g in seen]
        if dup:
            raise ValueError(
                f"criterion {obj.name!r}: {what} {dup[0]!r} is already registered; "
                "to fix, choose another"
            )
    _CRITERIA.append(obj)
    _generation[0] += 1
    return criterion


def unregister(name: str) -> None:
    """Remove the criterion called ``name`` (``KeyError`` if none)."""
    for i, c in enumerate(_CRITERIA):
        if c.name == name:
            del _CRITERIA[i]
            _generation[0] += 1
            return
    raise KeyError(name)


def criteria() -> tuple[Criterion, ...]:
    """The registered criteria, in registration (judging) order."""
    load_entry_points()
    return tuple(_CRITERIA)


class _Derived(Mapping):
    """A read-only mapping rebuilt from the registry whenever it changes."""

    def __init__(self, build: Callable[[], dict]) -> None:
        self._build = build
        self._gen = -1
        self._data: dict = {}

    def _get(self) -> dict:
        load_entry_points()
        if self._gen != _generation[0]:
            self._data, self._gen = self._build(), _generation[0]
        return self._data

    def __getitem__(self, k):
        return self._get()[k]

    def __iter__(self) -> Iterator:
        return iter(self._get())

    def __len__(self) -> int:
        return len(self._get())

    def __contains__(self, k) -> bool:
        return k in self._get()

    def get(self, k, default=None):
        """``dict.get``."""
        return self._get().get(k, default)

    def __repr__(self) -> str:
        return repr(self._get())


def _kinds() -> Iterator[tuple[Criterion, Kind]]:
    for c in criteria():
        for k in c.kinds:
            yield c, k


#: results key -> infraction type, in registration order (CARLA's 9 keys first).
INFRACTION_KEYS: Mapping[str, enum.Enum] = _Derived(
    lambda: {k.key: k.type for _, k in _kinds() if k.key}
)
#: infraction type -> results key.
KEY_OF: Mapping[enum.Enum, str] = _Derived(
    lambda: {k.type: k.key for _, k in _kinds() if k.key}
)
#: infraction type -> penalty factor of each event.
PENALTIES: Mapping[enum.Enum, float] = _Derived(
    lambda: {k.type: float(k.penalty) for _, k in _kinds() if k.penalty is not None}
)
#: infraction type -> its criterion's place in the penalty product.
IP_ORDER: Mapping[enum.Enum, int] = _Derived(
    lambda: {k.type: int(c.ip_order) for c, k in _kinds()}
)
