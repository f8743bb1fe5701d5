"""The actors of a compiled world: who they are (once) and where they are (per step).

``ActorTable`` finds every actor in the model when the ``World`` is built (ids,
classes, owners, footprints: ``sim.actors`` says how) and gathers their poses and
velocities into an ``ActorsState`` with fancy indexing once per control step.
"""

from __future__ import annotations

import dataclasses
import json
import math
import re

import mujoco
import numpy as np

from sim.actors import (
    HIDDEN_BELOW,
    TEXT_PREFIX,
    ActorsState,
    Owner,
    Signals,
    _frozen,
)
from worlds import semantics

_EVENT_NAME = re.compile(r"^ev(\d+)_([a-z0-9]+)_(.+)$")
_TOL = 1e-9  # [m] footprint offsets below this are exactly zero


def _declarations(model: mujoco.MjModel) -> dict[str, tuple[str, int]]:
    out = {}
    raw = bytes(model.text_data)
    for i in range(model.ntext):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_TEXT, i) or ""
        if not name.startswith(TEXT_PREFIX):
            continue
        a, n = int(model.text_adr[i]), int(model.text_size[i])
        d = json.loads(raw[a : a + n].rstrip(b"\0").decode("utf-8"))
        out[name[len(TEXT_PREFIX) :]] = (str(d["id"]), int(d["owner"]))
    return out


def _yaw_of_xmat(xmat: np.ndarray) -> np.ndarray:
    """Heading [rad] of ``(..., 9)`` row-major rotation matrices."""
    return np.arctan2(xmat[..., 3], xmat[..., 0])


def _yaw_of_quat(q: np.ndarray) -> np.ndarray:
    """Heading [rad] of ``(K, 4)`` (w, x, y, z) quaternions."""
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    return np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def footprint(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    geoms: np.ndarray,
    origin: np.ndarray,
    rot: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, float]:
    """Box over geoms in the x-y plane of an anchor frame (its tilt ignored).

    Uses each geom's local bounding box (``model.geom_aabb``) at the poses in
    ``data`` (after ``mj_forward``), expressed in the anchor's frame, so a body
    pitched on a slope gets the footprint it has on the flat.

    Args:
        model: the compiled world.
        data: its state, after ``mj_forward``.
        geoms: ``(G,)`` geom ids.
        origin: ``(3,)`` anchor origin [m].
        rot: ``(9,)`` or ``(3, 3)`` anchor rotation (body to world).

    Returns:
        ``(offset (2,), half (2,), z_min)``: the box centre in the anchor frame
        [m], its half length and width [m], and the lowest corner height [m].
    """
    aabb = model.geom_aabb[geoms]  # (G, 6): centre, half sizes (geom frame)
    signs = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, 8).T
    local = aabb[:, None, :3] + aabb[:, None, 3:] * signs[None]  # (G, 8, 3)
    grot = data.geom_xmat[geoms].reshape(-1, 3, 3)
    world = np.einsum("gij,gkj->gki", grot, local) + data.geom_xpos[geoms][:, None]
    pts = world.reshape(-1, 3)
    r = np.asarray(rot, dtype=float).reshape(3, 3)
    body = (pts - np.asarray(origin, dtype=float)) @ r  # rows: R^T (p - o)
    lo, hi = body[:, :2].min(axis=0), body[:, :2].max(axis=0)
    off = 0.5 * (lo + hi)
    off[np.abs(off) < _TOL] = 0.0
    return off, 0.5 * (hi - lo), float(pts[:, 2].min())


def collision_geoms(
    model: mujoco.MjModel, bodies: np.ndarray, bits: np.ndarray | None = None
) -> np.ndarray:
    """Ids of the geoms of ``bodies`` that collide with something.

    Args:
        model: the compiled world.
        bodies: body ids.
        bits: ``(ngeom,)`` contype | conaffinity of every geom as built (None: the
            model's now; traffic culling clears the bits of far actors).
    """
    g = np.flatnonzero(np.isin(model.geom_bodyid, bodies))
    if bits is None:
        bits = model.geom_contype | model.geom_conaffinity
    return g[bits[g] != 0]


def _class_of(model: mujoco.MjModel, geoms: np.ndarray) -> int:
    """The most frequent semantic class of the geoms (first on ties)."""
    if not model.nuser_geom or not len(geoms):
        return int(semantics.SemanticClass.UNLABELED)
    cls = np.round(model.geom_user[geoms, 0]).astype(np.int64)
    vals, first, counts = np.unique(cls, return_index=True, return_counts=True)
    best = np.lexsort((first, -counts))[0]
    return int(vals[best])


def _body_name(model: mujoco.MjModel, b: int) -> str:
    return mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, int(b)) or f"body{b}"


def _subtree(model: mujoco.MjModel, b: int) -> np.ndarray:
    """Ids of body ``b`` and all its descendants."""
    inside = np.zeros(model.nbody, dtype=bool)
    inside[b] = True
    for k in range(b + 1, model.nbody):  # parents come before children
        inside[k] = inside[model.body_parentid[k]]
    return np.flatnonzero(inside)


@dataclasses.dataclass
class _Row:
    id: str
    owner: int
    semantic: int
    geoms: np.ndarray
    body: int = -1  # anchor body (-1: a single-geom static prop)
    moving: bool = True


class ActorTable:
    """The actors of one compiled world: per-actor static data and the per-step gather.

    Built once per world (``World`` does it after its first reset); ``build`` then
    makes an ``ActorsState`` by gathering poses and velocities with fancy indexing.

    Args:
        world: the ``sim.world.World`` (model and data after ``mj_forward``).

    Attributes:
        ids: ``N`` actor ids in row order: egos, traffic vehicles, traffic
            pedestrians, scenario mocap actors, static props.
        semantic, owner, half_extent, moving: per row, as in ``ActorsState``.
        geom_row: ``(ngeom,)`` int64 row of the actor each geom belongs to (-1:
            the town or a visual-only geom).
        mocap_rows: ``(M,)`` mocap ids of the scenario mocap actors.
        n_egos, n_vehicles, n_walkers, n_mocap, n_free: rows of each group (the
            last two: scenario mocap bodies, free-jointed bodies).
        vehicle_rows, walker_rows: slices of the traffic vehicles' and
            pedestrians' rows (in ``Traffic.vehicle_names`` /
            ``pedestrian_names`` order).
    """

    def __init__(self, world) -> None:
        model, data = world.model, world.data
        self.model, self.data = model, data
        tr = world.traffic
        bits = model.geom_contype | model.geom_conaffinity
        if tr is not None and len(tr.cull.geoms):  # culled actors: bits as built
            bits[tr.cull.geoms] = tr.cull.geom_bits[0] | tr.cull.geom_bits[1]
        rows: list[_Row] = []
        for i, ego in enumerate(world.egos):
            g = collision_geoms(model, ego.body_ids, bits)
            rows.append(
                _Row(f"ego/{i}", Owner.EGO, _class_of(model, g), g, ego.root_body_id)
            )
        taken = {int(ego.root_body_id) for ego in world.egos}
        self.n_egos = len(rows)
        self.n_vehicles = self.n_walkers = 0
        if tr is not None:
            for kind, names in (
                ("vehicle", tr.vehicle_names),
                ("walker", tr.pedestrian_names),
            ):
                for i, nm in enumerate(names):
                    b = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm)
                    g = collision_geoms(model, np.array([b]), bits)
                    rows.append(
                        _Row(
                            f"traffic/{kind}/{i}",
                            Owner.TRAFFIC,
                            _class_of(model, g),
                            g,
                            b,
                        )
                    )
                    taken.add(int(b))
            self.n_vehicles = len(tr.vehicle_names)
            self.n_walkers = (
                len(tr.pedestrian_names) if tr.pedestrians is not None else 0
            )
            if tr.pedestrians is None:  # bodies without a module: parked, static
                del rows[self.n_egos + self.n_vehicles :]
        mocap, free, static = self._scenario_rows(model, taken)
        self.n_mocap, self.n_free = len(mocap), len(free)
        e, nv = self.n_egos, self.n_vehicles
        self.vehicle_rows = slice(e, e + nv)
        self.walker_rows = slice(e + nv, e + nv + self.n_walkers)
        rows += mocap + free + static
        self._rows = rows
        n = len(rows)
        self.ids = _unique([r.id for r in rows])
        self.semantic = _frozen(np.array([r.semantic for r in rows], dtype=np.int16))
        self.owner = _frozen(np.array([r.owner for r in rows], dtype=np.int8))
        self.moving = _frozen(np.array([r.moving for r in rows], dtype=bool))
        self.geom_row = np.full(model.ngeom, -1, dtype=np.int64)
        for k, r in enumerate(rows):
            self.geom_row[r.geoms] = k
        self.geom_row.flags.writeable = False
        self.row = _frozen(np.arange(n, dtype=np.int64))
        off = np.zeros((n, 2))
        half = np.zeros((n, 2))
        spos = np.zeros((n, 3))
        syaw = np.zeros(n)
        for k, r in enumerate(rows):
            if not len(r.geoms):
                continue
            if r.body >= 0:
                origin, rot = data.xpos[r.body], data.xmat[r.body]
            else:
                origin, rot = data.geom_xpos[r.geoms[0]], data.geom_xmat[r.geoms[0]]
            yaw = float(_yaw_of_xmat(rot))
            o, h, zmin = footprint(model, data, r.geoms, origin, rot)
            off[k], half[k] = o, h
            c, s = math.cos(yaw), math.sin(yaw)
            spos[k] = (
                origin[0] + c * o[0] - s * o[1],
                origin[1] + s * o[0] + c * o[1],
                zmin,
            )
            syaw[k] = yaw
        if self.n_vehicles:  # the layout's sizes, exactly
            v = tr.vehicles
            a = self.n_egos
            half[a : a + self.n_vehicles, 0] = 0.5 * np.asarray(v.length, dtype=float)
            half[a : a + self.n_vehicles, 1] = 0.5 * np.asarray(v.width, dtype=float)
        self.half_extent = _frozen(half)
        f0 = self.n_egos + self.n_vehicles + self.n_walkers + self.n_mocap
        s0 = f0 + self.n_free
        self._static_pos, self._static_yaw = spos[s0:], syaw[s0:]
        self._n = n
        self._s0 = s0
        dyn = np.flatnonzero(np.any(off[:s0] != 0.0, axis=1))
        self._off_rows, self._off = dyn, off[dyn]
        m0 = self.n_egos + self.n_vehicles + self.n_walkers
        self.mocap_rows = np.array(
            [int(model.body_mocapid[r.body]) for r in rows[m0:f0]], dtype=np.int64
        )
        jnt = [int(model.body_jntadr[r.body]) for r in rows[f0:s0]]
        qadr = np.array([int(model.jnt_qposadr[j]) for j in jnt], dtype=np.int64)
        vadr = np.array([int(model.jnt_dofadr[j]) for j in jnt], dtype=np.int64)
        self._free_q = qadr[:, None] + np.arange(7)  # (F, 7): position, quaternion
        self._free_v = vadr[:, None] + np.arange(3)  # (F, 3): linear velocity
        self._m0 = m0
        self._prev = self._last = None
        self._sig = None
        self._all_active = np.ones(n, dtype=bool)
        self._light_ids = np.zeros(0, dtype=np.int64)
        if tr is not None:
            self._light_ids = np.array(
                [t.id for t in world.road_map.traffic_lights], dtype=np.int64
            )
        self._no_signals = Signals(
            _frozen(np.zeros(0, dtype=np.int64)),
            _frozen(np.zeros(0, dtype=np.int8)),
            _frozen(np.zeros(0, dtype=np.int8)),
            _frozen(np.zeros(0, dtype=bool)),
        )

    def rows_of_geoms(self, geoms) -> np.ndarray:
        """``(K,)`` int64 actor row of each geom id (-1: the town, or visual only).

        For collision attribution: ``table.ids[row]`` names the actor a contact
        geom belongs to (``Observation.contacts[:, 0]``).
        """
        return self.geom_row[np.asarray(geoms, dtype=np.int64)]

    # ------------------------------------------------------------ discovery
    @staticmethod
    def _scenario_rows(model: mujoco.MjModel, taken: set[int]):
        """Rows of the bodies scenarios added: (mocap, free-jointed, static) rows."""
        decl = _declarations(model)
        roots = [
            b
            for b in range(1, model.nbody)
            if model.body_parentid[b] == 0 and b not in taken
        ]
        names = {b: _body_name(model, b) for b in roots}
        frames = {b: n[:-1] for b, n in names.items() if n.endswith("/")}
        mocap, free, static = [], [], []
        for b in roots:
            name = names[b]
            tree = _subtree(model, b)
            is_mocap = model.body_mocapid[b] >= 0
            is_free = model.body_jntnum[b] > 0 and model.jnt_type[
                model.body_jntadr[b]
            ] == int(mujoco.mjtJoint.mjJNT_FREE)
            if b in frames and not is_mocap and not is_free:
                static += _fragment_props(model, b, decl.get(frames[b]), frames[b])
                continue
            g = collision_geoms(model, tree)
            if not len(g):
                continue
            aid, owner = decl.get(name) or _fallback_id(model, b, name, frames.values())
            moves = bool(is_mocap or is_free)
            row = _Row(aid, owner, _class_of(model, g), g, b, moves)
            (mocap if is_mocap else free if is_free else static).append(row)
        return mocap, free, static

    # ------------------------------------------------------------ per step
    def track(self) -> None:
        """Record the scenario mocap positions (call at the end of every step)."""
        if not len(self.mocap_rows):
            return
        now = self.data.mocap_pos[self.mocap_rows]
        self._prev = now if self._last is None else self._last
        self._last = now

    def reset(self) -> None:
        """Forget the previous positions (a new episode).

        Velocities of scenario mocap bodies are 0 until the end of the first
        step (positions set between ``reset`` and the first step, by an event's
        or a scenario's setup, make no jump).
        """
        self._prev = self._last = None

    def build(self, world) -> ActorsState:
        """The snapshot now (see ``ActorsState``)."""
        n, e = self._n, self.n_egos
        # pos, yaw and speed share one buffer, made read-only at once at the end.
        buf = np.zeros(5 * n)
        pos, yaw, speed = buf[: 3 * n].reshape(n, 3), buf[3 * n : 4 * n], buf[4 * n :]
        vel = np.zeros((n, 3))
        active = self._all_active.copy()
        for i in range(e):
            st = world.ego_state(i)
            pos[i] = st.position
            yaw[i] = st.yaw
            vel[i] = st.velocity
            speed[i] = st.speed
        tr = world.traffic
        a = e
        if self.n_vehicles:
            v, b = tr.vehicles, a + self.n_vehicles
            pos[a:b] = v.pos
            yaw[a:b] = v.yaw
            speed[a:b] = v.speed  # vel: filled on first read (ActorsState)
            active[a:b] = v.active
            a = b
        if self.n_walkers:
            p, b = tr.pedestrians, a + self.n_walkers
            pos[a:b] = p.pos
            yaw[a:b] = p.yaw
            pv = p.vel
            vel[a:b, :2] = pv
            speed[a:b] = np.hypot(pv[:, 0], pv[:, 1])
            active[a:b] = p.active
            a = b
        if self.n_mocap:
            b = a + self.n_mocap
            d = self.data
            now = d.mocap_pos[self.mocap_rows]
            pos[a:b] = now
            my = _yaw_of_quat(d.mocap_quat[self.mocap_rows])
            yaw[a:b] = my
            up = now[:, 2] > HIDDEN_BELOW
            active[a:b] = up
            prev, last = self._prev, self._last
            dt = world.config.control_dt
            if prev is not None and dt > 0.0:
                ok = (prev[:, 2] > HIDDEN_BELOW) & (last[:, 2] > HIDDEN_BELOW) & up
                mv = np.where(ok[:, None], (last - prev) / dt, 0.0)
                vel[a:b] = mv
                speed[a:b] = mv[:, 0] * np.cos(my) + mv[:, 1] * np.sin(my)
            a = b
        if self.n_free:  # free-jointed bodies: pose and velocity from the state
            b, d = a + self.n_free, self.data
            q = d.qpos[self._free_q]
            pos[a:b] = q[:, :3]
            fy = _yaw_of_quat(q[:, 3:])
            yaw[a:b] = fy
            fv = d.qvel[self._free_v]
            vel[a:b] = fv
            speed[a:b] = fv[:, 0] * np.cos(fy) + fv[:, 1] * np.sin(fy)
            active[a:b] = q[:, 2] > HIDDEN_BELOW
        if self._s0 < n:
            pos[self._s0 :] = self._static_pos
            yaw[self._s0 :] = self._static_yaw
        r = self._off_rows
        if len(r):
            c, s = np.cos(yaw[r]), np.sin(yaw[r])
            ox, oy = self._off[:, 0], self._off[:, 1]
            pos[r, 0] += c * ox - s * oy
            pos[r, 1] += s * ox + c * oy
        buf.flags.writeable = False  # views taken from here on are read-only
        pos, yaw, speed = buf[: 3 * n].reshape(n, 3), buf[3 * n : 4 * n], buf[4 * n :]
        return ActorsState._make(
            vel_rows=self.vehicle_rows,
            ids=self.ids,
            semantic=self.semantic,
            owner=self.owner,
            pos=pos,
            yaw=yaw,
            vel=vel if self.n_vehicles else _frozen(vel),
            speed=speed,
            half_extent=self.half_extent,
            moving=self.moving,
            active=_frozen(active),
            row=self.row,
            signals=self._signals(tr),
            time=float(world.time),
        )

    def _signals(self, tr) -> Signals:
        """Read-only copies of the signal arrays, remade only when they change.

        The controller replaces its arrays when the states change and never writes
        into them, so the same three objects mean the same states.
        """
        if tr is None:
            return self._no_signals
        sig = tr.signals
        src = (sig.states, sig.lane_state, sig.walk_open)
        hit = self._sig
        if hit is not None:
            h = hit[0]
            if h[0] is src[0] and h[1] is src[1] and h[2] is src[2]:
                return hit[1]
        out = Signals(
            self._light_ids,
            _frozen(np.array(sig.states, dtype=np.int8)),
            _frozen(np.array(sig.lane_state, dtype=np.int8)),
            _frozen(np.array(sig.walk_open, dtype=bool)),
        )
        self._sig = (src, out)
        return out


def _unique(ids: list[str]) -> tuple[str, ...]:
    """The ids, with ``#k`` appended to repeats (in row order)."""
    seen: dict[str, int] = {}
    out = []
    for i in ids:
        k = seen.get(i, 0)
        seen[i] = k + 1
        out.append(i if k == 0 else f"{i}#{k}")
    return tuple(out)


def _fallback_id(model, b: int, name: str, scenarios) -> tuple[str, int]:
    """Id and owner of an undeclared body, from the names events and the loader use."""
    m = _EVENT_NAME.match(name)
    if m:
        event = m.group(2)
        event = event[:1].upper() + event[1:]
        return f"event/{event}/{m.group(3)}", Owner.EVENT
    for scn in sorted(scenarios, key=len, reverse=True):
        if name.startswith(f"{scn}_"):
            return f"authored/{scn}/{name[len(scn) + 1 :]}", Owner.AUTHORED
    return f"authored/{name}", Owner.AUTHORED


def _fragment_props(model, frame: int, declared, scenario: str) -> list[_Row]:
    """One static prop per top-level collision geom and child body of a fragment."""
    base = declared[0] if declared else f"authored/{scenario}"
    owner = declared[1] if declared else Owner.AUTHORED
    prefix = f"{scenario}/"
    out = []
    for g in np.flatnonzero(model.geom_bodyid == frame):
        if not (model.geom_contype[g] | model.geom_conaffinity[g]):
            continue
        nm = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, int(g)) or f"geom{g}"
        nm = nm.removeprefix(prefix).removesuffix("_col")
        gg = np.array([g])
        out.append(_Row(f"{base}/{nm}", owner, _class_of(model, gg), gg, -1, False))
    for c in np.flatnonzero(model.body_parentid == frame):
        if c == frame:
            continue
        g = collision_geoms(model, _subtree(model, int(c)))
        if not len(g):
            continue
        nm = _body_name(model, int(c)).removeprefix(prefix)
        out.append(_Row(f"{base}/{nm}", owner, _class_of(model, g), g, int(c), False))
    return out
