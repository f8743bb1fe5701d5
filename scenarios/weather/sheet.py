"""Contact sheet of the 14 CARLA weather presets from one viewpoint, as one PNG.

Usage::

    python -m scenarios.weather.sheet --town Town05 --spawn 7 --out out/weather

writes ``<out>/weather_<town>_<spawn>.png`` (a labelled 4-column grid of the ego
front camera's RGB) and prints per-preset brightness, RMS contrast and the far
(>= 80 m) building-vs-sky contrast.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass
from pathlib import Path

import cv2
import mujoco
import numpy as np

from scenarios.weather import PRESETS, load
from sim.car import Car, CarHandle
from sim.sensors import SensorSuite, mount_sensors
from sim.suites import paper_cameras
from sim.types import Pose2D
from sim.weather import Weather
from sim.weather.render import WeatherState, apply_to_mjcf, apply_to_model
from sim.world import compile_model, load_town_mjcf
from worlds import catalog
from worlds.semantics import SemanticClass

FAR = 80.0  # [m] distance beyond which a building counts as far


@dataclass
class View:
    """One ego camera view under one weather (close it when done)."""

    model: mujoco.MjModel
    data: mujoco.MjData
    suite: SensorSuite
    state: WeatherState
    puddles: int

    def read(self, seed: int = 0) -> dict[str, np.ndarray]:
        """RGB, depth and segmentation at time 0 with the suite seeded ``seed``."""
        self.suite.reset(seed)
        return self.suite.read(0.0)

    def close(self) -> None:
        """Free the renderer."""
        self.suite.close()


def build_view(
    town: str, spawn: int | Pose2D, weather: Weather, width: int = 400,
    height: int = 300, seed: int = 0,
) -> View:  # fmt: skip
    """A town with the ego at a spawn point, its paper cameras, under a weather.

    Follows the integration recipe: ``load_town_mjcf`` -> ``Car`` + ``mount_sensors``
    -> ``apply_to_mjcf`` -> ``compile_model`` -> ``apply_to_model`` -> ``SensorSuite``.
    """
    rm = catalog.load_roadmap(town)
    root = load_town_mjcf(catalog.ensure_built(town))
    car = Car("ego")
    specs = [
        s.__class__(**{**s.__dict__, "width": width, "height": height, "rate_hz": 0.0})
        for s in paper_cameras()
    ]
    mount_sensors(car.mount, specs)
    if isinstance(spawn, Pose2D):
        pose = spawn
    else:
        p = rm.spawn_points[int(spawn) % len(rm.spawn_points)]
        pose = Pose2D(p.x, p.y, p.yaw, p.z)
    car.attach(root, pose)
    puddles = apply_to_mjcf(weather, root, rm, seed=seed)
    model = compile_model(root)
    data = mujoco.MjData(model)
    ego = CarHandle(model, data, "ego")
    ego.set_pose(pose)
    state = apply_to_model(weather, model, data)
    mujoco.mj_forward(model, data)
    suite = SensorSuite(
        model, data, specs, prefix="ego/", exclude_body=ego.chassis_body_id,
        fog=state.fog, rgb_filter=state.rgb_filter(seed),
    )  # fmt: skip
    return View(model, data, suite, state, puddles)


def image_stats(rgb: np.ndarray, depth: np.ndarray, seg: np.ndarray) -> dict:
    """Mean brightness, RMS contrast and far-building visibility of one frame.

    Returns:
        ``brightness`` (mean luma, 0-255), ``contrast`` (luma standard deviation),
        ``far_vis`` (|mean luma of buildings >= 80 m - mean luma of sky| /
        mean luma of sky; NaN without such buildings), ``far_px`` (their count).
    """
    luma = rgb.astype(np.float64) @ np.array([0.299, 0.587, 0.114])
    far = (seg == SemanticClass.BUILDING) & (depth >= FAR) & (depth < 900.0)
    sky = seg == SemanticClass.SKY
    vis = float("nan")
    if far.sum() >= 20 and sky.sum() >= 20:
        s = luma[sky].mean()
        vis = float(abs(luma[far].mean() - s) / max(s, 1.0))
    return {
        "brightness": float(luma.mean()),
        "contrast": float(luma.std()),
        "far_vis": vis,
        "far_px": int(far.sum()),
    }


def _label(img: np.ndarray, text: str) -> np.ndarray:
    out = np.ascontiguousarray(img[..., ::-1])  # BGR for cv2
    cv2.rectangle(out, (0, 0), (8 + 9 * len(text), 22), (0, 0, 0), -1)
    cv2.putText(out, text, (4, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255),
                1, cv2.LINE_AA)  # fmt: skip
    return out


def contact_sheet(images: dict[str, np.ndarray], cols: int = 4) -> np.ndarray:
    """Labelled grid (BGR uint8) of same-size RGB images, in dict order."""
    tiles = [_label(im, name) for name, im in images.items()]
    h, w = tiles[0].shape[:2]
    rows = -(-len(tiles) // cols)
    sheet = np.zeros((rows * h, cols * w, 3), dtype=np.uint8)
    for i, t in enumerate(tiles):
        r, c = divmod(i, cols)
        sheet[r * h : (r + 1) * h, c * w : (c + 1) * w] = t
    return sheet


def main(argv: list[str] | None = None) -> int:
    """Render the presets and write the contact sheet; print the numbers."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--town", default="Town05")
    ap.add_argument("--spawn", type=int, default=7)
    ap.add_argument("--out", default="out/weather")
    ap.add_argument("--presets", default="all", help="comma-separated names or all")
    ap.add_argument("--width", type=int, default=400)
    ap.add_argument("--height", type=int, default=300)
    args = ap.parse_args(argv)
    names = list(PRESETS) if args.presets == "all" else args.presets.split(",")
    images = {}
    print(f"{'preset':16s} {'bright':>7s} {'contrast':>8s} {'far_vis':>7s} "
          f"{'fog_end':>8s} {'puddles':>7s} {'ms':>6s}")  # fmt: skip
    for name in names:
        w = load(name)
        view = build_view(args.town, args.spawn, w, args.width, args.height)
        try:
            r = view.read()
            t0 = time.perf_counter()
            for _ in range(5):
                view.suite.reset(1)
                view.suite.read(0.0)
            ms = (time.perf_counter() - t0) / 5 * 1e3
        finally:
            view.close()
        st = image_stats(r["rgb"], r["depth"], r["seg"])
        fe = view.state.fog_end if view.state.fog else float("inf")
        print(
            f"{name:16s} {st['brightness']:7.1f} {st['contrast']:8.1f} "
            f"{st['far_vis']:7.3f} {fe:8.0f} {view.puddles:7d} {ms:6.1f}"
        )
        images[name] = r["rgb"]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"weather_{args.town.lower()}_{args.spawn}.png"
    cv2.imwrite(str(path), contact_sheet(images))
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
