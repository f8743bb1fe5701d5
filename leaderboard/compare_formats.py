"""The reports of ``leaderboard compare``: text, Markdown, JSON and JUnit XML.

``render(comparison, fmt)`` gives one of ``FORMATS``: ``text`` for a terminal,
``markdown`` for a CI job summary (GitHub's ``$GITHUB_STEP_SUMMARY``), ``json``
(``Comparison.to_json``) and ``junit`` for CI dashboards (a test case for the
mean-DS gate, one for missing routes and one per paired route).
"""

from __future__ import annotations

import json
from xml.etree import ElementTree as ET

from leaderboard.compare import FORMATS, Comparison, Key


def verdict(c: Comparison) -> str:
    """The one-line outcome: "OK: ..." or "REGRESSION: <failures>"."""
    if c.passed:
        return "OK: no regression"
    return "REGRESSION: " + "; ".join(c.failures)


def _summary_line(c: Comparison) -> str:
    sig = "significant" if c.significant else "not significant"
    return (
        f"mean DS over {len(c.pairs)} paired route(s): baseline {c.mean_base:.2f}, "
        f"new {c.mean_new:.2f}, diff {c.mean_diff:+.2f} "
        f"({100 * c.confidence:g}% bootstrap interval {c.ci[0]:+.2f} .. "
        f"{c.ci[1]:+.2f}, {sig}); allowed drop {c.max_ds_drop:g}"
    )


def _route_label(key: Key) -> str:
    rid, cond, rep = key
    return f"{rid} c{cond} r{rep}"


def format_text(c: Comparison) -> str:
    """A terminal report."""
    out = [f"{'route':36s} {'base DS':>8s} {'new DS':>8s} {'diff':>8s}"]
    for p in c.pairs:
        flag = "  <-" if c.route_failed(p) else ""
        out.append(
            f"{_route_label(p.key):36s} {p.base.score_composed:8.2f} "
            f"{p.new.score_composed:8.2f} {p.diff:+8.2f}{flag}"
        )
    for k in c.missing:
        out.append(f"{_route_label(k):36s} {'':8s} {'-':>8s}  missing")
    out.append("")
    out.append(
        f"{'infraction':22s} {'base/km':>9s} {'new/km':>9s} {'delta':>9s} "
        f"{'base/rt':>8s} {'new/rt':>8s} {'delta':>8s}"
    )
    for k, v in c.infractions.items():
        out.append(
            f"{k:22s} {v['base_km']:9.3f} {v['new_km']:9.3f} {v['delta_km']:+9.3f} "
            f"{v['base_route']:8.3f} {v['new_route']:8.3f} {v['delta_route']:+8.3f}"
        )
    out.append(f"(per km: {c.per_km_rule}; per route: mean count over the pairs)")
    out.append("")
    out.extend(f"note: {n}" for n in c.notes)
    out.append(_summary_line(c))
    out.append(verdict(c))
    return "\n".join(out) + "\n"


def format_markdown(c: Comparison) -> str:
    """A GitHub-flavoured Markdown report (for a CI job summary)."""
    head = "PASS" if c.passed else "FAIL"
    out = [f"## leaderboard compare: {head}", ""]
    out.append(f"`{c.new_path}` vs baseline `{c.base_path}`")
    out.append("")
    level = f"{100 * c.confidence:g}%"
    out.append(f"| | baseline | new | diff | {level} interval | allowed drop |")
    out.append("| --- | ---: | ---: | ---: | ---: | ---: |")
    out.append(
        f"| mean DS ({len(c.pairs)} routes) | {c.mean_base:.2f} | {c.mean_new:.2f} "
        f"| {c.mean_diff:+.2f} | {c.ci[0]:+.2f} .. {c.ci[1]:+.2f} "
        f"| {c.max_ds_drop:g} |"
    )
    out.append("")
    out.append(f"**{verdict(c)}**")
    out.append("")
    for n in c.notes:
        out.append(f"> note: {n}")
    if c.notes:
        out.append("")
    out.append(
        "| infraction | base /km | new /km | delta /km | base /route | new /route "
        "| delta /route |"
    )
    out.append("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for k, v in c.infractions.items():
        out.append(
            f"| {k} | {v['base_km']:.3f} | {v['new_km']:.3f} | {v['delta_km']:+.3f} "
            f"| {v['base_route']:.3f} | {v['new_route']:.3f} "
            f"| {v['delta_route']:+.3f} |"
        )
    out.append("")
    out.append("| route | condition | repetition | base DS | new DS | diff | status |")
    out.append("| --- | ---: | ---: | ---: | ---: | ---: | --- |")
    for p in c.pairs:
        st = p.new.status.value
        if p.base.status != p.new.status:
            st = f"{p.base.status.value} -> {st}"
        out.append(
            f"| {p.key[0]} | {p.key[1]} | {p.key[2]} | {p.base.score_composed:.2f} "
            f"| {p.new.score_composed:.2f} | {p.diff:+.2f} | {st} |"
        )
    for k in c.missing:
        out.append(f"| {k[0]} | {k[1]} | {k[2]} | | | | missing |")
    return "\n".join(out) + "\n"


def format_json(c: Comparison) -> str:
    """The comparison as JSON (indent 2, sorted keys)."""
    return json.dumps(c.to_json(), indent=2, sort_keys=True) + "\n"


def format_junit(c: Comparison) -> str:
    """A JUnit XML report: the gate's checks and one test case per route."""
    suite = ET.Element("testsuite", name="leaderboard compare")
    cases = []

    def case(name: str, failure: str | None, out: str) -> None:
        tc = ET.SubElement(suite, "testcase", classname="leaderboard.compare")
        tc.set("name", name)
        if failure is not None:
            ET.SubElement(tc, "failure", message=failure).text = failure
        ET.SubElement(tc, "system-out").text = out
        cases.append(failure is not None)

    drop_fail = next((f for f in c.failures if f.startswith("mean DS")), None)
    case("mean DS", drop_fail, _summary_line(c))
    miss = next((f for f in c.failures if "missing" in f), None)
    case("all baseline routes ran", miss, f"{len(c.missing)} missing")
    for p in c.pairs:
        fail = None
        if c.route_failed(p):
            fail = f"DS dropped by {-p.diff:.2f} > {c.max_route_ds_drop:g}"
        case(
            f"route {_route_label(p.key)}",
            fail,
            f"base {p.base.score_composed:.2f} ({p.base.status.value}), new "
            f"{p.new.score_composed:.2f} ({p.new.status.value}), diff {p.diff:+.2f}",
        )
    suite.set("tests", str(len(cases)))
    suite.set("failures", str(sum(cases)))
    suite.set("errors", "0")
    root = ET.Element("testsuites")
    root.append(suite)
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


_FORMATTERS = {
    "text": format_text,
    "markdown": format_markdown,
    "json": format_json,
    "junit": format_junit,
}


def render(c: Comparison, fmt: str = "text") -> str:
    """The report in one of ``FORMATS``."""
    if fmt not in _FORMATTERS:
        raise ValueError(f"--format: expected one of {list(FORMATS)}: got {fmt!r}")
    return _FORMATTERS[fmt](c)
