"""mjtown worlds: procedurally generated MJCF towns modelled on CARLA's.

The ground layer of mjtown: it imports nothing of the other packages. The towns
are declared in ``worlds.towns``; the semantic classes and the project's error
root live here too (``worlds.semantics``, ``worlds.errors``).
"""
