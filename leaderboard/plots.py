"""The report's charts with OpenCV: scores per route and a route's speed timeline."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from leaderboard.topdown import FONT, MARK_STYLE

_CHART_BGR = {"DS": (180, 90, 30), "RC": (60, 160, 60), "IP": (40, 40, 200)}
_INK, _GRID = (40, 40, 40), (225, 225, 225)


def score_chart(rows: list[tuple[str, float, float, float]], path: Path) -> Path:
    """Grouped bars of DS, RC (0-100) and IP (x100) per route, as a PNG.

    Args:
        rows: ``(label, ds, rc, ip)`` per route.
        path: output PNG.
    """
    n = max(len(rows), 1)
    group, bar, h, top, left = 60, 16, 200, 20, 40
    w = max(left + n * group + 20, 260)
    img = np.full((h + top + 44, w, 3), 255, dtype=np.uint8)
    for v in range(0, 101, 25):
        y = top + h - int(h * v / 100)
        cv2.line(img, (left, y), (w - 10, y), _GRID, 1)
        cv2.putText(img, str(v), (4, y + 4), FONT, 0.4, (90, 90, 90), 1, cv2.LINE_AA)
    for i, (label, ds, rc, ip) in enumerate(rows):
        x0 = left + i * group + 6
        for k, (name, val) in enumerate((("DS", ds), ("RC", rc), ("IP", ip * 100))):
            y = top + h - int(h * max(0.0, min(val, 100.0)) / 100)
            x = x0 + k * bar
            cv2.rectangle(img, (x, y), (x + bar - 3, top + h), _CHART_BGR[name], -1)
        org = (x0, top + h + 16)
        cv2.putText(img, label[:8], org, FONT, 0.4, _INK, 1, cv2.LINE_AA)
    for k, name in enumerate(_CHART_BGR):
        x, y = left + k * 70, top + h + 26
        cv2.rectangle(img, (x, y), (x + 12, y + 12), _CHART_BGR[name], -1)
        label = name if name != "IP" else "IP x100"
        cv2.putText(img, label, (x + 16, y + 11), FONT, 0.4, _INK, 1, cv2.LINE_AA)
    cv2.imwrite(str(path), img)
    return path


def _step(span: float, target: int) -> float:
    raw = max(span / max(target, 1), 1e-9)
    mag = 10 ** np.floor(np.log10(raw))
    return float(next(m * mag for m in (1, 2, 5, 10) if m * mag >= raw))


def timeline(t, speed, marks=(), spans=(), width: int = 640, height: int = 170):
    """Speed over a route's time with numbered infraction ticks, as a BGR image.

    Args:
        t: ``(T,)`` simulation time [s].
        speed: ``(T,)`` forward speed [m/s] (drawn in km/h).
        marks: ``[(key, t [s], number), ...]`` infractions (CARLA keys).
        spans: ``[(key, t0 [s], t1 [s]), ...]`` shaded intervals (off route lanes).
        width: image width [px].
        height: image height [px].

    Returns:
        ``(height, width, 3)`` uint8.
    """
    t = np.asarray(t, dtype=np.float64)
    v = np.asarray(speed, dtype=np.float64) * 3.6
    img = np.full((height, width, 3), 255, dtype=np.uint8)
    left, right, top, bottom = 44, 12, 24, 28
    pw, ph = width - left - right, height - top - bottom
    t1 = max(float(t[-1]) if len(t) else 1.0, 1e-3)
    vmax = max(float(np.max(v)) if len(v) else 0.0, 10.0) * 1.1
    vmin = min(float(np.min(v)) if len(v) else 0.0, 0.0) * 1.1  # reversing

    def x_of(tt):
        return int(round(left + pw * float(tt) / t1))

    def y_of(vv):
        return int(round(top + ph * (vmax - float(vv)) / (vmax - vmin)))

    for key, a, b in spans:
        bgr = MARK_STYLE.get(key, ("", (150, 150, 150)))[1]
        light = tuple(int(0.25 * c + 0.75 * 255) for c in bgr)
        cv2.rectangle(
            img, (x_of(a), top), (max(x_of(b), x_of(a) + 1), top + ph), light, -1
        )
    step = _step(vmax, 4)
    for vv in np.arange(np.ceil(vmin / step) * step, vmax, step):
        y = y_of(vv)
        cv2.line(img, (left, y), (left + pw, y), _GRID, 1)
        cv2.putText(img, f"{vv + 0.0:g}", (4, y + 4), FONT, 0.38, _INK, 1, cv2.LINE_AA)
    step = _step(t1, 8)
    for tt in np.arange(0.0, t1 + 1e-9, step):
        x = x_of(tt)
        cv2.line(img, (x, top + ph), (x, top + ph + 4), _INK, 1)
        org = (x - 8, top + ph + 17)
        cv2.putText(img, f"{tt:g}", org, FONT, 0.38, _INK, 1, cv2.LINE_AA)
    cv2.putText(img, "km/h", (4, 14), FONT, 0.38, _INK, 1, cv2.LINE_AA)
    cv2.putText(
        img, "t [s]", (width - 44, height - 4), FONT, 0.38, _INK, 1, cv2.LINE_AA
    )
    cv2.rectangle(img, (left, top), (left + pw, top + ph), (180, 180, 180), 1)
    if len(t) > 1:
        pts = np.stack([left + pw * t / t1, top + ph * (vmax - v) / (vmax - vmin)], 1)
        cv2.polylines(
            img, [pts.round().astype(np.int32)], False, (160, 60, 20), 2, cv2.LINE_AA
        )
    placed: list[tuple[int, int]] = []
    for key, tt, number in marks:
        bgr = MARK_STYLE.get(key, ("", (0, 0, 0)))[1]
        x, y = x_of(tt), top - 2
        while any(abs(x - a) < 20 and abs(y - b) < 20 for a, b in placed):
            y += 20  # a marker at the same time: stack it below
        placed.append((x, y))
        cv2.line(img, (x, top), (x, top + ph), bgr, 1)
        cv2.circle(img, (x, y), 10, (255, 255, 255), -1, cv2.LINE_AA)
        cv2.circle(img, (x, y), 9, bgr, -1, cv2.LINE_AA)
        text = str(number)
        (tw, th), _ = cv2.getTextSize(text, FONT, 0.4, 1)
        org = (x - tw // 2, y + th // 2)
        cv2.putText(img, text, org, FONT, 0.4, (255, 255, 255), 1, cv2.LINE_AA)
    return img
