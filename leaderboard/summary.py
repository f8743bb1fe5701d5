"""The end-of-run table (the paper's columns) and protocol statistics.

``leaderboard compare`` lives in ``leaderboard.compare``.
"""

from __future__ import annotations

import math
import sys
from collections import defaultdict
from collections.abc import Sequence

import numpy as np

from leaderboard.results import Results, RouteRecord
from leaderboard.scoring import INFRACTION_KEYS, PER_KM_DEFAULT, aggregate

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


def condition_rows(
    records: Sequence[RouteRecord], per_km: str = PER_KM_DEFAULT
) -> list[dict]:
    """Per condition (protocol run): its DS, RC, IP and per-km rates.

    Args:
        records: the run's records.
        per_km: the per-km rule (``scoring.PER_KM_RULES``).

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
        g = aggregate([r.to_score() for r in recs], per_km=per_km)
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
    conds = condition_rows(recs, results.per_km_rule)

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
        f"{results.progress[1]} routes, scoring {results.scoring_version}, per km "
        f"{results.per_km_rule}"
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
