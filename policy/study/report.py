"""The study's report: ``study.json``, the paper's tables (markdown + CSV), plots.

``study.json`` holds every number with where it came from: each driving cell
lists the results JSON of every run and the checkpoint driven; task-wise cells
their taskwise.json and checkpoint. Tables put the paper's own numbers
(``paper_numbers.json``, transcribed from the paper) beside ours:

* ``driving.md|csv``: ``driving[scenario][model]``: DS, DS_std (sample std over
  the runs; 0 with one run), runs, RC, IP and the infractions per km (pedestrian,
  vehicle, other collisions, red light, stop sign, off-road);
* ``ablation.md|csv``: No SDC (s13), one_of (x13), mlp_only, pid_only,
  both_must, expert, under 1W-N and 1W-A;
* ``taskwise.md|csv``: seg IoU, red-light / stop-sign accuracy, waypoint MAE,
  steer / throttle / brake MAE per model and scenario, the task-specific
  comparators (DeepLabV3+, EfficientNet-B7; ``policy.study.comparator_jobs``);
* ``models.md|csv``: parameters, checkpoint size, CPU latency;
* ``plots/ds.png`` (DS per model per scenario, error bars = DS_std, the paper's
  DS as black ticks) and ``plots/rc_ip.png`` (RC against IP).
"""

from __future__ import annotations

import csv
import io
import json
import statistics
from pathlib import Path
from typing import Any

from policy.study import comparator_jobs
from policy.study.presets import ABLATION_POLICIES, MODELS, SCENARIOS, StudyPreset
from sim.fileio import atomic_write

PAPER_FILE = Path(__file__).with_name("paper_numbers.json")
PER_KM = ("collisions_pedestrian", "collisions_vehicle", "collisions_layout",
          "red_light", "stop_infraction", "outside_route_lanes")  # fmt: skip
ROWS = (*MODELS, "expert")
COMPARATORS = {  # the status of a comparator cell whose job has no result
    "deeplabv3plus": "not run: no DeepLabV3+ result in this study",
    "efficientnet_b7": "not run: no EfficientNet-B7 TL/SS result in this study",
}
TASK_METRICS = ("seg_iou", "redl_acc", "stops_acc", "wp_mae", "steer_mae",
                "throttle_mae", "brake_mae")  # fmt: skip


def paper_numbers() -> dict[str, Any]:
    """The paper's tables (``paper_numbers.json``)."""
    return json.loads(PAPER_FILE.read_text(encoding="utf-8"))


def _cell(runs: list[dict]) -> dict[str, Any]:
    ds = [float(r["ds"]) for r in runs]
    rc = [float(r["rc"]) for r in runs]
    ip = [float(r["ip"]) for r in runs]
    n = len(runs)
    out = {
        "ds": statistics.fmean(ds),
        "ds_std": statistics.stdev(ds) if n > 1 else 0.0,
        "runs": n,
        "rc": statistics.fmean(rc),
        "rc_std": statistics.stdev(rc) if n > 1 else 0.0,
        "ip": statistics.fmean(ip),
        "ip_std": statistics.stdev(ip) if n > 1 else 0.0,
    }
    for k in PER_KM:
        out[k] = statistics.fmean(float(r["per_km"].get(k, 0.0)) for r in runs)
    out["ds_runs"] = ds
    out["sources"] = [r["results"] for r in runs]
    out["checkpoint"] = runs[0].get("checkpoint")
    return out


def _runs(results: dict[str, dict], prefix: str) -> list[dict]:
    keys = sorted((k for k in results if k.startswith(prefix)),
                  key=lambda k: int(k.rsplit("-", 1)[1]))  # fmt: skip
    return [results[k] for k in keys]


def build(
    preset: StudyPreset, results: dict[str, dict], hashes: dict[str, str]
) -> dict[str, Any]:
    """The study.json content from the job results."""
    driving: dict[str, dict] = {}
    ablation: dict[str, dict] = {}
    taskwise: dict[str, dict] = {}
    for sc in SCENARIOS:
        ds = sc[:2]
        driving[sc] = {m: _cell(_runs(results, f"eval-{m}-{ds}-{sc}-")) for m in MODELS}
        driving[sc]["expert"] = _cell(_runs(results, f"eval-expert-{sc}-"))
        if ds == "1W":
            ab = {"s13": driving[sc]["s13"], "one_of": driving[sc]["x13"]}
            for pol in ABLATION_POLICIES:
                ab[pol] = _cell(_runs(results, f"ablation-x13-{pol}-{sc}-"))
            ab["expert"] = driving[sc]["expert"]
            ablation[sc] = ab
        taskwise[sc] = {}
        for m in MODELS:
            r = results[f"taskwise-{m}-{sc}"]
            taskwise[sc][m] = {
                **{k: [r["mean"][k], r["std"].get(k, 0.0)] for k in r["mean"]},
                "runs": r["runs"], "std_over": r["std_over"],
                "source": r["taskwise"], "checkpoint": r["checkpoint"],
            }  # fmt: skip
        for c, why in COMPARATORS.items():
            r = results.get(f"taskwise-{c}-{sc}")
            if r is None:
                taskwise[sc][c] = {"status": why}
                continue
            taskwise[sc][c] = {
                **{k: [r["mean"][k], r["std"].get(k, 0.0)] for k in r["mean"]},
                "runs": r["runs"], "std_over": r["std_over"],
                "source": r["taskwise"], "checkpoint": r["checkpoint"],
            }  # fmt: skip
    specs = results["specs"]
    return {
        "format": 1,
        "preset": preset.name,
        "preset_config": preset.to_dict(),
        "reductions": list(preset.reductions),
        "driving": driving,
        "ablation": ablation,
        "taskwise": taskwise,
        "comparators": {
            "models": {
                "deeplabv3plus": "DeepLabV3+, dilated ResNet-34 (27.2 M)",
                "efficientnet_b7": "EfficientNet-B7, 2-way head (63.8 M)",
            },
            "settings": comparator_jobs.SETTINGS[preset.name],
            "reduction": comparator_jobs.REDUCTIONS[preset.name],
        },  # fmt: skip
        "models": specs["models"],
        "models_note": specs["memory"],
        "training": {
            k[len("train-") :]: v for k, v in results.items() if k.startswith("train-")
        },  # fmt: skip
        "data": {
            k: v for k, v in results.items() if k.startswith(("collect-", "drive-"))
        },
        "jobs": hashes,
        "paper": paper_numbers(),
    }


# ---------------------------------------------------------------------- tables
def _f(x, nd=3) -> str:
    return "" if x is None else f"{float(x):.{nd}f}"


def _write(path: Path, text: str) -> Path:
    return atomic_write(path, text)


def _csv(path: Path, rows: list[list]) -> Path:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    return _write(path, buf.getvalue())


def _drive_tables(study: dict, table: str, rows: tuple, out: Path) -> list[Path]:
    paper = study["paper"]["driving" if table == "driving" else "ablation"]
    head = ["scenario", "row", "DS", "DS_std", "runs", "RC", "IP", *PER_KM,
            "paper_DS", "paper_DS_std", "paper_RC", "paper_IP"]  # fmt: skip
    csv_rows = [head]
    md = [f"# {table} (ours | paper)", "",
          "| scenario | row | DS ± std (runs) | RC | IP | ped/km | veh/km | other/km "
          "| red/km | stop/km | offroad/km | paper DS ± std | paper RC | paper IP |",
          "|" + "---|" * 14]  # fmt: skip
    for sc, cells in study[table].items():
        for row in rows:
            if row not in cells:
                continue
            c, p = cells[row], paper.get(sc, {}).get(row, {})
            csv_rows.append([sc, row, _f(c["ds"]), _f(c["ds_std"]), c["runs"],
                             _f(c["rc"]), _f(c["ip"]), *(_f(c[k]) for k in PER_KM),
                             _f(p.get("ds")), _f(p.get("ds_std")), _f(p.get("rc")),
                             _f(p.get("ip"))])  # fmt: skip
            pd = f"{_f(p.get('ds'))} ± {_f(p.get('ds_std'))}" if p else "—"
            md.append(
                f"| {sc} | {row} | {_f(c['ds'])} ± {_f(c['ds_std'])} ({c['runs']}) | "
                f"{_f(c['rc'])} | {_f(c['ip'])} | "
                + " | ".join(_f(c[k]) for k in PER_KM)
                + f" | {pd} | {_f(p.get('rc')) or '—'} | {_f(p.get('ip')) or '—'} |"
            )
    return [_write(out / f"{table}.md", "\n".join(md) + "\n"),
            _csv(out / f"{table}.csv", csv_rows)]  # fmt: skip


def _taskwise_tables(study: dict, out: Path) -> list[Path]:
    paper = study["paper"]["taskwise"]
    head = ["scenario", "model", *TASK_METRICS,
            *(f"paper_{m}" for m in TASK_METRICS), "status"]  # fmt: skip
    rows = [head]
    md = ["# task-wise (ours; paper in brackets)", "",
          "| scenario | model | " + " | ".join(TASK_METRICS) + " |",
          "|" + "---|" * (2 + len(TASK_METRICS))]  # fmt: skip
    for sc, cells in study["taskwise"].items():
        for model, c in cells.items():
            p = paper.get(sc, {}).get(model, {})
            if "status" in c:
                rows.append([sc, model, *[""] * len(TASK_METRICS),
                             *(_f(p[m][0]) if m in p else "" for m in TASK_METRICS),
                             c["status"]])  # fmt: skip
                vals = [f"{c['status']} [{_f(p[m][0])}]" if m in p else "—"
                        for m in TASK_METRICS]  # fmt: skip
            else:
                rows.append([sc, model, *(_f(c[m][0], 4) if m in c else ""
                                          for m in TASK_METRICS),
                             *(_f(p[m][0]) if m in p else "" for m in TASK_METRICS),
                             "run"])  # fmt: skip
                vals = []
                for m in TASK_METRICS:
                    s = f"{_f(c[m][0], 3)} ± {_f(c[m][1], 3)}" if m in c else "—"
                    if m in p:
                        s += f" [{_f(p[m][0])}]"
                    vals.append(s)
            md.append(f"| {sc} | {model} | " + " | ".join(vals) + " |")
    return [_write(out / "taskwise.md", "\n".join(md) + "\n"),
            _csv(out / "taskwise.csv", rows)]  # fmt: skip


def _model_tables(study: dict, out: Path) -> list[Path]:
    paper = study["paper"]["models"]
    rows = [["model", "params", "size_mb", "latency_ms", "image_size",
             "paper_params", "paper_size_mb", "paper_gpu_mb"]]  # fmt: skip
    md = ["# models (ours at the study's input size; paper beside)", "",
          "| model | params | checkpoint MB | CPU latency ms (batch 1) | input px "
          "| paper params | paper MB | paper GPU MB |", "|" + "---|" * 8]  # fmt: skip
    for m, c in study["models"].items():
        p = paper.get(m, {})
        rows.append([m, c["params"], _f(c["size_mb"]), _f(c["latency_ms"], 1),
                     c["image_size"], p.get("params", ""), p.get("size_mb", ""),
                     p.get("gpu_mb", "")])  # fmt: skip
        md.append(f"| {m} | {c['params']:,} | {_f(c['size_mb'])} | "
                  f"{_f(c['latency_ms'], 1)} | {c['image_size']} | "
                  f"{p.get('params', '—')} | {p.get('size_mb', '—')} | "
                  f"{p.get('gpu_mb', '—')} |")  # fmt: skip
    return [_write(out / "models.md", "\n".join(md) + "\n"),
            _csv(out / "models.csv", rows)]  # fmt: skip


# ---------------------------------------------------------------------- plots
def plots(study: dict, out: Path) -> list[Path]:
    """ds.png and rc_ip.png (matplotlib, Agg); [] if matplotlib is missing."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return []
    out.mkdir(parents=True, exist_ok=True)
    paper = study["paper"]["driving"]
    fig, ax = plt.subplots(figsize=(11, 4.2))
    width = 0.8 / len(ROWS)
    for i, m in enumerate(ROWS):
        xs = [k + (i - len(ROWS) / 2 + 0.5) * width for k in range(len(SCENARIOS))]
        ys = [study["driving"][sc][m]["ds"] for sc in SCENARIOS]
        es = [study["driving"][sc][m]["ds_std"] for sc in SCENARIOS]
        ax.bar(xs, ys, width, yerr=es, capsize=2, label=m)
        pys = [paper[sc].get(m, {}).get("ds") for sc in SCENARIOS]
        for x, py in zip(xs, pys, strict=True):
            if py is not None:
                ax.plot([x - width / 2, x + width / 2], [py, py], "k-", lw=1.5)
    ax.set_xticks(range(len(SCENARIOS)), SCENARIOS)
    ax.set_ylabel("DS [%]")
    ax.set_title(f"Driving score per model ({study['preset']} preset; black: paper)")
    ax.legend(ncol=8, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.08))
    fig.tight_layout()
    p1 = out / "ds.png"
    fig.savefig(p1, dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 5))
    marks = dict(zip(SCENARIOS, "os^D", strict=True))
    for i, m in enumerate(ROWS):
        for sc in SCENARIOS:
            c = study["driving"][sc][m]
            ax.scatter(c["rc"], c["ip"], marker=marks[sc], color=f"C{i}",
                       label=m if sc == SCENARIOS[0] else None)  # fmt: skip
    ax.set_xlabel("RC [%]")
    ax.set_ylabel("IP")
    ax.set_title("RC vs IP (o 1W-N, s 1W-A, ^ AW-N, D AW-A)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    p2 = out / "rc_ip.png"
    fig.savefig(p2, dpi=110)
    plt.close(fig)
    return [p1, p2]


def write_all(
    preset: StudyPreset, out: Path, results: dict[str, dict], hashes: dict[str, str]
) -> list[str]:
    """study.json, the tables, the plots and findings.md under ``out``."""
    from policy.study.findings import findings, findings_markdown

    study = build(preset, results, hashes)
    study["findings"] = findings(study)
    paths = [atomic_write(out / "study.json", json.dumps(study, indent=1) + "\n")]
    paths += _drive_tables(study, "driving", ROWS, out)
    paths += _drive_tables(study, "ablation", ("s13", "one_of", *ABLATION_POLICIES,
                                               "expert"), out)  # fmt: skip
    paths += _taskwise_tables(study, out)
    paths += _model_tables(study, out)
    paths += plots(study, out / "plots")
    paths.append(atomic_write(out / "findings.md", findings_markdown(study)))
    return [str(p) for p in paths]
