"""The recorded map panel draws every actor of the world's snapshot but the ego.

Tiny with three bodies a scenario could add: an event's mocap prop (class STATIC,
1.0 x 0.5 m at (5, 6)), an event's mocap walker at (-4, 3) and an undeclared static
pole (3.0 x 0.2 m at (1, -6), turned 90 deg). The panel is drawn at 10 px/m.
"""

import numpy as np

from leaderboard import topdown
from leaderboard.video import _draw_actors
from sim.actors import Owner, declare
from sim.world import World
from worlds.semantics import SemanticClass as C


def _hook(root, road_map):
    b = root.worldbody.add("body", name="thing", mocap="true", pos=[5, 6, 0])
    b.add("geom", name="thing_g", type="box", size=[0.5, 0.25, 0.5], user=[19])
    declare(root, "thing", "event/Custom/thing", Owner.EVENT)
    w = root.worldbody.add("body", name="man", mocap="true", pos=[-4, 3, 0])
    w.add(
        "geom", name="man_g", type="capsule", size=[0.2, 0.45], pos=[0, 0, 1], user=[4]
    )
    declare(root, "man", "event/Custom/walker", Owner.EVENT)
    p = root.worldbody.add("body", name="post", pos=[1, -6, 0], euler=[0, 0, 90])
    p.add("geom", name="post_g", type="box", size=[1.5, 0.1, 1.0], user=[5])


def _count(img, bgr) -> int:
    return int(np.all(img == np.array(bgr, dtype=np.uint8), axis=-1).sum())


def test_map_panel_draws_event_and_authored_actors_not_the_ego():
    w = World("Tiny", mjcf_hooks=[_hook])
    try:
        s = w.actors()
        assert set(s.ids) == {
            "ego/0",
            "event/Custom/thing",
            "event/Custom/walker",
            "authored/post",
        }
        ego = s.pos[s.index("ego/0"), :2]
        td = topdown.TopDown(w.road_map, (-60, -60, 60, 60), size=1200, margin=0.0)
        assert td.scale == 10.0
        img = td.base.copy()
        _draw_actors(td, img, w, ego)
        prop = topdown.STATIC_STYLE[int(C.STATIC)][1]
        pole = topdown.STATIC_STYLE[int(C.POLE)][1]
        # The prop: a 10 x 5 px box (edges anti-aliased), centred on (5, 6).
        (u, v) = td.px(np.array([5.0, 6.0]))[0]
        assert tuple(img[v, u]) == prop
        assert 35 <= _count(img, prop) - _count(td.base, prop) <= 66
        # The pole: 2 x 30 px, north-south (turned 90 deg).
        (u, v) = td.px(np.array([1.0, -6.0]))[0]
        assert tuple(img[v, u]) == pole and tuple(img[v - 12, u]) == pole
        assert tuple(img[v, u + 12]) == tuple(td.base[v, u + 12])
        # The walker: a 3 px disc; the ego is not drawn (the panel outlines it).
        (u, v) = td.px(np.array([-4.0, 3.0]))[0]
        assert tuple(img[v, u]) == topdown.PED_BGR
        (u, v) = td.px(ego)[0]
        assert tuple(img[v, u]) == tuple(td.base[v, u])
        # Changed pixels near each actor, within its box grown by 1.5 px a side
        # (anti-aliased edges; measured 87, 161, 29), and none elsewhere.
        ch = np.argwhere(np.any(img != td.base, axis=-1))
        near = []
        for xy, box in (([5, 6], (10, 5)), ([1, -6], (2, 30)), ([-4, 3], (4, 4))):
            (u, v) = td.px(np.array(xy, dtype=float))[0]
            n = int(((abs(ch[:, 1] - u) < 25) & (abs(ch[:, 0] - v) < 25)).sum())
            assert box[0] * box[1] <= n <= (box[0] + 3) * (box[1] + 3)
            near.append(n)
        assert len(ch) == sum(near)
    finally:
        w.close()
