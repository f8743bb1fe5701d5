"""The expert's rules, one module each, over the world's ground truth.

* ``scene``: the step's view of ``World.actors()`` (obstacles, walkers, the
  rows near the ego and their offsets, found once for every rule).
* ``geometry``: the vectorised tests (corridor, cones, segments, boxes, quads).
* ``approach``: the speed profile towards a stop point.
* ``obstacles``: any non-pedestrian actor in the route corridor ahead.
* ``walkers``: pedestrians crossing or standing on the path.
* ``lights``: red and yellow lights of the route's stop lines.
* ``stop_signs``: full stops in stop-sign trigger boxes.
* ``junction``: yielding before a junction to NPCs on crossing connectors.
* ``creep``: moving on slowly after a long block.

Each rule holds its per-route state and is called with the ``ExpertAgent``
(its world, route and corridor); ``policy.expert.overtake`` passes blockers.
"""
