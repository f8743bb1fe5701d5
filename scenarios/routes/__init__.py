"""Routes: CARLA routes XML, the global route planner, route sets and suites.

``route_file`` reads and writes routes XML, ``planner`` densifies a route on the
lane graph, ``keypoints`` picks the sparse keypoints of a dense route,
``route_sets`` generates the sets of every town and ``suites`` names them.
"""
