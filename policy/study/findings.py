"""The paper's seven concluding findings, each judged on the study's numbers.

A finding is a set of comparisons ``a > b`` of two cells' means. Each comparison
is decided with the cells' intervals (mean ± std over runs; task-wise: the std
the table reports):

* "holds" when ``a - s_a > b + s_b`` (the intervals do not overlap, a above);
* "does not hold" when ``b - s_b > a + s_a``;
* "inconclusive" when the intervals overlap, when a cell has fewer than two runs
  (no interval), or when a cell was not run (a comparator).

A finding holds when every comparison holds, does not hold when any does not
hold, and is inconclusive otherwise. The parts of a finding that are not
measurable here (the paper's explanations, e.g. "thanks to the SDC") are not
judged; each finding lists what was compared.
"""

from __future__ import annotations

from typing import Any

from policy.study.presets import ABLATION_POLICIES, MODELS, SCENARIOS

HOLDS, FAILS, OPEN = "holds", "does not hold", "inconclusive"
FUSION = ("lf", "gf", "tf")

TEXTS = (
    "All models suffer in adversarial situations and various weather conditions "
    "(except the AIM model in the AW-A scenario).",
    "Our model (x13) achieves the highest driving score (DS) in every scenario.",
    "x13 keeps the RC / IP trade-off and is more efficient: fewer trainable "
    "parameters than the runner-up of each scenario.",
    "AIM has the highest RC but not the highest DS (many infractions).",
    "The fusion-based models (LF, GF, TF) are too careful to drive: low RC.",
    "Ablation: SDC mapping and the multi-agent control policy improve drivability "
    "(one_of beats No SDC, MLP, PID and Both in 1W-N and 1W-A).",
    "Task-wise: x13 is better in waypoint, traffic-light and stop-sign prediction "
    "and loses in segmentation (to DeepLabV3+) and control estimation (to CILRS).",
)


def compare(a: tuple, b: tuple, what: str) -> dict[str, Any]:
    """Judge ``a > b``; a, b = (mean, std, runs) or None (not run)."""
    item = {"claim": what, "a": a, "b": b}
    if a is None or b is None:
        return {**item, "verdict": OPEN, "why": "a cell was not run"}
    (ma, sa, na), (mb, sb, nb) = a, b
    if min(na, nb) < 2:
        return {**item, "verdict": OPEN, "why": "fewer than 2 runs: no interval"}
    if ma - sa > mb + sb:
        return {**item, "verdict": HOLDS}
    if mb - sb > ma + sa:
        return {**item, "verdict": FAILS}
    return {**item, "verdict": OPEN, "why": "intervals overlap"}


def overall(items: list[dict]) -> str:
    """Holds if all hold; does not hold if any does not; else inconclusive."""
    v = [i["verdict"] for i in items]
    if v and all(x == HOLDS for x in v):
        return HOLDS
    if FAILS in v:
        return FAILS
    return OPEN


def _ds(study, sc, m):
    c = study["driving"][sc][m]
    return (c["ds"], c["ds_std"], c["runs"])


def _rc(study, sc, m):
    c = study["driving"][sc][m]
    return (c["rc"], c["rc_std"], c["runs"])


def _ab(study, sc, p):
    c = study["ablation"][sc][p]
    return (c["ds"], c["ds_std"], c["runs"])


def _tw(study, sc, m, metric, lower_better=False):
    c = study["taskwise"][sc].get(m, {})
    if metric not in c:
        return None
    mean, std = c[metric]
    runs = c["runs"] if c.get("std_over") == "runs" else 2  # frame std: an interval
    return (-mean if lower_better else mean, std, runs)


def findings(study: dict) -> list[dict[str, Any]]:
    """The seven findings with their comparisons and verdicts."""
    out = []
    # 1: normal > adversarial, 1W > AW (AIM in AW-A excepted)
    items = []
    for m in MODELS:
        items.append(compare(_ds(study, "1W-N", m), _ds(study, "1W-A", m),
                             f"{m}: DS 1W-N > 1W-A"))  # fmt: skip
        items.append(compare(_ds(study, "AW-N", m), _ds(study, "AW-A", m),
                             f"{m}: DS AW-N > AW-A"))  # fmt: skip
        items.append(compare(_ds(study, "1W-N", m), _ds(study, "AW-N", m),
                             f"{m}: DS 1W-N > AW-N"))  # fmt: skip
        if m != "aim":
            items.append(compare(_ds(study, "1W-A", m), _ds(study, "AW-A", m),
                                 f"{m}: DS 1W-A > AW-A"))  # fmt: skip
    out.append(items)
    # 2: x13 highest DS
    out.append([compare(_ds(study, sc, "x13"), _ds(study, sc, m),
                        f"{sc}: DS x13 > {m}")
                for sc in SCENARIOS for m in MODELS if m != "x13"])  # fmt: skip
    # 3: fewer parameters than the runner-up (by mean DS) of each scenario
    items = []
    for sc in SCENARIOS:
        others = [m for m in MODELS if m not in ("x13", "s13")]
        ranked = sorted(others, key=lambda m: -study["driving"][sc][m]["ds"])
        ru = ranked[0]
        px, pr = study["models"]["x13"]["params"], study["models"][ru]["params"]
        items.append({"claim": f"{sc}: params x13 < runner-up {ru}", "a": px,
                      "b": pr, "verdict": HOLDS if px < pr else FAILS})  # fmt: skip
    out.append(items)
    # 4: AIM highest RC, not the highest DS
    items = []
    for sc in SCENARIOS:
        for m in MODELS:
            if m != "aim":
                items.append(compare(_rc(study, sc, "aim"), _rc(study, sc, m),
                                     f"{sc}: RC aim > {m}"))  # fmt: skip
        best = max((m for m in MODELS if m != "aim"),
                   key=lambda m: study["driving"][sc][m]["ds"])  # fmt: skip
        items.append(compare(_ds(study, sc, best), _ds(study, sc, "aim"),
                             f"{sc}: DS {best} > aim"))  # fmt: skip
    out.append(items)
    # 5: fusion models' RC below AIM's and x13's
    refs = ("aim", "x13")
    out.append([compare(_rc(study, sc, ref), _rc(study, sc, f),
                        f"{sc}: RC {ref} > {f}")
                for sc in SCENARIOS for f in FUSION for ref in refs])  # fmt: skip
    # 6: ablation
    out.append([compare(_ab(study, sc, "one_of"), _ab(study, sc, p),
                        f"{sc}: DS one_of > {p}")
                for sc in ("1W-N", "1W-A")
                for p in ("s13", *ABLATION_POLICIES)])  # fmt: skip
    # 7: task-wise
    items = []
    for sc in SCENARIOS:
        for m in ("aim", "lf", "gf", "tf"):
            items.append(compare(_tw(study, sc, "x13", "wp_mae", True),
                                 _tw(study, sc, m, "wp_mae", True),
                                 f"{sc}: waypoint MAE x13 < {m}"))  # fmt: skip
        for k in ("redl_acc", "stops_acc"):
            items.append(compare(_tw(study, sc, "x13", k),
                                 _tw(study, sc, "efficientnet_b7", k),
                                 f"{sc}: {k} x13 > EfficientNet-B7"))  # fmt: skip
        items.append(compare(_tw(study, sc, "deeplabv3plus", "seg_iou"),
                             _tw(study, sc, "x13", "seg_iou"),
                             f"{sc}: seg IoU DeepLabV3+ > x13"))  # fmt: skip
        for k in ("steer_mae", "throttle_mae"):
            items.append(compare(_tw(study, sc, "cilrs", k, True),
                                 _tw(study, sc, "x13", k, True),
                                 f"{sc}: {k} CILRS < x13"))  # fmt: skip
    out.append(items)
    return [
        {
            "n": i + 1,
            "finding": TEXTS[i],
            "verdict": overall(items),
            "counts": {
                v: sum(1 for x in items if x["verdict"] == v)
                for v in (HOLDS, FAILS, OPEN)
            },
            "comparisons": items,
        }  # fmt: skip
        for i, items in enumerate(out)
    ]


def _num(x) -> str:
    if x is None:
        return "not run"
    if isinstance(x, (tuple, list)):
        m, s, n = x
        return f"{abs(m):.3f} ± {s:.3f} (n={n})"
    return f"{x:,}" if isinstance(x, int) else f"{x:.3f}"


def findings_markdown(study: dict) -> str:
    """findings.md: each finding, its verdict and the numbers behind it."""
    lines = [f"# The paper's seven findings in mjtown ({study['preset']} preset)", "",
             "Verdicts: holds / does not hold / inconclusive (intervals mean ± std "
             "overlap, fewer than 2 runs, or a cell not run).", ""]  # fmt: skip
    if study["reductions"]:
        lines += ["Reductions of this preset:", ""]
        lines += [f"- {r}" for r in study["reductions"]] + [""]
    for f in study["findings"]:
        c = f["counts"]
        lines += [f"## {f['n']}. {f['finding']}", "",
                  f"**Verdict: {f['verdict']}** ({c[HOLDS]} comparisons hold, "
                  f"{c[FAILS]} do not, {c[OPEN]} inconclusive)", ""]  # fmt: skip
        for it in f["comparisons"]:
            why = f" — {it['why']}" if it.get("why") else ""
            lines.append(f"- {it['claim']}: {_num(it['a'])} vs {_num(it['b'])}: "
                         f"{it['verdict']}{why}")  # fmt: skip
        lines.append("")
    return "\n".join(lines)
