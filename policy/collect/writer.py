"""``FrameWriter``: a route folder's files (``policy.data.layout``), written off-thread.

PNG encoding and file writes run on one background thread (OpenCV and file I/O
release the GIL, so they overlap the simulation); at most ``max_pending`` frames
wait in memory. Within a frame the measurement JSON is written last, so a frame
whose measurements exist is complete. ``close`` drains the queue, re-raising the
first write error, and ``write_done`` writes ``done.json`` atomically.
"""

from __future__ import annotations

import json
import shutil
import threading
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path

import cv2
import numpy as np

from policy.data import layout
from sim.fileio import atomic_write
from sim.sensors.depth import carla_depth_encode

PNG_LEVEL = 1  # zlib level: fast; RGB 400x300 ~ 4 ms


def encode_png(img: np.ndarray, level: int = PNG_LEVEL) -> bytes:
    """PNG bytes of an ``(H, W)`` or ``(H, W, 3)`` uint8 RGB image (stored as RGB)."""
    arr = img[..., ::-1] if img.ndim == 3 else img
    ok, buf = cv2.imencode(
        ".png", np.ascontiguousarray(arr), [cv2.IMWRITE_PNG_COMPRESSION, level]
    )
    if not ok:
        raise OSError(f"PNG encoding failed for an image of shape {img.shape}")
    return buf.tobytes()


def _write_bytes(path: Path, data: bytes) -> None:
    with open(path, "wb") as f:
        f.write(data)


class FrameWriter:
    """Writes frames of one route folder (module docstring).

    Args:
        route_dir: the route folder; removed first if it exists (``fresh``).
        fresh: remove an existing folder (a half-written route is redone).
        max_pending: frames queued before ``write`` blocks.
    """

    def __init__(self, route_dir: str | Path, fresh: bool = True, max_pending: int = 8):
        self.route_dir = Path(route_dir)
        if fresh and self.route_dir.exists():
            shutil.rmtree(self.route_dir)
        for sub in layout.SUBDIRS.values():
            (self.route_dir / sub).mkdir(parents=True, exist_ok=True)
        self.frames = 0
        self._pool = ThreadPoolExecutor(1, thread_name_prefix="frame-writer")
        self._slots = threading.Semaphore(max(1, int(max_pending)))
        self._futures: list[Future] = []

    def write(
        self,
        index: int,
        rgb: np.ndarray,
        depth_m: np.ndarray,
        seg: np.ndarray,
        lidar: np.ndarray | None,
        measurements: dict,
    ) -> None:
        """Queue frame ``index`` (blocks while ``max_pending`` frames wait).

        Args:
            index: frame number.
            rgb: ``(H, W, 3)`` uint8 RGB.
            depth_m: ``(H, W)`` depth [m].
            seg: ``(H, W)`` class ids.
            lidar: ``(N, 4)`` float32 points, or None.
            measurements: the frame's JSON dict.
        """
        self._check()
        self._slots.acquire()
        args = (int(index), rgb, depth_m, seg, lidar, dict(measurements))
        fut = self._pool.submit(self._write_now, *args)
        fut.add_done_callback(lambda _f: self._slots.release())
        self._futures.append(fut)
        self.frames += 1

    def _write_now(self, index, rgb, depth_m, seg, lidar, meas) -> None:
        rd = self.route_dir
        _write_bytes(layout.frame_path(rd, "rgb", index), encode_png(rgb))
        _write_bytes(
            layout.frame_path(rd, "depth", index),
            encode_png(carla_depth_encode(depth_m)),
        )
        _write_bytes(
            layout.frame_path(rd, "seg", index), encode_png(np.asarray(seg, np.uint8))
        )
        if lidar is not None:
            np.save(
                layout.frame_path(rd, "lidar", index), np.asarray(lidar, np.float32)
            )
        text = json.dumps(meas, indent=1, sort_keys=False)
        _write_bytes(layout.frame_path(rd, "measurements", index), text.encode())

    def _check(self) -> None:
        keep = []
        for f in self._futures:
            if f.done():
                f.result()  # re-raise a write error
            else:
                keep.append(f)
        self._futures = keep

    def close(self) -> None:
        """Wait for every queued frame; re-raise the first error (idempotent)."""
        if self._pool is None:
            return
        try:
            for f in self._futures:
                f.result()
        finally:
            self._futures = []
            self._pool.shutdown(wait=True)
            self._pool = None

    def write_done(self, info: dict) -> Path:
        """Drain the queue, then write ``done.json`` atomically with ``info``."""
        self.close()
        return write_done(self.route_dir, info)


def write_done(route_dir: str | Path, info: dict) -> Path:
    """Write (or rewrite) a route folder's ``done.json`` atomically."""
    text = json.dumps(info, indent=1, sort_keys=True)
    return atomic_write(Path(route_dir) / layout.DONE_FILE, text)


def read_done(route_dir: str | Path) -> dict | None:
    """A route folder's ``done.json`` or None (missing or unreadable)."""
    p = Path(route_dir) / layout.DONE_FILE
    try:
        return json.loads(p.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
