"""Model specifications measured here: parameters, checkpoint size, peak memory and
CPU inference latency at batch 1 (the paper's "Model Specifications" table).

Each model is measured in a fresh subprocess so its peak resident memory is its
own (``ru_maxrss`` of the child, minus the interpreter + torch baseline measured
the same way). Latency: median of ``--runs`` timed ``forward`` calls under
``torch.inference_mode`` after ``--warmup`` calls, on ``--threads`` CPU threads.

    python bench/model_speed.py                 # every model, the paper preset
    python bench/model_speed.py --preset cpu --models x13 s13
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

# The paper's table (trainable parameters).
PAPER_PARAMS = {
    "cilrs": 12_693_331,
    "aim": 21_470_722,
    "lf": 32_644_098,
    "gf": 40_919_554,
    "tf": 66_293_634,
    "x13": 20_985_934,
}
ORDER = ("cilrs", "aim", "lf", "gf", "tf", "s13", "x13")


def example_batch(config, batch_size: int = 1) -> dict:
    """A synthetic input batch with every key the contract defines (shapes only)."""
    import torch

    g = torch.Generator().manual_seed(0)
    s = int(getattr(config, "image_size", 256))
    lidar = int(getattr(config, "lidar_size", 256))
    b = batch_size
    return {
        "rgb": torch.rand(b, 3, s, s, generator=g) * 255.0,
        "depth": torch.rand(b, 1, s, s, generator=g) * 60.0 + 1.0,
        "seg": torch.randint(0, 23, (b, s, s), generator=g),
        "lidar": torch.rand(b, 2, lidar, lidar, generator=g),
        "speed": torch.full((b, 1), 4.0),
        "target_point": torch.tensor([[2.0, 20.0]]).repeat(b, 1),
        "command": torch.full((b,), 3, dtype=torch.long),
        "waypoints": torch.zeros(b, 4, 2),
        "steer": torch.zeros(b),
        "throttle": torch.zeros(b),
        "brake": torch.zeros(b),
        "red_light": torch.zeros(b),
        "stop_sign": torch.zeros(b),
    }


def _rss_mb() -> float:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def measure_one(name: str, preset: str, runs: int, warmup: int, threads: int) -> dict:
    """Measure one model in this process (called in the child)."""
    import torch

    torch.set_num_threads(threads)
    base = _rss_mb()
    from policy.models import build_model, count_parameters

    model = build_model(name, preset=preset).eval()
    batch = example_batch(model.config, 1)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "model.pth"
        torch.save(model.state_dict(), path)
        ckpt_mb = path.stat().st_size / 1e6
    times = []
    with torch.inference_mode():
        for i in range(warmup + runs):
            t0 = time.perf_counter()
            model(batch)
            if i >= warmup:
                times.append(time.perf_counter() - t0)
    times.sort()
    return {
        "model": name,
        "params": count_parameters(model),
        "ckpt_mb": ckpt_mb,
        "peak_mb": _rss_mb() - base,
        "latency_ms": 1000.0 * times[len(times) // 2],
        "latency_p90_ms": 1000.0 * times[min(len(times) - 1, int(0.9 * len(times)))],
        "image_size": int(getattr(model.config, "image_size", 256)),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", nargs="*", default=list(ORDER))
    parser.add_argument("--preset", default="paper", choices=("paper", "cpu"))
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--warmup", type=int, default=2)
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--child", help=argparse.SUPPRESS)
    parser.add_argument("--json", help="also write the rows to this JSON file")
    a = parser.parse_args()
    if a.child:
        row = measure_one(a.child, a.preset, a.runs, a.warmup, a.threads)
        print("ROW " + json.dumps(row))
        return 0
    rows = []
    for name in a.models:
        cmd = [sys.executable, __file__, "--child", name, "--preset", a.preset]
        cmd += ["--runs", str(a.runs), "--warmup", str(a.warmup)]
        cmd += ["--threads", str(a.threads)]
        out = subprocess.run(cmd, capture_output=True, text=True)
        line = [x for x in out.stdout.splitlines() if x.startswith("ROW ")]
        if out.returncode or not line:
            print(f"{name}: failed: {out.stderr.strip().splitlines()[-1:]}")
            continue
        rows.append(json.loads(line[-1][4:]))
    print(
        f"\nModel specifications ({a.preset} preset, batch 1, {a.threads} CPU "
        f"thread(s), median of {a.runs})"
    )
    head = f"{'model':6} {'params':>12} {'paper':>12} {'diff %':>7} "
    head += f"{'ckpt MB':>8} {'peak MB':>8} {'input':>6} {'ms':>8} {'fps':>6}"
    print(head)
    for r in rows:
        paper = PAPER_PARAMS.get(r["model"])
        diff = f"{100.0 * (r['params'] - paper) / paper:+.2f}" if paper else "-"
        print(
            f"{r['model']:6} {r['params']:>12,} {paper or 0:>12,} {diff:>7} "
            f"{r['ckpt_mb']:>8.1f} {r['peak_mb']:>8.0f} {r['image_size']:>6} "
            f"{r['latency_ms']:>8.1f} {1000.0 / r['latency_ms']:>6.1f}"
        )
    if a.json:
        Path(a.json).write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
