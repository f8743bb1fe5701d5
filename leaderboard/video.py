"""The ``--record`` video of a route: H.264 mp4 files that browsers play.

``RouteVideo`` writes ``camera | segmentation | map`` frames side by side, one per
``episode.REC_EVERY`` control steps, and a ``<stem>.frames.json`` beside the mp4 with
the simulation time of every frame (the report picks infraction thumbnails and
seek times from it).

Encoding: an ffmpeg binary with an H.264 encoder (``libx264`` or ``libopenh264``)
is looked up in the ``imageio-ffmpeg`` package (``pip install 'mjtown[video]'``),
then ``$PATH``; frames are piped to it as raw BGR and encoded to ``yuv420p`` with
``+faststart``, the form every browser plays. Without one, OpenCV writes MPEG-4
Part 2 (``mp4v``), which browsers do not play; that is logged once per process and
the report says so next to the file.
"""

from __future__ import annotations

import copy
import functools
import json
import logging
import os
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from leaderboard import topdown
from sim.fileio import atomic_write
from worlds import semantics

log = logging.getLogger(__name__)

FRAMES_FORMAT = 1
PANEL_H = 240  # frame height [px]
MAP_SPAN = 80.0  # width of the ego-centred map panel [m]
_H264 = ("libx264", "libopenh264")
_warned_no_h264 = False


# -- ffmpeg ----------------------------------------------------------------------------


@functools.cache
def ffmpeg_exe() -> str | None:
    """An ffmpeg binary: imageio-ffmpeg's, else ``ffmpeg`` on PATH, else None."""
    try:
        import imageio_ffmpeg

        exe = imageio_ffmpeg.get_ffmpeg_exe()
        if exe and Path(exe).is_file():
            return str(exe)
    except (ImportError, RuntimeError):
        pass
    return shutil.which("ffmpeg")


@functools.cache
def h264_encoder() -> str | None:
    """The first H.264 encoder of ``ffmpeg_exe()`` (``libx264``, ``libopenh264``)."""
    exe = ffmpeg_exe()
    if exe is None:
        return None
    try:
        out = subprocess.run(
            [exe, "-hide_banner", "-encoders"],
            capture_output=True,
            text=True,
            timeout=30,
            check=False,
        ).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    names = {ln.split()[1] for ln in out.splitlines() if len(ln.split()) > 1}
    return next((e for e in _H264 if e in names), None)


def _warn_no_h264() -> None:
    global _warned_no_h264
    if not _warned_no_h264:
        _warned_no_h264 = True
        log.warning(
            "no ffmpeg with an H.264 encoder: writing mp4v videos, which browsers do "
            "not play; to fix, pip install 'mjtown[video]' (imageio-ffmpeg)"
        )


class VideoWriter:
    """An mp4 writer: H.264 through ffmpeg when it can, else OpenCV's mp4v.

    The file appears at ``path`` only when ``close()`` succeeds (written beside it
    under a temporary name, then renamed).

    Args:
        path: output ``.mp4``.
        fps: frames per second of the file.
        crf: H.264 constant rate factor (lower is better quality, larger file).
        h264: use H.264 when an encoder exists; False forces mp4v.
    """

    def __init__(self, path, fps: float = 10.0, crf: int = 23, h264: bool = True):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.fps, self.crf = float(fps), int(crf)
        self.codec = "h264" if h264 and h264_encoder() else "mp4v"
        if h264 and self.codec == "mp4v":
            _warn_no_h264()
        self.size: tuple[int, int] | None = None  # (width, height)
        self.frames = 0
        self._tmp = self.path.with_name(f".{self.path.stem}.part.mp4")
        self._proc: subprocess.Popen | None = None
        self._err = None
        self._cv = None
        self._failed = False  # the encoder died: later frames are dropped

    def _open(self, w: int, h: int) -> None:
        self.size = (w, h)
        if self.codec == "mp4v":
            fourcc = cv2.VideoWriter_fourcc(*"mp4v")
            self._cv = cv2.VideoWriter(str(self._tmp), fourcc, self.fps, (w, h))
            return
        enc = h264_encoder()
        opts = (
            ["-preset", "veryfast", "-crf", str(self.crf)] if enc == "libx264" else []
        )
        cmd = [
            ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-y",
            "-f", "rawvideo", "-pix_fmt", "bgr24", "-s", f"{w}x{h}",
            "-r", f"{self.fps:g}", "-i", "-",
            "-an", "-c:v", enc, *opts, "-threads", "1", "-pix_fmt", "yuv420p",
            "-movflags", "+faststart", "-f", "mp4", str(self._tmp),
        ]  # fmt: skip
        self._err = tempfile.TemporaryFile()
        self._proc = subprocess.Popen(
            cmd, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=self._err
        )

    def write(self, frame: np.ndarray) -> None:
        """Append one ``(H, W, 3)`` uint8 BGR frame (odd sizes are padded to even).

        If the encoder process has died, the frame is dropped (logged once) and
        ``close()`` returns None: a lost video never fails the route recorded.

        Raises:
            ValueError: a frame of another size than the first.
        """
        frame = _even(np.asarray(frame, dtype=np.uint8))
        h, w = frame.shape[:2]
        if self.size is None:
            self._open(w, h)
        elif (w, h) != self.size:
            raise ValueError(
                f"video {self.path}: expected {self.size[0]}x{self.size[1]} frames: "
                f"got {w}x{h}; to fix, keep the frame size of a video constant"
            )
        if self._failed:
            return
        if self._cv is not None:
            self._cv.write(np.ascontiguousarray(frame))
        else:
            try:
                self._proc.stdin.write(np.ascontiguousarray(frame).tobytes())
            except OSError:  # ffmpeg died: the video is lost, never the route
                self._failed = True
                log.warning("video %s: ffmpeg exited: %s", self.path, self._stderr())
                return
        self.frames += 1

    def _stderr(self) -> str:
        if self._err is None:
            return ""
        self._err.seek(0)
        return " ".join(self._err.read().decode(errors="replace").split())[-400:]

    def close(self) -> Path | None:
        """Finish the file; returns its path (None when no frame was written)."""
        ok = True
        if self._cv is not None:
            self._cv.release()
            self._cv = None
        if self._proc is not None:
            try:
                self._proc.stdin.close()
            except OSError:
                pass
            rc = self._proc.wait(timeout=120)
            self._proc = None
            if rc != 0 or self._failed:
                ok = False
                log.warning(
                    "video %s: ffmpeg failed (%d): %s", self.path, rc, self._stderr()
                )
            self._err.close()
            self._err = None
        if not self.frames or not ok:
            self._tmp.unlink(missing_ok=True)
            return None
        os.replace(self._tmp, self.path)
        return self.path


def _even(frame: np.ndarray) -> np.ndarray:
    h, w = frame.shape[:2]
    if h % 2 or w % 2:
        frame = np.pad(frame, ((0, h % 2), (0, w % 2), (0, 0)), mode="edge")
    return frame


@dataclass(frozen=True)
class VideoInfo:
    """What a video file holds.

    Attributes:
        codec: codec name as ffmpeg says it ("h264", "mpeg4", ...), or the
            four-character code OpenCV reads when no ffmpeg exists.
        pix_fmt: pixel format ("yuv420p"), "" when unknown.
        width, height: frame size [px].
        fps: frame rate [1/s].
        frames: frame count (OpenCV's).
    """

    codec: str
    pix_fmt: str
    width: int
    height: int
    fps: float
    frames: int

    @property
    def browser_playable(self) -> bool:
        """H.264 in 4:2:0, which every browser's <video> plays."""
        return self.codec in ("h264", "avc1") and self.pix_fmt in ("yuv420p", "")


def probe(path) -> VideoInfo:
    """Codec, pixel format, size, rate and frame count of a video file.

    Raises:
        ValueError: not a readable video.
    """
    path = Path(path)
    cap = cv2.VideoCapture(str(path))
    try:
        if not cap.isOpened():
            raise ValueError(
                f"video {str(path)!r}: expected a readable video file; to fix, "
                "re-record the route"
            )
        n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
        fourcc = int(cap.get(cv2.CAP_PROP_FOURCC))
        cc = "".join(chr((fourcc >> (8 * i)) & 0xFF) for i in range(4)).strip()
        w, h = (
            int(cap.get(cv2.CAP_PROP_FRAME_WIDTH)),
            int(cap.get(cv2.CAP_PROP_FRAME_HEIGHT)),
        )
        fps = float(cap.get(cv2.CAP_PROP_FPS))
    finally:
        cap.release()
    codec, pix = cc.lower(), ""
    exe = ffmpeg_exe()
    if exe is not None:
        err = subprocess.run(
            [exe, "-hide_banner", "-i", str(path)],
            capture_output=True,
            text=True,
            timeout=60,
            check=False,
        ).stderr
        m = re.search(r"Stream #\S+.*?Video: (\w+)[^,]*, (\w+)", err)
        if m:
            codec, pix = m.group(1), m.group(2)
    return VideoInfo(codec, pix, w, h, fps, n)


def transcode_h264(src, dst, crf: int = 26) -> Path | None:
    """Re-encode a video as browser-playable H.264; None when no encoder exists."""
    enc = h264_encoder()
    if enc is None:
        return None
    dst = Path(dst)
    tmp = dst.with_name(f".{dst.stem}.part.mp4")
    opts = ["-preset", "veryfast", "-crf", str(crf)] if enc == "libx264" else []
    cmd = [
        ffmpeg_exe(), "-hide_banner", "-loglevel", "error", "-y", "-i", str(src),
        "-an", "-c:v", enc, *opts, "-pix_fmt", "yuv420p",
        "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-movflags", "+faststart",
        "-f", "mp4", str(tmp),
    ]  # fmt: skip
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600, check=False)
    if r.returncode != 0:
        tmp.unlink(missing_ok=True)
        log.warning("transcode %s: ffmpeg failed: %s", src, r.stderr[-400:])
        return None
    os.replace(tmp, dst)
    return dst


def read_frames(path, indices) -> dict[int, np.ndarray]:
    """Frames ``indices`` of a video as BGR arrays, decoded in order (exact)."""
    want = sorted({int(i) for i in indices if int(i) >= 0})
    out: dict[int, np.ndarray] = {}
    if not want:
        return out
    cap = cv2.VideoCapture(str(path))
    try:
        k = 0
        for i in want:
            while k < i and cap.grab():
                k += 1
            if k != i:
                break
            ok, frame = cap.read()
            if not ok:
                break
            out[i] = frame
            k += 1
    finally:
        cap.release()
    return out


# -- frame times -----------------------------------------------------------------------


def frames_path(mp4) -> Path:
    """The ``<stem>.frames.json`` beside an mp4."""
    mp4 = Path(mp4)
    return mp4.with_name(mp4.stem + ".frames.json")


def write_frames_meta(mp4, times, fps: float, codec: str, size, panels=()) -> Path:
    """Write the ``frames.json`` of an mp4, atomically.

    Args:
        mp4: the video.
        times: ``(F,)`` simulation time of each frame [s].
        fps: frames per second of the file.
        codec: "h264" or "mp4v".
        size: ``(width, height)`` of the frames [px].
        panels: ``[[name, x0, x1], ...]``: the columns [px] of each panel.
    """
    meta = {
        "format": FRAMES_FORMAT,
        "fps": float(fps),
        "codec": codec,
        "width": int(size[0]),
        "height": int(size[1]),
        "panels": [[str(n), int(a), int(b)] for n, a, b in panels],
        "t": [round(float(t), 4) for t in times],
    }
    return atomic_write(frames_path(mp4), json.dumps(meta))


def load_frames_meta(mp4) -> dict | None:
    """The ``frames.json`` of a recorded mp4 (fps, codec, panels, times), if any."""
    try:
        d = json.loads(frames_path(mp4).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return d if isinstance(d, dict) else None


def load_frame_times(mp4) -> np.ndarray | None:
    """``(F,)`` simulation time of every frame of a recorded mp4 [s], if known."""
    d = load_frames_meta(mp4)
    try:
        return np.asarray(d["t"], dtype=np.float64)
    except (KeyError, TypeError, ValueError):
        return None


def nearest_frame(times: np.ndarray, t: float) -> int:
    """Index of the frame whose time is nearest ``t`` [s] (-1 for no frames)."""
    if not len(times):
        return -1
    return int(np.argmin(np.abs(np.asarray(times) - float(t))))


# -- the route video -------------------------------------------------------------------


class RouteVideo:
    """``camera | segmentation | map`` frames of one route into an H.264 mp4.

    The map panel is ego-centred, north up, ``MAP_SPAN`` metres wide: roads,
    sidewalks, buildings and props, the planned route, the driven trajectory, the
    NPCs, pedestrians and the ego.

    Args:
        path: output ``.mp4``; the frame times go to ``frames_path(path)``.
        world: the ``sim.world.World`` (its recorder cameras ``_rec_rgb``/``_rec_seg``).
        route: the dense route.
        fps: frames per second of the file.
    """

    def __init__(self, path, world, route, fps: float = 10.0) -> None:
        self.path = Path(path)
        self.route = route
        self.fps = fps
        self._writer = VideoWriter(self.path, fps)
        self._times: list[float] = []
        self._panels: list[list] = []  # [name, x0, x1] of each panel [px]
        ppm = PANEL_H / MAP_SPAN
        bounds = topdown.route_bounds(route.points, MAP_SPAN)
        x0, y0, x1, y1 = bounds
        self.td = topdown.TopDown(
            world.road_map,
            bounds,
            size=int(round(max(x1 - x0, y1 - y0) * ppm)),
            margin=0.0,
            statics=topdown.statics_from_model(world.model),
        )
        self.td.route(self.td.base, np.asarray(route.points)[:, :2])
        self._last_xy: np.ndarray | None = None

    def add(self, obs, world) -> None:
        """Append one frame from an observation (and the world's actors)."""
        rgb = obs.sensors.get("_rec_rgb")
        seg = obs.sensors.get("_rec_seg")
        h = PANEL_H
        panels: list[tuple[str, np.ndarray]] = []
        if rgb is not None:
            panels.append(("camera", cv2.cvtColor(_fit(rgb, h), cv2.COLOR_RGB2BGR)))
        if seg is not None:
            col = semantics.colorize(np.asarray(seg)).astype(np.uint8)
            bgr = cv2.cvtColor(_fit(col, h), cv2.COLOR_RGB2BGR)
            panels.append(("segmentation", bgr))
        st = obs.ego
        xy = np.asarray(st.position[:2], dtype=np.float64)
        td = self.td
        if self._last_xy is not None:  # the trajectory, drawn once into the base
            td.polyline(td.base, np.stack([self._last_xy, xy]), topdown.TRAJ_BGR, 2)
        self._last_xy = xy
        panels.append(("map", self._map(world, st)))
        for name, p in panels:
            _text(p, name, (6, 16))
        frame = np.concatenate([p for _, p in panels], axis=1)
        if not self._panels:
            x = 0
            for name, p in panels:
                self._panels.append([name, x, x + p.shape[1]])
                x += p.shape[1]
        text = f"t = {obs.time:6.2f} s   v = {st.speed * 3.6:5.1f} km/h"
        _text(frame, text, (6, h - 10), 0.45)
        self._writer.write(frame)
        self._times.append(float(obs.time))

    def _map(self, world, st) -> np.ndarray:
        td, n = self.td, PANEL_H
        (u, v) = td.px(st.position[:2])[0]
        u0 = int(np.clip(u - n // 2, 0, max(td.w - n, 0)))
        v0 = int(np.clip(v - n // 2, 0, max(td.h - n, 0)))
        img = np.full((n, n, 3), topdown.BG_BGR, dtype=np.uint8)
        crop = td.base[v0 : v0 + n, u0 : u0 + n]
        img[: crop.shape[0], : crop.shape[1]] = crop
        view = copy.copy(td)  # the same transform, shifted to the crop
        view.x0, view.y1 = td.x0 + u0 / td.scale, td.y1 - v0 / td.scale
        _draw_actors(view, img, world, st.position[:2])
        white = (255, 255, 255)
        x, y = st.position[0], st.position[1]
        view.box(img, x, y, st.yaw, 4.9, 2.1, topdown.EGO_BGR, outline=white)
        return img

    def close(self) -> Path | None:
        """Finish the mp4 and write its frame times; returns the mp4 path."""
        out = self._writer.close()
        if out is not None:
            w = self._writer
            write_frames_meta(out, self._times, self.fps, w.codec, w.size, self._panels)
        return out


_VEHICLE = int(semantics.SemanticClass.VEHICLE)
_PEDESTRIAN = int(semantics.SemanticClass.PEDESTRIAN)
_PROP_BGR = topdown.STATIC_STYLE[int(semantics.SemanticClass.STATIC)][1]


def _draw_actors(view, img: np.ndarray, world, centre: np.ndarray) -> None:
    """Draw every active actor but the egos within the map panel.

    Read from the world's actor snapshot (``world.actors()``), so the NPCs, the
    scenario events' actors and the authored scenarios' actors and props show
    alike: vehicles as boxes, pedestrians as discs, any other class (a cone, a
    barrier, a broken-down prop) as its footprint box in its class colour.

    Args:
        view: the panel's ``topdown.TopDown`` transform.
        img: ``(n, n, 3)`` uint8 BGR panel, drawn in place.
        world: the ``World`` (``actor_table`` None: nothing is drawn).
        centre: ``(2,)`` [m] the ego's position (the panel's centre).
    """
    if getattr(world, "actor_table", None) is None:
        return
    s = world.actors()
    near = np.abs(s.pos[:, :2] - centre).max(axis=1) < MAP_SPAN
    rows = np.flatnonzero(s.active & (s.owner != 0) & near)  # 0: Owner.EGO
    peds = []
    for i in rows.tolist():
        cls = int(s.semantic[i])
        if cls == _PEDESTRIAN:
            peds.append(i)
            continue
        bgr = topdown.NPC_BGR if cls == _VEHICLE else _PROP_BGR
        if cls != _VEHICLE and cls in topdown.STATIC_STYLE:
            bgr = topdown.STATIC_STYLE[cls][1]
        x, y = s.pos[i, :2]
        ln, wd = 2.0 * s.half_extent[i]
        view.box(img, x, y, float(s.yaw[i]), float(ln), float(wd), bgr)
    if peds:
        for p in view.px(s.pos[peds, :2]):
            cv2.circle(img, (int(p[0]), int(p[1])), 3, topdown.PED_BGR, -1)


def _fit(img: np.ndarray, h: int) -> np.ndarray:
    """Resize to height ``h`` keeping the aspect ratio."""
    img = np.asarray(img)
    if img.shape[0] == h:
        return img
    w = max(int(round(img.shape[1] * h / img.shape[0])), 1)
    return cv2.resize(img, (w, h), interpolation=cv2.INTER_NEAREST)


def _text(img, text, org, scale=0.4) -> None:
    """White text with a dark outline (readable on any background)."""
    font = topdown.FONT
    cv2.putText(img, text, org, font, scale, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.putText(img, text, org, font, scale, (255, 255, 255), 1, cv2.LINE_AA)
