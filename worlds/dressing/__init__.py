"""Dressing: a town's ``RoadMap`` and ``TownStyle`` become its static ``Scenery``.

``dress`` places everything (``dress.dress``, ``dress.with_lamp_names``); the other
modules are its parts: ``surfaces`` (road, sidewalk and marking meshes), ``props``
(trees, lamps, signals, fences), ``buildings``, ``blocks`` (city perimeter blocks),
``windows``, ``rural``, ``bridges``, and the ``raster`` / ``geom`` helpers.
"""
