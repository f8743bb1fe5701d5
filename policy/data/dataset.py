"""``DrivingDataset``: frames written by ``policy collect`` as Batch items (torch).

A sample is a frame ``t`` of a finished route folder (``done.json``) whose frames
``t + 1 .. t + pred_len`` exist. Inputs come from frame ``t``; labels
(the batch keys the ``policy.models`` models' ``forward`` and ``losses`` read):

* ``rgb`` (3, S, S) float32 0..255, ``depth`` (1, S, S) float32 [m], ``seg`` (S, S)
  int64 (ids >= 23 -> -1): the front camera, centre crop 256 then resized to
  ``image_size`` (``policy.data.preprocess.prepare_camera``);
* ``lidar`` (2, 256, 256) float32 (``with_lidar``; ``policy.data.lidar_bev``);
* ``speed`` (1,) [m/s]; ``command`` () int64 = RoadOption - 1 (VOID -> 3);
* ``target_point`` (2,): ``(x_command, y_command)`` in frame ``t``'s ego frame;
* ``waypoints`` (pred_len, 2): the ego positions ``(x, y)`` of frames
  ``t + 1 .. t + pred_len`` in frame ``t``'s ego frame (x right, y forward [m]);
* ``steer``, ``throttle``, ``brake`` (expert, before noise), ``red_light``
  (``is_red_light_present``), ``stop_sign`` (``is_stop_sign_present``): () float32.

Long stationary waits (the expert waiting at a red light or behind a car: often
more than half of all frames) can be thinned with ``stationary_keep=N``: a frame is
*redundant* when the ego stands (speed < ``stationary_speed``), stood at the previous
frame too, its labels (brake, red light, stop sign, command) equal the previous
frame's and its future waypoints stay within ``STILL_M`` of the ego; in every run
of consecutive redundant frames the 1st, (N+1)th, ... are kept. The frame that
starts a wait and the frames where the ego moves off (its waypoints leave the
ego) always stay, so every label change survives. Deterministic (no RNG);
``stationary_keep=1`` keeps every frame.

NaN theta -> 0. Labels are computed once from the measurements at construction;
images are decoded with OpenCV on access and, with ``cache=True``, kept in memory
in their compact form (uint8 RGB/seg, float32 depth, uint8 LiDAR counts). With a
``DataLoader(num_workers > 0)`` every worker fills its own cache.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Sequence
from pathlib import Path

import cv2
import numpy as np
import torch
from torch.utils.data import Dataset

from policy.data import layout
from policy.data.geometry import to_ego
from policy.data.lidar_bev import HIST_MAX, histogram_counts
from policy.data.preprocess import prepare_camera, seg_labels
from sim.sensors.depth import carla_depth_decode

_LABELS = ("steer", "throttle", "brake", "is_red_light_present", "is_stop_sign_present")
STILL_M = 0.5  # [m] future waypoints closer than this to the ego: it stays put


def stationary_mask(
    speed: np.ndarray,
    labels: np.ndarray,
    waypoints: np.ndarray,
    keep_every: int,
    still_speed: float = 0.1,
) -> np.ndarray:
    """Which consecutive frames of one route to keep when thinning waits.

    Args:
        speed: (T,) ego speed [m/s] of consecutive frames.
        labels: (T, L) labels that must not change inside a thinned wait (brake,
            red light, stop sign, command).
        waypoints: (T, P, 2) future ego positions in each frame's ego frame [m].
        keep_every: N: keep 1 in N redundant frames of a wait (1 = keep all).
        still_speed: speed below which the ego stands [m/s].

    Returns:
        (T,) bool: True = keep (see the module docstring for "redundant").
    """
    t = len(speed)
    keep = np.ones(t, dtype=bool)
    if keep_every <= 1 or t < 2:
        return keep
    still = (np.asarray(speed) < still_speed) & (
        np.abs(waypoints).reshape(t, -1).max(axis=1) < STILL_M
    )
    run = 0
    for i in range(1, t):
        same = bool(np.array_equal(labels[i], labels[i - 1]))
        if still[i] and still[i - 1] and same:
            keep[i] = run % keep_every == keep_every - 1
            run += 1
        else:
            run = 0
    return keep


def read_rgb(path: str | os.PathLike) -> np.ndarray:
    """``(H, W, 3)`` uint8 RGB from a PNG."""
    img = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if img is None:
        raise FileNotFoundError(f"expected a readable PNG: got {str(path)!r}")
    return img[..., ::-1]


def read_depth(path: str | os.PathLike) -> np.ndarray:
    """``(H, W)`` float32 depth [m] from a CARLA-encoded depth PNG."""
    return carla_depth_decode(read_rgb(path)).astype(np.float32)


def read_seg(path: str | os.PathLike) -> np.ndarray:
    """``(H, W)`` uint8 class ids from a single-channel PNG."""
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise FileNotFoundError(f"expected a readable PNG: got {str(path)!r}")
    return img if img.ndim == 2 else img[..., 2]


def command_index(command: int) -> int:
    """RoadOption (1..6, VOID -1) -> contract index 0..5 (VOID and unknown -> 3)."""
    c = int(command)
    return c - 1 if 1 <= c <= 6 else 3


def _as_roots(roots) -> list[Path]:
    if isinstance(roots, (str, os.PathLike)):
        return [Path(roots)]
    return [Path(r) for r in roots]


class DrivingDataset(Dataset):
    """Collected frames as Batch items (module docstring).

    Args:
        roots: output dirs, ``<Town>_<set>`` dirs or route folders (one or many).
        image_size: output side [px], or a model config with ``image_size`` (and
            optionally ``crop``).
        pred_len: future waypoints per sample (frames 0.5 s apart).
        with_lidar: add the ``lidar`` histogram.
        cache: keep decoded frames in memory.
        crop: centre-crop side [px] before the resize.
        done_only: skip route folders without ``done.json`` (being written).
        stationary_keep: keep 1 in N redundant frames of a stationary wait (module
            docstring; 1 = every frame).
        stationary_speed: "standing" speed threshold [m/s].

    Attributes:
        samples: ``[(route folder, frame index), ...]`` in item order.
        dropped: frames left out by ``stationary_keep``.

    Raises:
        ValueError: no samples under ``roots``.
    """

    def __init__(
        self,
        roots: str | os.PathLike | Iterable[str | os.PathLike],
        image_size=256,
        pred_len: int = 4,
        with_lidar: bool = False,
        cache: bool = True,
        crop: int = 256,
        done_only: bool = True,
        stationary_keep: int = 1,
        stationary_speed: float = 0.1,
    ) -> None:
        if int(stationary_keep) < 1:
            raise ValueError(
                f"stationary_keep: expected >= 1: got {stationary_keep}; to fix, pass "
                "1 (keep all) or N (1 in N frames of a wait)"
            )
        self.stationary_keep = int(stationary_keep)
        self.stationary_speed = float(stationary_speed)
        self.dropped = 0
        if not isinstance(image_size, int):
            crop = int(getattr(image_size, "crop", crop))
            image_size = int(image_size.image_size)
        self.image_size, self.crop = int(image_size), int(crop)
        self.pred_len = int(pred_len)
        self.with_lidar = bool(with_lidar)
        self.cache = bool(cache)
        self._cache: dict[int, tuple] = {}
        self.samples: list[tuple[Path, int]] = []
        labels: list[np.ndarray] = []
        for root in _as_roots(roots):
            for rd in layout.route_dirs(root, done_only=done_only):
                got = self._route_samples(rd)
                if got is not None:
                    self.samples.extend(got[0])
                    labels.append(got[1])
        if not self.samples:
            raise ValueError(
                f"expected collected frames with {self.pred_len} future frames under "
                f"{[str(r) for r in _as_roots(roots)]}: got none; to fix, run "
                "`policy collect` or point at its --out directory"
            )
        lab = np.concatenate(labels, axis=0)  # (N, L)
        p = self.pred_len
        self._wp = lab[:, : 2 * p].reshape(-1, p, 2).astype(np.float32)
        rest = lab[:, 2 * p :]
        self._tp = rest[:, 0:2].astype(np.float32)
        self._speed = rest[:, 2:3].astype(np.float32)
        self._cmd = rest[:, 3].astype(np.int64)
        self._ctrl = rest[:, 4:].astype(np.float32)  # (N, 5) in _LABELS order

    # ------------------------------------------------------------------ index
    def _route_samples(self, rd: Path):
        idx = layout.frame_indices(rd)
        if len(idx) <= self.pred_len:
            return None
        meas = {}
        for i in idx:
            with open(layout.frame_path(rd, "measurements", i), encoding="utf-8") as f:
                meas[i] = json.load(f)
        have = set(idx)
        out, rows = [], []
        p = self.pred_len
        for t in idx:
            fut = [t + k for k in range(1, p + 1)]
            if not all(k in have for k in fut):
                continue
            m = meas[t]
            theta = float(m["theta"])
            theta = 0.0 if np.isnan(theta) else theta
            ego = (float(m["x"]), float(m["y"]))
            pts = np.array([[meas[k]["x"], meas[k]["y"]] for k in fut], np.float64)
            wp = to_ego(pts, ego, theta)
            tp = to_ego(
                np.array([m["x_command"], m["y_command"]], np.float64), ego, theta
            )
            row = [
                *wp.ravel(),
                *tp,
                float(m["speed"]),
                command_index(m["command"]),
                *(float(m[k]) for k in _LABELS),
            ]
            out.append((rd, t))
            rows.append(row)
        if not out:
            return None
        arr = np.asarray(rows, dtype=np.float64)
        if self.stationary_keep > 1:
            # Consecutive frames only: a gap in the indices breaks a wait.
            frames = np.array([t for _, t in out])
            wp = arr[:, : 2 * p].reshape(-1, p, 2)
            rest = arr[:, 2 * p :]
            lab = rest[:, [3, 6, 7, 8]]  # command, brake, red light, stop sign
            speed = rest[:, 2]
            keep = np.ones(len(out), dtype=bool)
            starts = np.flatnonzero(np.diff(frames, prepend=frames[0] - 2) != 1)
            for a, b in zip(starts, [*starts[1:], len(out)], strict=True):
                keep[a:b] = stationary_mask(
                    speed[a:b],
                    lab[a:b],
                    wp[a:b],
                    self.stationary_keep,
                    self.stationary_speed,
                )
            self.dropped += int((~keep).sum())
            out = [o for o, k in zip(out, keep, strict=True) if k]
            arr = arr[keep]
        return out, arr

    def __len__(self) -> int:
        """Number of samples."""
        return len(self.samples)

    # ------------------------------------------------------------------ items
    def _load(self, i: int) -> tuple:
        hit = self._cache.get(i)
        if hit is not None:
            return hit
        rd, t = self.samples[i]
        rgb, depth, seg = prepare_camera(
            read_rgb(layout.frame_path(rd, "rgb", t)),
            read_depth(layout.frame_path(rd, "depth", t)),
            read_seg(layout.frame_path(rd, "seg", t)),
            crop=self.crop,
            size=self.image_size,
        )
        lidar = None
        if self.with_lidar:
            pts = np.load(layout.frame_path(rd, "lidar", t))
            lidar = histogram_counts(pts)
        item = (rgb, depth, seg, lidar)
        if self.cache:
            self._cache[i] = item
        return item

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        """The Batch item of sample ``i`` (no batch dimension; module docstring)."""
        i = int(i)
        if i < 0:
            i += len(self)
        rgb, depth, seg, lidar = self._load(i)
        c = self._ctrl[i]
        out = {
            "rgb": torch.from_numpy(
                np.ascontiguousarray(rgb.transpose(2, 0, 1))
            ).float(),
            "depth": torch.from_numpy(depth.copy())[None],
            "seg": torch.from_numpy(seg_labels(seg)),
            "speed": torch.from_numpy(self._speed[i].copy()),
            "target_point": torch.from_numpy(self._tp[i].copy()),
            "command": torch.tensor(int(self._cmd[i]), dtype=torch.int64),
            "waypoints": torch.from_numpy(self._wp[i].copy()),
            "steer": torch.tensor(float(c[0])),
            "throttle": torch.tensor(float(c[1])),
            "brake": torch.tensor(float(c[2])),
            "red_light": torch.tensor(float(c[3])),
            "stop_sign": torch.tensor(float(c[4])),
        }
        if lidar is not None:
            out["lidar"] = torch.from_numpy(lidar.astype(np.float32) / HIST_MAX)
        return out

    def brake_labels(self) -> np.ndarray:
        """(N,) float32 expert brake of every sample (item order)."""
        return self._ctrl[:, 2].copy()

    def frames(self) -> Sequence[tuple[Path, int]]:
        """``(route folder, frame)`` of every sample (same as ``samples``)."""
        return self.samples
