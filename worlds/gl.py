"""Off-screen OpenGL defaults for mjtown's command-line entry points.

MuJoCo's renderers and dm_control pick their OpenGL platform from ``MUJOCO_GL``
(and PyOpenGL from ``PYOPENGL_PLATFORM``) when they are first imported. mjtown
renders off screen, so every entry point calls ``default_egl()`` before anything
imports ``mujoco`` or ``dm_control``: both variables become ``egl`` where the
user set neither (a value the user set is kept), and the worker processes the
entry point spawns inherit them. It also quiets dm_control's absl INFO lines
("MUJOCO_GL=egl, attempting to import ...", "MuJoCo library version is ...").

``egl_problem()`` says, in one line, why EGL cannot be used (no ``libEGL`` on the
machine), so an entry point can refuse to start instead of failing mid-run.

This module imports only the standard library (and absl, when installed).
"""

from __future__ import annotations

import ctypes
import logging
import os
import sys

EGL = "egl"
# What PyOpenGL needs for the MuJoCo backends that have a PyOpenGL platform.
_PYOPENGL_FOR = {"egl": "egl", "osmesa": "osmesa"}
EGL_LIBRARIES = ("libEGL.so.1", "libEGL.so")
GL_FIX = (
    "install the EGL libraries (`make gl`, or apt-get install libegl1 libegl-mesa0 "
    "libgl1-mesa-dri libopengl0) or set MUJOCO_GL=osmesa"
)


def default_egl() -> str:
    """Set ``MUJOCO_GL`` and ``PYOPENGL_PLATFORM`` to ``egl`` where unset.

    A ``MUJOCO_GL`` the user set is kept; ``PYOPENGL_PLATFORM`` then follows it
    (``egl`` or ``osmesa``) unless set too. Also silences absl's INFO logging
    (dm_control's import-time messages). Call before importing mujoco/dm_control.

    Returns:
        The ``MUJOCO_GL`` value in effect.
    """
    gl = os.environ.get("MUJOCO_GL", "").strip()
    if not gl:
        gl = os.environ["MUJOCO_GL"] = EGL
    platform = _PYOPENGL_FOR.get(gl.lower())
    if platform and not os.environ.get("PYOPENGL_PLATFORM"):
        os.environ["PYOPENGL_PLATFORM"] = platform
    quiet_absl()
    return gl


def quiet_absl() -> None:
    """Show absl's (dm_control's) log records from WARNING up only."""
    try:
        import absl.logging  # noqa: F401  (creates absl's own logger first)
    except ImportError:
        return
    logging.getLogger("absl").setLevel(logging.WARNING)


def egl_problem(libraries: tuple[str, ...] = EGL_LIBRARIES) -> str | None:
    """Why EGL rendering cannot start here, in one line (None: it can, or not EGL).

    Only checked when ``MUJOCO_GL`` is ``egl``: the EGL library must load.

    Args:
        libraries: the shared-library names tried, in order.
    """
    if os.environ.get("MUJOCO_GL", "").strip().lower() != EGL:
        return None
    for name in libraries:
        try:
            ctypes.CDLL(name)
            return None
        except OSError:
            continue
    return (
        f"MUJOCO_GL=egl: expected the EGL library ({', '.join(libraries)}) for "
        f"off-screen rendering: it cannot be loaded; to fix, {GL_FIX}"
    )


def exit_if_no_egl(prog: str) -> None:
    """Print ``egl_problem()`` as ``PROG: error: ...`` and exit with status 2."""
    problem = egl_problem()
    if problem:
        print(f"{prog}: error: {problem}", file=sys.stderr)
        raise SystemExit(2)
