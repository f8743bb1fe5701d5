"""The end-of-run table (the paper's columns), protocol statistics and ``compare``."""

from __future__ import annotations

import math
import sys
from collections import defaultdict
from collections.abc import Sequence

import numpy as np

from leaderboard.results import Results, RouteRecord
from leaderboard.scoring import INFRACTION_KEYS, aggregate

# (header, CARLA key) of the per-km columns, in the paper's order.
PER_KM_COLUMNS = (
    ("Coll. ped", "collisions_pedestrian"),
    ("Coll. veh", "collisions_vehicle"),
    ("Coll. oth", "collisions_layout"),
    ("Red", "red_light"),
    ("Stop", "stop_infraction"),
    ("Offroad", "outside_route_lanes"),
)


def _std(x: Sequence[float]) -> float:
    return float(np.std(x, ddof=1)) if len(x) > 1 else math.nan


def condition_rows(records: Sequence[RouteRecord]) -> list[dict]:
    """Per condition (protocol run): its DS, RC, IP and per-km rates.

    Returns:
        One dict per condition number, sorted: ``condition``, ``weather``,
        ``seed``, ``n``, ``ds``, ``rc``, ``ip`` and the ``INFRACTION_KEYS`` rates.
    """
    groups: dict[int, list[RouteRecord]] = defaultdict(list)
    for r in records:
        groups[int(r.extra.get("condition", 0))].append(r)
    rows = []
    for c in sorted(groups):
        recs = groups[c]
        g = aggregate([r.to_score() for r in recs])
        row = {
            "condition": c,
            "weather": recs[0].weather,
            "seed": recs[0].extra.get("base_seed", recs[0].seed),
            "n": len(recs),
            "ds": g.ds,
            "rc": g.rc,
            "ip": g.ip,
        }
        row.update(g.per_km)
        rows.append(row)
    return rows


def table_rows(results: Results) -> list[tuple[str, list[str]]]:
    """The summary table as text cells.

    One row over all routes; or, when the run had several conditions (a protocol),
    one per condition plus their "mean ± std".
    """
    recs = list(results.records)
    if not recs:
        return []
    conds = condition_rows(recs)

    def cells(ds, ds_sd, rc, ip, km):
        sd = "" if math.isnan(ds_sd) else f" ± {ds_sd:.2f}"
        out = [f"{ds:.2f}{sd}", f"{rc:.2f}", f"{ip:.3f}"]
        out += [f"{km[k]:.3f}" for _, k in PER_KM_COLUMNS]
        return out

    if len(conds) == 1:
        g = results.global_record
        ds_sd = g.std_composed if g and g.std_composed is not None else math.nan
        c = conds[0]
        return [("all routes", cells(c["ds"], ds_sd, c["rc"], c["ip"], c))]
    rows = []
    for c in conds:
        name = f"{c['weather']} s{c['seed']}" if c["seed"] is not None else c["weather"]
        per_route = [
            r.score_composed
            for r in recs
            if int(r.extra.get("condition", 0)) == c["condition"]
        ]
        rows.append((name, cells(c["ds"], _std(per_route), c["rc"], c["ip"], c)))
    mean = {k: float(np.mean([c[k] for c in conds])) for k in INFRACTION_KEYS}
    ds = [c["ds"] for c in conds]
    rc = float(np.mean([c["rc"] for c in conds]))
    ip = float(np.mean([c["ip"] for c in conds]))
    rows.append(
        (
            f"mean of {len(conds)} runs",
            cells(float(np.mean(ds)), _std(ds), rc, ip, mean),
        )
    )
    return rows


def print_summary(results: Results, config=None, file=None) -> None:
    """Print the paper's table (DS ± std, RC, IP, per-km infractions) with rich."""
    from rich.console import Console
    from rich.table import Table

    console = Console(file=file or sys.stdout, width=140)
    rows = table_rows(results)
    title = (
        f"{results.entry_status.value}: {len(results.records)}/"
        f"{results.progress[1]} routes, scoring {results.scoring_version}"
    )
    table = Table(title=title)
    for h in ("run", "DS", "RC", "IP", *(h for h, _ in PER_KM_COLUMNS)):
        table.add_column(h, justify="right")
    for name, cells in rows:
        table.add_row(name, *cells)
    console.print(table)
    bad = [r for r in results.records if r.status.value != "Completed"]
    if bad:
        counts: dict[str, int] = defaultdict(int)
        for r in bad:
            counts[r.status.value] += 1
        console.print(
            "not completed: "
            + ", ".join(f"{k}: {v}" for k, v in sorted(counts.items()))
        )


def _records(path: str) -> tuple[Results, dict[tuple[str, int], RouteRecord]]:
    from leaderboard.report import load_results

    res = load_results(path)
    return res, {(r.route_id, r.index): r for r in res.records}


def compare(
    new: str,
    baseline: str,
    max_ds_drop: float = 0.0,
    max_route_ds_drop: float | None = None,
    file=None,
) -> int:
    """Per-route DS diff of two results files; the exit code (1 on a regression).

    A regression is a mean-DS drop larger than ``max_ds_drop`` [DS points], a
    route of the baseline missing from ``new``, or (if given) one route's DS
    dropping by more than ``max_route_ds_drop``.
    """
    out = file or sys.stdout
    res_n, rec_n = _records(new)
    res_b, rec_b = _records(baseline)
    print(
        f"{'route':28s} {'index':>5s} {'base DS':>8s} {'new DS':>8s} {'diff':>8s}",
        file=out,
    )
    worst = 0.0
    missing = []
    for key in sorted(rec_b, key=lambda k: k[1]):
        b = rec_b[key]
        n = rec_n.get(key)
        if n is None:
            missing.append(key)
            print(
                f"{key[0]:28s} {key[1]:5d} {b.score_composed:8.2f} {'-':>8s}", file=out
            )
            continue
        d = n.score_composed - b.score_composed
        worst = min(worst, d)
        flag = (
            "  <-" if max_route_ds_drop is not None and -d > max_route_ds_drop else ""
        )
        print(
            f"{key[0]:28s} {key[1]:5d} {b.score_composed:8.2f} "
            f"{n.score_composed:8.2f} {d:+8.2f}{flag}",
            file=out,
        )
    mean_b = res_b.global_record.score_composed if res_b.global_record else 0.0
    mean_n = res_n.global_record.score_composed if res_n.global_record else 0.0
    drop = mean_b - mean_n
    print(
        f"mean DS: baseline {mean_b:.2f}, new {mean_n:.2f} ({-drop:+.2f}); "
        f"allowed drop {max_ds_drop:g}",
        file=out,
    )
    regress = []
    if drop > max_ds_drop + 1e-9:
        regress.append(f"mean DS dropped by {drop:.2f} > {max_ds_drop:g}")
    if missing:
        regress.append(f"{len(missing)} baseline route(s) missing from {new}")
    if max_route_ds_drop is not None and -worst > max_route_ds_drop + 1e-9:
        regress.append(f"a route's DS dropped by {-worst:.2f} > {max_route_ds_drop:g}")
    if regress:
        print("REGRESSION: " + "; ".join(regress), file=out)
        return 1
    print("OK: no regression", file=out)
    return 0
