"""Scenarios authored as one MJCF file, and the scenario linter.

``loader.load_scenario`` reads a file into an ``AuthoredScenario``; ``check`` parses
and checks it (``meta`` the JSON metadata, ``classes`` the semantic classes,
``place`` the placement on the road map), ``build`` makes its PyMJCF parts; ``lint``
checks any scenario-layer file (routes XML, scenario JSON or MJCF scenario).
"""
