"""``leaderboard compare NEW BASE``: a regression gate that knows noise.

Routes of the two results files are paired by (route id, condition, repetition).
The gate reports the mean paired DS difference (new - base) with a seeded
bootstrap confidence interval, resampling routes (a route's conditions and
repetitions stay together, as one cluster), and the change of every infraction
type per km and per route. It fails (exit 1) only when

- the mean DS dropped by more than ``--max-ds-drop`` points **and** the drop is
  significant (the interval lies below 0), or
- a baseline route has no counterpart in the new file (an incomplete run), or
- (opt-in) one route's DS dropped by more than ``--max-route-ds-drop`` points.

So two seeds of the same noisy agent pass, and a real drop fails. With few paired
routes the interval cannot see the noise (one route: a zero-width interval); the
report says so below ``MIN_ROUTES_FOR_NOISE`` pairs.

Formats (``leaderboard.compare_formats``): ``text`` (a terminal), ``markdown`` (a CI
job summary), ``json`` and ``junit`` (CI dashboards: one test case per check and per
route). The command itself (arguments, exit code) is ``leaderboard.compare_cli``.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from leaderboard.results import Results, RouteRecord
from leaderboard.scoring import INFRACTION_KEYS, aggregate

FORMATS = ("text", "markdown", "json", "junit")
DEFAULT_RESAMPLES = 10_000
DEFAULT_SEED = 0
DEFAULT_CONFIDENCE = 0.95
MIN_ROUTES_FOR_NOISE = 5  # fewer paired routes: the interval is not a noise estimate
_CHUNK = 1000  # bootstrap resamples per batch (memory: chunk x routes ints)

Key = tuple[str, int, int]  # (route id, condition, repetition)


@dataclass(frozen=True)
class Pair:
    """One route run in both files.

    Attributes:
        key: (route id, condition, repetition).
        base, new: the two records.
    """

    key: Key
    base: RouteRecord
    new: RouteRecord

    @property
    def diff(self) -> float:
        """New DS - base DS [points]."""
        return self.new.score_composed - self.base.score_composed


@dataclass(frozen=True)
class Comparison:
    """Everything the gate computed (``to_json`` is the ``json`` format).

    Attributes:
        new_path, base_path: the files.
        pairs: the paired routes, in the baseline's index order.
        missing: keys of the baseline without a counterpart in the new file.
        extra: keys of the new file without a counterpart in the baseline.
        mean_diff: mean paired DS difference (new - base) [points].
        ci: ``(low, high)`` bootstrap interval of ``mean_diff`` [points].
        confidence: the interval's level, e.g. 0.95.
        resamples, seed: the bootstrap's.
        mean_base, mean_new: the files' mean DS over the paired routes [points].
        infractions: CARLA key -> {base_km, new_km, delta_km, base_route,
            new_route, delta_route} (per km under ``per_km_rule``; per route over
            the pairs).
        per_km_rule: the rule both files were re-aggregated with (the new file's).
        max_ds_drop, max_route_ds_drop: the thresholds [points].
        failures: one line per failed check (empty: pass).
        notes: remarks (too few routes, different scoring versions, ...).
    """

    new_path: str
    base_path: str
    pairs: tuple[Pair, ...]
    missing: tuple[Key, ...]
    extra: tuple[Key, ...]
    mean_diff: float
    ci: tuple[float, float]
    confidence: float
    resamples: int
    seed: int
    mean_base: float
    mean_new: float
    infractions: Mapping[str, Mapping[str, float]]
    per_km_rule: str
    max_ds_drop: float
    max_route_ds_drop: float | None
    failures: tuple[str, ...] = ()
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def passed(self) -> bool:
        """No check failed."""
        return not self.failures

    @property
    def significant(self) -> bool:
        """The interval excludes 0."""
        return self.ci[1] < 0.0 or self.ci[0] > 0.0

    def route_failed(self, pair: Pair) -> bool:
        """The route's DS dropped beyond ``max_route_ds_drop`` (if set)."""
        m = self.max_route_ds_drop
        return m is not None and -pair.diff > m + 1e-9

    def to_json(self) -> dict:
        """The ``json`` format's dict."""
        return {
            "new": self.new_path,
            "baseline": self.base_path,
            "passed": self.passed,
            "failures": list(self.failures),
            "notes": list(self.notes),
            "mean_ds_diff": self.mean_diff,
            "ci": list(self.ci),
            "confidence": self.confidence,
            "significant": self.significant,
            "resamples": self.resamples,
            "seed": self.seed,
            "max_ds_drop": self.max_ds_drop,
            "max_route_ds_drop": self.max_route_ds_drop,
            "mean_ds_base": self.mean_base,
            "mean_ds_new": self.mean_new,
            "n_pairs": len(self.pairs),
            "n_routes": len({p.key[0] for p in self.pairs}),
            "per_km_rule": self.per_km_rule,
            "infractions": {k: dict(v) for k, v in self.infractions.items()},
            "missing": [list(k) for k in self.missing],
            "extra": [list(k) for k in self.extra],
            "routes": [
                {
                    "route_id": p.key[0],
                    "condition": p.key[1],
                    "repetition": p.key[2],
                    "base_ds": p.base.score_composed,
                    "new_ds": p.new.score_composed,
                    "diff": p.diff,
                    "base_status": p.base.status.value,
                    "new_status": p.new.status.value,
                    "infractions": {
                        k: len(p.new.infractions.get(k, ()))
                        - len(p.base.infractions.get(k, ()))
                        for k in INFRACTION_KEYS
                    },
                }
                for p in self.pairs
            ],
        }


def load(path) -> Results:
    """``Results.load_checked``: a one-line error naming the file."""
    return Results.load_checked(path)


def keyed(records: Sequence[RouteRecord]) -> dict[Key, RouteRecord]:
    """Records by (route id, condition, repetition), in index order.

    Records without ``repetition`` (CARLA's files) number the repeats of a
    (route id, condition) in index order.
    """
    seen: dict[tuple[str, int], int] = defaultdict(int)
    out: dict[Key, RouteRecord] = {}
    for r in sorted(records, key=lambda r: r.index):
        cond = int(r.extra.get("condition", 0))
        rep = r.extra.get("repetition")
        n = seen[r.route_id, cond]
        seen[r.route_id, cond] += 1
        key = (r.route_id, cond, n if rep is None else int(rep))
        out[key] = r
    return out


def bootstrap_ci(
    pairs: Sequence[Pair],
    resamples: int = DEFAULT_RESAMPLES,
    seed: int = DEFAULT_SEED,
    confidence: float = DEFAULT_CONFIDENCE,
) -> tuple[float, float]:
    """Percentile bootstrap interval of the mean paired DS difference [points].

    Routes are the resampling unit: each resample draws as many routes as there
    are, with replacement, and averages the differences of all their pairs.

    Args:
        pairs: the paired routes (at least one).
        resamples: bootstrap resamples.
        seed: the ``np.random.default_rng`` seed.
        confidence: the interval's level in (0, 1).
    """
    if not 0.0 < confidence < 1.0:
        raise ValueError(
            f"--confidence: expected a level in (0, 1): got {confidence!r}; to fix, "
            "pass e.g. 0.95"
        )
    if resamples < 1:
        raise ValueError(f"--resamples: expected >= 1: got {resamples}")
    sums: dict[str, float] = defaultdict(float)
    counts: dict[str, int] = defaultdict(int)
    for p in pairs:
        sums[p.key[0]] += p.diff
        counts[p.key[0]] += 1
    s = np.array(list(sums.values()), dtype=np.float64)
    n = np.array(list(counts.values()), dtype=np.float64)
    rng = np.random.default_rng(seed)
    means = np.empty(resamples, dtype=np.float64)
    for a in range(0, resamples, _CHUNK):
        b = min(a + _CHUNK, resamples)
        idx = rng.integers(0, len(s), size=(b - a, len(s)))
        means[a:b] = s[idx].sum(axis=1) / n[idx].sum(axis=1)
    tail = (1.0 - confidence) / 2.0
    lo, hi = np.quantile(means, [tail, 1.0 - tail])
    return float(lo), float(hi)


def _infractions(pairs: Sequence[Pair], rule: str) -> dict[str, dict[str, float]]:
    base = aggregate([p.base.to_score() for p in pairs], per_km=rule).per_km
    new = aggregate([p.new.to_score() for p in pairs], per_km=rule).per_km
    out = {}
    for k in INFRACTION_KEYS:
        b = sum(len(p.base.infractions.get(k, ())) for p in pairs) / len(pairs)
        n = sum(len(p.new.infractions.get(k, ())) for p in pairs) / len(pairs)
        out[k] = {
            "base_km": base[k],
            "new_km": new[k],
            "delta_km": new[k] - base[k],
            "base_route": b,
            "new_route": n,
            "delta_route": n - b,
        }
    return out


def compare_results(
    new: Results,
    base: Results,
    max_ds_drop: float = 0.0,
    max_route_ds_drop: float | None = None,
    resamples: int = DEFAULT_RESAMPLES,
    seed: int = DEFAULT_SEED,
    confidence: float = DEFAULT_CONFIDENCE,
    paths: tuple[str, str] = ("new", "baseline"),
) -> Comparison:
    """Pair, measure and judge two results (see the module docstring).

    Raises:
        ValueError: no route in common (one line naming both files).
    """
    if not max_ds_drop >= 0:
        raise ValueError(f"--max-ds-drop: expected >= 0 points: got {max_ds_drop!r}")
    kn, kb = keyed(new.records), keyed(base.records)
    pairs = tuple(Pair(k, kb[k], kn[k]) for k in kb if k in kn)
    if not pairs:
        raise ValueError(
            f"compare {paths[0]} {paths[1]}: expected routes in common (route id, "
            f"condition, repetition): got none of {len(kn)} and {len(kb)} records; "
            "to fix, compare runs of the same suite"
        )
    missing = tuple(k for k in kb if k not in kn)
    extra = tuple(k for k in kn if k not in kb)
    diffs = [p.diff for p in pairs]
    mean = math.fsum(diffs) / len(diffs)
    ci = bootstrap_ci(pairs, resamples, seed, confidence)
    rule = new.per_km_rule
    notes = []
    n_routes = len({p.key[0] for p in pairs})
    if n_routes < MIN_ROUTES_FOR_NOISE:
        notes.append(
            f"only {n_routes} paired route(s): the interval cannot measure noise"
        )
    if base.per_km_rule != rule:
        notes.append(f"baseline re-aggregated per km with the new file's rule {rule}")
    if new.scoring_version != base.scoring_version:
        notes.append(
            f"scoring versions differ: new {new.scoring_version or '-'}, baseline "
            f"{base.scoring_version or '-'}"
        )
    failures = []
    drop = -mean
    if drop > max_ds_drop + 1e-9 and ci[1] < 0.0:
        failures.append(
            f"mean DS dropped by {drop:.2f} > {max_ds_drop:g} and significantly "
            f"({100 * confidence:g}% interval {ci[0]:+.2f} .. {ci[1]:+.2f})"
        )
    if missing:
        failures.append(f"{len(missing)} baseline route(s) missing from {paths[0]}")
    if max_route_ds_drop is not None:
        worst = min(diffs)
        if -worst > max_route_ds_drop + 1e-9:
            failures.append(
                f"a route's DS dropped by {-worst:.2f} > {max_route_ds_drop:g}"
            )
    return Comparison(
        new_path=paths[0],
        base_path=paths[1],
        pairs=pairs,
        missing=missing,
        extra=extra,
        mean_diff=mean,
        ci=ci,
        confidence=confidence,
        resamples=resamples,
        seed=seed,
        mean_base=math.fsum(p.base.score_composed for p in pairs) / len(pairs),
        mean_new=math.fsum(p.new.score_composed for p in pairs) / len(pairs),
        infractions=_infractions(pairs, rule),
        per_km_rule=rule,
        max_ds_drop=max_ds_drop,
        max_route_ds_drop=max_route_ds_drop,
        failures=tuple(failures),
        notes=tuple(notes),
    )
