"""The build cache of generated worlds: build on first use, atomically.

A world lives in ``worlds_root()/<town_lower>/`` (``<town_lower>_s<seed>/`` for a
non-zero seed) with its ``MANIFEST.json``; it is rebuilt when the manifest's
version or seed differs from the code's. Builds go to a temporary directory that
is renamed into place, under a file lock, so racing processes never see a half-
written world.

Example::

    xml_path = ensure_built("Town05")
    road_map = load_roadmap("Town05")
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import shutil
import tempfile
import time
from pathlib import Path

from worlds import builder, towns
from worlds.dressing.dress import dress, with_lamp_names
from worlds.roadmap import RoadMap

ENV_DIR = "MJTOWN_WORLDS_DIR"


def version() -> str:
    """Version string of generated worlds: generator and builder versions."""
    return f"gen{towns.GENERATOR_VERSION}-build{builder.BUILDER_VERSION}"


def worlds_root() -> Path:
    """Where worlds are stored: ``$MJTOWN_WORLDS_DIR``, else the ``worlds`` package."""
    env = os.environ.get(ENV_DIR)
    return Path(env) if env else Path(__file__).resolve().parent


def canonical(name: str) -> str:
    """Canonical town name (case-insensitive).

    Raises:
        WorldNotFoundError: unknown town, listing the known ones.
    """
    return towns.canonical_name(name)


def world_dir(name: str, seed: int = 0) -> Path:
    """Directory of a town's world files (it may not exist yet)."""
    stem = canonical(name).lower()
    return worlds_root() / (stem if int(seed) == 0 else f"{stem}_s{int(seed)}")


def read_manifest(path: Path) -> dict | None:
    """The manifest of a world directory, or None if missing or unreadable."""
    try:
        return json.loads((Path(path) / "MANIFEST.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def is_current(path: Path, seed: int) -> bool:
    """True if ``path`` holds a complete world of this code version and seed."""
    man = read_manifest(path)
    if not man or man.get("version") != version() or man.get("seed") != int(seed):
        return False
    return all((Path(path) / f).is_file() for f in man.get("files", {}))


def build(name: str, seed: int, out_dir: Path) -> tuple[Path, builder.BuildStats]:
    """Generate, dress and write a town into ``out_dir`` (no caching).

    Returns:
        The XML path and the model's counts.
    """
    town = canonical(name)
    rm, style = towns.generate(town, int(seed))
    rm = with_lamp_names(rm)
    scenery = dress(rm, style, int(seed))
    root, stats = builder.build_model(scenery, rm, style)
    xml = builder.write_world(
        Path(out_dir), root, rm, stats, version=version(), seed=int(seed)
    )
    return xml, stats


@contextlib.contextmanager
def _lock(path: Path):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a+") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def ensure_built(name: str, seed: int = 0, force: bool = False) -> Path:
    """Path of a town's MJCF XML, building the world first if missing or stale.

    Args:
        name: town name, case-insensitive.
        seed: generator and dressing seed.
        force: rebuild even if a current world exists.

    Raises:
        WorldNotFoundError: unknown town.
    """
    final = world_dir(name, seed)
    xml = final / f"{canonical(name).lower()}.xml"
    if not force and is_current(final, seed):
        return xml
    root = final.parent
    with _lock(root / ".locks" / f"{final.name}.lock"):  # a dir: gitignored
        if not force and is_current(final, seed):
            return xml  # another process built it while we waited
        tmp = Path(tempfile.mkdtemp(prefix=f".{final.name}.tmp-", dir=root))
        try:
            build(name, seed, tmp)
            old = None
            if final.exists():
                old = root / f".{final.name}.old-{os.getpid()}-{time.monotonic_ns()}"
                os.rename(final, old)
            os.rename(tmp, final)
            if old is not None:
                shutil.rmtree(old, ignore_errors=True)
        finally:
            if tmp.exists():
                shutil.rmtree(tmp, ignore_errors=True)
    return xml


_ROAD_MAPS: dict[tuple, RoadMap] = {}


def load_roadmap(name: str, seed: int = 0) -> RoadMap:
    """The road map of a town, building the world if needed.

    Read once per process per built world: later calls return the same object
    (road maps are not changed after loading), so the route planner, the World and
    the leaderboard's criteria share one road map; a rebuilt world is read again.
    """
    xml = ensure_built(name, seed)
    key = (str(xml), xml.stat().st_mtime_ns)
    rm = _ROAD_MAPS.get(key)
    if rm is None:
        path = xml.with_name(xml.name.replace(".xml", ".roadmap.json"))
        rm = _ROAD_MAPS[key] = RoadMap.load(path)
    return rm
