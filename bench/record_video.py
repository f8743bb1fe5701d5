"""Recording speed: the ``--record`` video writer and what recording costs a run.

1. ``VideoWriter``: frames per second written (wall and CPU, ffmpeg's included) for
   880x240 frames like the recorder's (a moving crop of a Town05 map, so the
   encoder sees real content), H.264 through ffmpeg and OpenCV's mp4v, and the
   bytes per frame of each;
2. the per-route map set-up of ``RouteVideo`` (a Town05 route's TopDown base with
   buildings and props) [ms];
3. ``leaderboard run --routes smoke --agent constant`` with and without
   ``--record``: wall and CPU seconds (children included).

    python bench/record_video.py [--frames 600] [--no-run]
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from leaderboard import topdown, video  # noqa: E402


def _cpu() -> float:
    s, c = (
        resource.getrusage(resource.RUSAGE_SELF),
        resource.getrusage(resource.RUSAGE_CHILDREN),
    )
    return s.ru_utime + s.ru_stime + c.ru_utime + c.ru_stime


def frames(n: int) -> list[np.ndarray]:
    from scenarios.routes import planner

    rm = planner.road_map_for("Town05")
    st = topdown.statics_for_town("Town05")
    x0, y0, x1, y1 = rm.bounds
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    view = (cx - 200, cy - 100, cx + 200, cy + 100)
    td = topdown.TopDown(rm, view, size=2400, margin=0.0, statics=st)
    out = []
    for k in range(n):  # a crop moving 2 px per frame right and down
        u, v = (2 * k) % (td.w - 880), (2 * k) % (td.h - 240)
        f = np.ascontiguousarray(td.base[v : v + 240, u : u + 880])
        out.append(np.pad(f, ((0, 240 - f.shape[0]), (0, 880 - f.shape[1]), (0, 0))))
    return out


def bench_writer(imgs, h264: bool) -> None:
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "v.mp4"
        c0, t0 = _cpu(), time.perf_counter()
        w = video.VideoWriter(p, 10.0, h264=h264)
        for f in imgs:
            w.write(f)
        w.close()
        wall, cpu = time.perf_counter() - t0, _cpu() - c0
        size = p.stat().st_size
    n = len(imgs)
    print(
        f"writer {w.codec:5s}: {n / wall:7.1f} frames/s wall, {n / cpu:7.1f} "
        f"frames/s CPU, {size / n / 1024:6.1f} KiB/frame ({n} frames 880x240)"
    )


def bench_setup() -> None:
    from leaderboard.jobs import load_suite
    from scenarios.routes import planner

    rm = planner.road_map_for("Town05")
    st = topdown.statics_for_town("Town05")
    route = planner.plan_route(load_suite("town05_long").routes[0])
    t0 = time.perf_counter()
    b = topdown.route_bounds(route.points, video.MAP_SPAN)
    ppm = video.PANEL_H / video.MAP_SPAN
    size = int(round(max(b[2] - b[0], b[3] - b[1]) * ppm))
    td = topdown.TopDown(rm, b, size=size, margin=0.0, statics=st)
    td.route(td.base, route.points[:, :2])
    ms = (time.perf_counter() - t0) * 1e3
    print(f"route map set-up: {ms:.0f} ms (Town05 route 0, {td.w}x{td.h} px)")


def bench_run() -> None:
    env = dict(os.environ, MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
    for record in (False, True):
        with tempfile.TemporaryDirectory() as d:
            cmd = [
                sys.executable, "-m", "leaderboard", "run", "--routes", "smoke",
                "--agent", "constant", "--checkpoint", f"{d}/r.json", "-q",
            ]  # fmt: skip
            if record:
                cmd += ["--record", f"{d}/rec"]
            c0, t0 = _cpu(), time.perf_counter()
            subprocess.run(cmd, cwd=ROOT, env=env, check=True, capture_output=True)
            wall, cpu = time.perf_counter() - t0, _cpu() - c0
        tag = "with --record" if record else "no recording "
        print(f"smoke run {tag}: {wall:6.2f} s wall, {cpu:6.2f} s CPU")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=600)
    ap.add_argument("--no-run", action="store_true", help="skip the smoke runs")
    a = ap.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    imgs = frames(a.frames)
    if video.h264_encoder() is not None:
        bench_writer(imgs, True)
    else:
        print("writer h264 : no ffmpeg with an H.264 encoder (pip install '.[video]')")
    bench_writer(imgs, False)
    bench_setup()
    if not a.no_run:
        bench_run()
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
