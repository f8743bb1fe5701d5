"""Routes and suites: the global route planner, CARLA routes XML, route sets, suites."""
