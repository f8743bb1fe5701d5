"""Road networks: graph specs of the towns and their conversion to a ``RoadMap``.

``spec`` holds the node / road / area specs, ``build`` turns a spec into a road map
(with ``junction``, ``surface``, ``walkways`` and the helpers of ``geom``), and
``small_towns``, ``city_towns``, ``highway_towns`` (with ``grid``) hold one function
per town that returns its ``NetworkSpec``.
"""
