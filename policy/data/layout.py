"""The on-disk layout of ``policy collect`` (the paper code's): paths, names, keys.

::

    <out>/
      collect_config.json               the CollectorAgent's config (written by the CLI)
      collect_results.json              leaderboard checkpoint: one record per route run
      <Town>_<set>/                     e.g. Town01_tiny (set from the routes file name)
        <stem>_route<id>_rep<r>/        e.g. town01_tiny_route3_rep0
          rgb_front/%04d.png            400x300 RGB (PNG stores it as usual, BGR-free)
          depth_front/%04d.png          CARLA depth: (R + 256 G + 65536 B) / (2^24 - 1)
                                        x 1000 m (``sim.sensors.carla_depth_encode``)
          seg_front/%04d.png            400x300 single-channel uint8 class ids 0..22
          lidar/%04d.npy                (N, 4) float32: x forward, y left, z up [m] in
                                        the LiDAR frame (mounted at (1.3, 0, 2.5) m on
                                        the ego, yaw 0), 4th column the class id
          measurements/%04d.json        MEASUREMENT_KEYS (+ EXTRA_KEYS)
          done.json                     written atomically at the route's end

One frame per 10 simulator ticks (20 Hz -> 2 Hz, 0.5 s apart), numbered from 0000.
A route folder without ``done.json`` is half-written: collection removes it and
runs the route again; the dataset ignores it.

Frames of the measurements (the paper's / TF's, ``policy.data.geometry``): ``x``,
``y`` are the GNSS position in TF's metric frame (x = latitude x 111324.6 m, north;
y = longitude x 111319.5 m, east), ``theta`` the compass [rad] (0 north, pi/2 east:
the heading measured from +x towards +y in that frame). ``x_command``/``y_command``
(far node) and ``near_node_*``/``far_node_*`` are in the same frame.
"""

from __future__ import annotations

import re
from pathlib import Path

SUBDIRS: dict[str, str] = {
    "rgb": "rgb_front",
    "depth": "depth_front",
    "seg": "seg_front",
    "lidar": "lidar",
    "measurements": "measurements",
}
EXT: dict[str, str] = {
    "rgb": ".png",
    "depth": ".png",
    "seg": ".png",
    "lidar": ".npy",
    "measurements": ".json",
}
DONE_FILE = "done.json"
RESULTS_FILE = "collect_results.json"
CONFIG_FILE = "collect_config.json"
FRAME_EVERY = 10  # simulator ticks per saved frame (20 Hz -> 2 Hz)
FRAME_DT = 0.5  # [s] between saved frames

# The measurement keys of the paper's and TransFuser's data recorder (base_agent.py).
MEASUREMENT_KEYS: tuple[str, ...] = (
    "x",
    "y",
    "theta",
    "speed",
    "target_speed",
    "x_command",
    "y_command",
    "command",
    "steer",
    "throttle",
    "brake",
    "weather",
    "weather_id",
    "near_node_x",
    "near_node_y",
    "far_node_x",
    "far_node_y",
    "is_vehicle_present",
    "is_pedestrian_present",
    "is_red_light_present",
    "is_stop_sign_present",
    "should_slow",
    "should_brake",
    "angle",
    "angle_unnorm",
    "angle_far_unnorm",
)
# mjtown's additions: where and when, and the ground-truth world pose.
EXTRA_KEYS: tuple[str, ...] = (
    "town",
    "route_id",
    "routes_file",
    "repetition",
    "frame",
    "tick",
    "t",
    "gt_x",
    "gt_y",
    "gt_z",
    "gt_yaw",
    "gt_speed",
    "near_command",
    "far_command",
    "expert_command",
    "creeping",
)
DONE_KEYS: tuple[str, ...] = (
    "frames",
    "ticks",
    "seed",
    "status",
    "end",
    "town",
    "route_id",
    "routes_file",
    "repetition",
    "weather",
)


def set_name(routes_file: str, town: str) -> str:
    """The ``<Town>_<set>`` folder of a routes file.

    ``town01_tiny`` in Town01 -> ``Town01_tiny``; a stem that does not start with
    the town (``smoke``) is the set itself: ``Tiny_smoke``.

    Args:
        routes_file: the routes file name or path (its stem is used).
        town: the route's town ("Town01").
    """
    stem = Path(str(routes_file)).stem
    prefix = town.lower() + "_"
    rest = stem[len(prefix) :] if stem.lower().startswith(prefix) else stem
    return f"{town}_{rest}"


def route_folder(
    out: str | Path, routes_file: str, town: str, route_id: int | str, repetition: int
) -> Path:
    """``<out>/<Town>_<set>/<stem>_route<id>_rep<r>`` (see the module docstring)."""
    stem = Path(str(routes_file)).stem
    name = f"{stem}_route{route_id}_rep{int(repetition)}"
    return Path(out) / set_name(routes_file, town) / name


def frame_path(route_dir: str | Path, kind: str, index: int) -> Path:
    """Path of frame ``index`` of a kind of file in a route folder.

    Args:
        route_dir: the route folder.
        kind: "rgb", "depth", "seg", "lidar" or "measurements".
        index: frame number.

    Raises:
        KeyError: an unknown kind.
    """
    if kind not in SUBDIRS:
        raise KeyError(
            f"expected a frame kind in {sorted(SUBDIRS)}: got {kind!r}; to fix, use "
            "one of those"
        )
    return Path(route_dir) / SUBDIRS[kind] / f"{int(index):04d}{EXT[kind]}"


_FRAME_RE = re.compile(r"^(\d{4,})\.json$")


def frame_indices(route_dir: str | Path) -> list[int]:
    """Sorted indices of the measurement files of a route folder."""
    d = Path(route_dir) / SUBDIRS["measurements"]
    if not d.is_dir():
        return []
    out = []
    for p in d.iterdir():
        m = _FRAME_RE.match(p.name)
        if m:
            out.append(int(m.group(1)))
    return sorted(out)


def is_done(route_dir: str | Path) -> bool:
    """True when the route folder has its ``done.json``."""
    return (Path(route_dir) / DONE_FILE).is_file()


def route_dirs(root: str | Path, done_only: bool = True) -> list[Path]:
    """Route folders under ``root``, sorted; only finished ones by default.

    Args:
        root: an output dir, a ``<Town>_<set>`` dir or a route folder itself.
        done_only: keep only folders with ``done.json``.
    """
    root = Path(root)
    if (root / SUBDIRS["measurements"]).is_dir():
        found = [root]
    else:
        found = sorted(
            p.parent for p in root.glob(f"**/{SUBDIRS['measurements']}") if p.is_dir()
        )
    return [p for p in found if not done_only or is_done(p)]
