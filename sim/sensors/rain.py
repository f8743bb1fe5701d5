"""Rain on an RGB camera image: seeded streaks and an overcast tone, in numpy.

MuJoCo has no particles; CARLA's rain shows as thin bright streaks in front of the
scene. ``RainOverlay`` draws them as short slanted line segments blended towards a
light grey, ``N ~ intensity`` of them, longer with intensity and tilted with the
wind, at random places drawn from a ``np.random.Generator`` (so a frame sequence
is reproducible from a seed). An optional per-channel tone table (``(256, 3)``
uint8, e.g. ``sim.weather.look.tone_lut``) flattens and darkens the image
for overcast and rain first. Cost at 400x300: about 0.2-0.5 ms.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

STREAK_RGB = np.array([205.0, 210.0, 220.0], dtype=np.float32)
STREAKS_AT_FULL = 1200  # streaks per 400x300 frame at intensity 1
_REF_AREA = 400 * 300


class RainOverlay:
    """Seeded rain streaks (and an optional tone) on ``(H, W, 3)`` uint8 images.

    Args:
        intensity: rain intensity [0, 1] (CARLA precipitation / 100); 0 draws no
            streaks.
        rng: random generator of the streak positions (advanced every frame).
        tilt_deg: streak angle from vertical [deg], positive leaning right.
        tone: ``(256, 3)`` uint8 per-channel lookup table applied before the
            streaks; None keeps the image's tone.

    Raises:
        ValueError: intensity outside [0, 1] or a malformed tone table.
    """

    def __init__(
        self,
        intensity: float,
        rng: np.random.Generator,
        tilt_deg: float = 0.0,
        tone: np.ndarray | None = None,
    ) -> None:
        if not 0.0 <= float(intensity) <= 1.0:
            raise ValueError(
                f"expected rain intensity in [0, 1]: got {intensity!r}; to fix, pass "
                "precipitation / 100"
            )
        self.intensity = float(intensity)
        self.rng = rng
        self.tilt = math.radians(float(tilt_deg))
        self._lut = None
        if tone is not None:
            tone = np.asarray(tone)
            if tone.shape != (256, 3) or tone.dtype != np.uint8:
                raise ValueError(
                    f"expected a (256, 3) uint8 tone table: got {tone.shape} "
                    f"{tone.dtype}; to fix, use sim.weather.look.tone_lut"
                )
            self._lut = np.ascontiguousarray(tone.reshape(256, 1, 3))

    @property
    def active(self) -> bool:
        """Whether the overlay changes images at all."""
        return self.intensity > 0.0 or self._lut is not None

    def streak_count(self, height: int, width: int) -> int:
        """Streaks per frame of this size."""
        return int(round(STREAKS_AT_FULL * self.intensity * height * width / _REF_AREA))

    def __call__(
        self, rgb: np.ndarray, rng: np.random.Generator | None = None
    ) -> np.ndarray:
        """Rain on one image.

        Args:
            rgb: ``(H, W, 3)`` uint8 image (not modified).
            rng: generator for this frame's streaks; default the overlay's own.

        Returns:
            ``(H, W, 3)`` uint8: a new image, or ``rgb`` itself when inactive.
        """
        if not self.active:
            return rgb
        if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
            raise ValueError(
                f"expected an (H, W, 3) uint8 image: got {rgb.shape} {rgb.dtype}; to "
                "fix, pass a camera's RGB frame"
            )
        out = cv2.LUT(rgb, self._lut) if self._lut is not None else rgb.copy()
        h, w = out.shape[:2]
        n = self.streak_count(h, w)
        if n == 0:
            return out
        g = self.rng if rng is None else rng
        scale = h / 300.0
        length = max(2, int(round((5.0 + 20.0 * self.intensity) * scale)))
        x0 = g.uniform(-0.3 * w, 1.1 * w, n).astype(np.float32)
        y0 = g.uniform(-length, h, n).astype(np.float32)
        alpha = g.uniform(0.12, 0.2 + 0.3 * self.intensity, n).astype(np.float32)
        # Each streak's own length and a little spread of angle.
        frac = g.uniform(0.5, 1.0, n).astype(np.float32)
        ang = self.tilt + g.normal(0.0, 0.04, n).astype(np.float32)
        t = np.arange(length, dtype=np.float32)[None, :] * frac[:, None]
        xs = np.rint(x0[:, None] + t * np.sin(ang)[:, None]).astype(np.int32)
        ys = np.rint(y0[:, None] + t * np.cos(ang)[:, None]).astype(np.int32)
        ok = (xs >= 0) & (xs < w) & (ys >= 0) & (ys < h)
        idx = (ys * w + xs)[ok]
        a = np.broadcast_to(alpha[:, None], xs.shape)[ok][:, None]
        flat = out.reshape(-1, 3)
        px = flat[idx].astype(np.float32)
        flat[idx] = (px + a * (STREAK_RGB - px)).astype(np.uint8)
        return out
