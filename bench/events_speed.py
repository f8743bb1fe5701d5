"""Cost of the adversarial events per control step (``ScenarioEvents.step`` +
``change_control``), each event staged on its demo route (``event_sheet.demo``).

Usage::

    python bench/events_speed.py [--events Scenario6 Scenario1] [--seconds 20]

Prints, per event, the mean time of the events' share of a control step [us] (the
ego's progress along the route, the event, the control hook), its rate [steps/s]
and that share of the whole step (world included, the driver excluded).
"""

from __future__ import annotations

import argparse
import time

from scenarios.event_sheet import demo
from scenarios.events import EventState, registry


def measure(name: str, seconds: float) -> tuple[float, float, int]:
    """Mean event time per step [s], mean whole step [s], steps run."""
    d = demo(name)
    w, events = d.world, d.events
    t_ev = t_all = 0.0
    n = 0
    try:
        for _ in range(int(seconds / w.config.control_dt)):
            agent = d.driver(w.ego.state())  # the agent's share, not timed
            t0 = time.perf_counter()
            actions = events.step(w)
            control = events.change_control(agent)
            t1 = time.perf_counter()
            w.advance([control], actions)
            t2 = time.perf_counter()
            t_ev += t1 - t0
            t_all += t2 - t0
            n += 1
            if d.event.state == EventState.DONE:
                break
    finally:
        w.close()
    return t_ev / n, t_all / n, n


def main(argv: list[str] | None = None) -> int:
    """Print the table."""
    p = argparse.ArgumentParser(prog="python bench/events_speed.py")
    p.add_argument("--events", nargs="*", default=None, help="only these events")
    p.add_argument("--seconds", type=float, default=20.0, help="simulated time [s]")
    ns = p.parse_args(argv)
    head = f"{'event':<12} {'steps':>6} {'events us/step':>15} {'steps/s':>10}"
    print(f"{head} {'share':>7}")
    for name in ns.events or registry.names():
        ev, whole, n = measure(name, ns.seconds)
        print(
            f"{name:<12} {n:>6d} {1e6 * ev:>15.1f} {1.0 / ev:>10.0f} "
            f"{100.0 * ev / whole:>6.1f}%"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
