"""The event registry: scenario type name -> ``ScenarioEvent`` subclass.

Event modules register themselves with ``@register_event``; importing
``scenarios.events`` imports them all.
"""

from __future__ import annotations

EVENTS: dict[str, type] = {}


def register_event(cls: type) -> type:
    """Class decorator adding an event under ``cls.name``.

    Raises:
        ValueError: an empty or already registered name.
    """
    name = getattr(cls, "name", "")
    if not name:
        raise ValueError(
            f"event class {cls.__name__}: expected a non-empty `name`: got {name!r}; "
            "to fix, set the class attribute name"
        )
    if name in EVENTS:
        raise ValueError(
            f"event {name!r}: expected a new name: got one already registered "
            f"({EVENTS[name].__name__}); to fix, pick another name"
        )
    EVENTS[name] = cls
    return cls


def _ensure_loaded() -> None:
    import scenarios.events  # noqa: F401  (imports every event module)


def names() -> list[str]:
    """Registered event names, in registration order."""
    _ensure_loaded()
    return list(EVENTS)


def load(name: str) -> type:
    """The event class registered as ``name``.

    Raises:
        ValueError: unknown name; the message lists the registered ones.
    """
    _ensure_loaded()
    if name not in EVENTS:
        raise ValueError(
            f"event: expected one of {', '.join(EVENTS)}: got {name!r}; to fix, use a "
            "registered scenario type"
        )
    return EVENTS[name]
