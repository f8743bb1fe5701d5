"""Pedestrians: mocap walkers on the road map's walkway graph.

The package, one idea a module:

* ``walkers``: ``Pedestrians``, the state of every walker and its step;
* ``behaviour``: the rules (stop for vehicles, queue, gap acceptance, next walkway);
* ``neighbours``: this step's obstacles and the cached interaction pairs;
* ``poses``: walkway pose of each walker and the mocap writes;
* ``props``: static props on the sidewalks as walkway blocks (step around, wait);
* ``params``: the numbers.

The MJCF bodies are added with ``sim.traffic.actors.add_pedestrian_bodies``.
"""

from sim.traffic.pedestrians.walkers import Pedestrians

__all__ = ["Pedestrians"]
